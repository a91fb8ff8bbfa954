#include "render/offscreen_window.h"

#include <vtkUnsignedCharArray.h>

#include <algorithm>

namespace render::detail {

void OffscreenWindow::attach(HeadlessContext& context, int width, int height) {
  window->SetSize(width, height);
  window->SetMultiSamples(0);  // 2-3x faster on llvmpipe (toolchain.md section 3)
  window->SetOwnContext(false);
  window->SetReadyForRendering(true);
  window->SetIsCurrent(true);
  make_current->SetClientData(&context);
  make_current->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<HeadlessContext*>(client)->make_current();
  });
  window->AddObserver(vtkCommand::WindowMakeCurrentEvent, make_current);
  is_current->SetCallback(
      [](vtkObject*, unsigned long, void*, void* call) { *static_cast<bool*>(call) = true; });
  window->AddObserver(vtkCommand::WindowIsCurrentEvent, is_current);
  window->InitializeFromCurrentContext();
}

Image OffscreenWindow::read(int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  vtkNew<vtkUnsignedCharArray> data;
  window->GetRGBACharPixelData(0, 0, width - 1, height - 1, 0, data);
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)  // GL rows are bottom-up
    std::copy_n(
        data->GetPointer(static_cast<vtkIdType>(height - 1 - y) * static_cast<vtkIdType>(row)), row,
        image.rgba.data() + static_cast<std::size_t>(y) * row);
  return image;
}

}  // namespace render::detail
