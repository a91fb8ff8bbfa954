#include "render/perspective_fit.h"

#include "sim/angles.h"

#include <vtkCamera.h>
#include <vtkMath.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>

#include <algorithm>
#include <cmath>

namespace render::detail {

namespace {

// The picture's bounds (display pixels) of the corners of the drawn box.
struct PixelBounds {
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
};

PixelBounds drawn_bounds(vtkRenderer* renderer, vtkTransform* lab, const sim::Box& box,
                         const PerspectiveRoom& room) {
  const double W = box.ly, H = room.height;
  PixelBounds b;
  const auto add = [&](double x, double y, double z) {
    double p[3] = {x, y, z};
    lab->TransformPoint(p, p);
    renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
    renderer->WorldToDisplay();
    double d[3];
    renderer->GetDisplayPoint(d);
    for (int k = 0; k < 2; ++k) {
      b.lo[k] = std::min(b.lo[k], d[k]);
      b.hi[k] = std::max(b.hi[k], d[k]);
    }
  };
  for (double z : {-0.02 * H, 1.0 * H}) {
    // The particle panel through the depth; the void map, a plane in its front face.
    for (double x : {0.0, box.lx})
      for (double y : {-0.02 * W, 1.02 * W}) add(x, y, z);
    if (room.y1 > W)
      for (double y : {room.y1 - 1.02 * W, room.y1 + 0.02 * W}) add(box.lx, y, z);
  }
  return b;
}

// Moves the camera so that the picture shifts by (-shift_x, -shift_y) pixels: along its own right
// and up, by the focal plane's metres per pixel.
void pan(vtkCamera* cam, double shift_x, double shift_y, int pixels_high) {
  const double per_px =
      2.0 * cam->GetDistance() * std::tan(sim::radians(0.5 * cam->GetViewAngle())) / pixels_high;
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
}

}  // namespace

double fit_perspective(vtkRenderer* renderer, vtkTransform* lab, const sim::Box& box,
                       const PerspectiveRoom& room) {
  const int text_px = room.text_px;
  const double gap = kSideGap * text_px;
  const double room_x0 = text_px, room_x1 = room.fit.side_x * room.width - gap;
  const double room_y0 = kBelowLines * text_px,
               room_y1 = room.pixels_high - kCaptionLines * text_px;
  vtkCamera* cam = renderer->GetActiveCamera();
  for (int round = 0; round < 6; ++round) {
    const PixelBounds b = drawn_bounds(renderer, lab, box, room);
    const double grow = std::max((b.hi[0] - b.lo[0]) / (room_x1 - room_x0),
                                 (b.hi[1] - b.lo[1]) / (room_y1 - room_y0));
    const double shift_x = 0.5 * (b.lo[0] + b.hi[0] - room_x0 - room_x1);
    const double shift_y = 0.5 * (b.lo[1] + b.hi[1] - room_y0 - room_y1);
    if (std::fabs(grow - 1.0) < 2e-3 && std::fabs(shift_x) < 0.5 && std::fabs(shift_y) < 0.5) break;
    pan(cam, shift_x, shift_y, room.pixels_high);
    cam->Dolly(1.0 / grow);
  }
  // Limited by its height: the drawing and the side block centred together.
  const PixelBounds b = drawn_bounds(renderer, lab, box, room);
  const double drawn = b.hi[0] - b.lo[0];
  if (drawn >= room_x1 - room_x0 - 1.0) return room.fit.side_x;
  const double left =
      std::max<double>(text_px, 0.5 * (room.width - (drawn + gap + kSideShare * room.width)));
  pan(cam, b.lo[0] - left, 0.0, room.pixels_high);
  return std::min(kDrawnShare, (left + drawn + gap) / room.width);
}

std::array<double, 3> focal_plane_point(vtkRenderer* renderer, const double display[2]) {
  double f[3];
  renderer->GetActiveCamera()->GetFocalPoint(f);
  renderer->SetWorldPoint(f[0], f[1], f[2], 1.0);
  renderer->WorldToDisplay();
  double d[3];
  renderer->GetDisplayPoint(d);
  renderer->SetDisplayPoint(display[0], display[1], d[2]);
  renderer->DisplayToWorld();
  double w[4];
  renderer->GetWorldPoint(w);
  const double h = w[3] != 0.0 ? w[3] : 1.0;
  return {w[0] / h, w[1] / h, w[2] / h};
}

}  // namespace render::detail
