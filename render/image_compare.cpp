#include "render/image_compare.h"

#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <stdexcept>

namespace render {

namespace {

// RGB, bottom row first (VTK's order).
vtkSmartPointer<vtkImageData> to_vtk(const Image& im) {
  auto data = vtkSmartPointer<vtkImageData>::New();
  data->SetDimensions(im.width, im.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(data->GetScalarPointer());
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const std::uint8_t* p = im.pixel(x, im.height - 1 - y);
      unsigned char* q = out + 3 * (static_cast<std::size_t>(y) * im.width + x);
      q[0] = p[0];
      q[1] = p[1];
      q[2] = p[2];
    }
  return data;
}

}  // namespace

ImageDifference compare_images(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("compare_images: " + std::to_string(a.width) + "x" +
                                std::to_string(a.height) + " against " + std::to_string(b.width) +
                                "x" + std::to_string(b.height));
  vtkNew<vtkImageDifference> diff;
  diff->SetInputData(to_vtk(a));
  diff->SetImageData(to_vtk(b));
  diff->Update();
  return {diff->GetError(), diff->GetThresholdedError()};
}

}  // namespace render
