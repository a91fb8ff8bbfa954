// PNG files of an Image through VTK's PNG reader and writer (render/png_file.h).
#include "render/png_file.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace render {

void write_png(const Image& image, const std::filesystem::path& path, int compression) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* out = static_cast<std::uint8_t*>(data->GetScalarPointer());
  const std::size_t row = static_cast<std::size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y)  // VTK images are bottom-up
    std::copy_n(image.rgba.data() + static_cast<std::size_t>(y) * row, row,
                out + static_cast<std::size_t>(image.height - 1 - y) * row);
  const std::filesystem::path tmp = path.string() + ".tmp.png";
  vtkNew<vtkPNGWriter> writer;
  writer->SetCompressionLevel(compression);
  writer->SetInputData(data);
  writer->SetFileName(tmp.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0)
    throw std::runtime_error("cannot write " + path.string() + " (disk full or not writable?)");
  std::filesystem::rename(tmp, path);
}

Image read_png(const std::filesystem::path& path) {
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str()))
    throw std::runtime_error("not a readable PNG: " + path.string());
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  const int comps = data->GetNumberOfScalarComponents();
  Image image;
  image.width = dims[0];
  image.height = dims[1];
  image.rgba.resize(static_cast<std::size_t>(dims[0]) * dims[1] * 4);
  const auto* in = static_cast<const std::uint8_t*>(data->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x) {
      const std::uint8_t* src =
          in + (static_cast<std::size_t>(dims[1] - 1 - y) * dims[0] + x) * comps;
      std::uint8_t* dst = image.pixel(x, y);
      for (int c = 0; c < 4; ++c)
        dst[c] = c < comps ? src[c] : (c == 3 ? 255 : src[comps == 1 ? 0 : comps - 1]);
      if (comps < 3) dst[1] = dst[2] = src[0];
    }
  return image;
}

}  // namespace render
