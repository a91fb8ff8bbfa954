// Internal to render/ (includes VTK): a vtkGenericOpenGLRenderWindow drawing into a
// HeadlessContext, and reading its pixels back. Used by Scene and the charts.
#pragma once

#include "render/headless_context.h"
#include "render/image.h"

#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>

namespace render::detail {

// The window and the two observers that tie it to the context: VTK's MakeCurrent makes ours
// current, and IsCurrent is always true (one context per thread, and it is ours).
struct OffscreenWindow {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkCallbackCommand> make_current;
  vtkNew<vtkCallbackCommand> is_current;

  // The context must be current; call after adding the renderers.
  void attach(HeadlessContext& context, int width, int height);
  // RGBA of the last Render(), top row first.
  Image read(int width, int height);
};

}  // namespace render::detail
