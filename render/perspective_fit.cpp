#include "render/perspective_fit.h"

#include "sim/angles.h"

#include <vtkCamera.h>
#include <vtkMath.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>

#include <algorithm>
#include <cmath>

namespace render::detail {

void fit_perspective(vtkRenderer* renderer, vtkTransform* lab, const sim::Box& box,
                     const PerspectiveRoom& room) {
  const double W = box.ly, H = room.height;
  const int text_px = room.text_px;
  const double room_x0 = text_px, room_x1 = room.fit.side_x * room.width - kSideGap * text_px;
  const double room_y0 = kBelowLines * text_px,
               room_y1 = room.pixels_high - kCaptionLines * text_px;
  vtkCamera* cam = renderer->GetActiveCamera();
  for (int round = 0; round < 6; ++round) {
    double px_lo[2] = {1e300, 1e300}, px_hi[2] = {-1e300, -1e300};
    for (double x : {0.0, box.lx})
      for (double y : {-0.02 * W, room.y1 + 0.02 * W})
        for (double z : {-0.02 * H, 1.0 * H}) {
          double p[3] = {x, y, z};
          lab->TransformPoint(p, p);
          renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
          renderer->WorldToDisplay();
          double d[3];
          renderer->GetDisplayPoint(d);
          for (int k = 0; k < 2; ++k) {
            px_lo[k] = std::min(px_lo[k], d[k]);
            px_hi[k] = std::max(px_hi[k], d[k]);
          }
        }
    const double grow = std::max((px_hi[0] - px_lo[0]) / (room_x1 - room_x0),
                                 (px_hi[1] - px_lo[1]) / (room_y1 - room_y0));
    const double shift_x = 0.5 * (px_lo[0] + px_hi[0] - room_x0 - room_x1);
    const double shift_y = 0.5 * (px_lo[1] + px_hi[1] - room_y0 - room_y1);
    if (std::fabs(grow - 1.0) < 2e-3 && std::fabs(shift_x) < 0.5 && std::fabs(shift_y) < 0.5) break;
    // Pan by the focal plane's metres per pixel along the camera's own right and up.
    const double per_px = 2.0 * cam->GetDistance() *
                          std::tan(sim::radians(0.5 * cam->GetViewAngle())) / room.pixels_high;
    double up[3], dir[3], right[3], f[3], e[3];
    cam->GetViewUp(up);
    cam->GetDirectionOfProjection(dir);
    vtkMath::Cross(dir, up, right);
    cam->GetFocalPoint(f);
    cam->GetPosition(e);
    for (int k = 0; k < 3; ++k) {
      const double move = (shift_x * right[k] + shift_y * up[k]) * per_px;
      f[k] += move;
      e[k] += move;
    }
    cam->SetFocalPoint(f);
    cam->SetPosition(e);
    cam->Dolly(1.0 / grow);
  }
}

}  // namespace render::detail
