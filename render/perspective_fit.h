// The 3-D view's camera fitted to the picture: dolly and pan until every corner of the drawn box
// lies in the room the front view's layout leaves the drawing. Internal to render/ (VTK headers
// stay in render/ sources).
#pragma once

#include "sim/snapshot.h"

#include "render/layout.h"

#include <array>

class vtkRenderer;
class vtkTransform;

namespace render::detail {

struct PerspectiveRoom {
  FrameFit fit;                    // the front view's fit (its side block's place)
  double y1 = 0;                   // the drawing's extent across, lab Y: [0, y1] (both panels)
  double height = 0;               // the drawn height of the column, m
  int text_px = 8;                 // the caption's text height, pixels
  int width = 0, pixels_high = 0;  // the picture
};

// A perspective view turned off the front draws the column's depth beside its front face and its
// nearer corners larger: at 25-30 degrees of azimuth and 8-15 of elevation a tall column ran past
// the picture's top into the caption, a deep one across the side block. Moves the renderer's
// active camera (dolly and pan) until the picture of every corner of what is drawn (through `lab`:
// the particle panel [0, lx] x [-0.02 W, 1.02 W] x [-0.02 H, H] and the void map's plane at
// x = lx, [y1 - 1.02 W, y1 + 0.02 W]) fills the room left of the side
// block, between the caption (kCaptionLines) and the lines below (kBelowLines): up to 6 rounds,
// each leaving the perspective's change of the last. Where the picture's height limits it, the
// drawing and the side block are then centred together across the width, as fit_frame does for
// the front view. Returns where the side block starts (a fraction of the width).
double fit_perspective(vtkRenderer* renderer, vtkTransform* lab, const sim::Box& box,
                       const PerspectiveRoom& room);

// The world point in the active camera's focal plane drawn at display pixel (x, y) (VTK's
// display coordinates: y up from the bottom).
std::array<double, 3> focal_plane_point(vtkRenderer* renderer, const double display[2]);

}  // namespace render::detail
