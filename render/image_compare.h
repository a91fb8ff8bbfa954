// Two frames compared as VTK's own regression tests compare them (vtkImageDifference): each pixel
// may match within two pixels' shift, colour differences below a threshold are forgiven, and the
// error is the mean of what remains (the larger of the two directions).
#pragma once

#include "render/scene.h"

namespace render {

struct ImageDifference {
  double error = 0;              // mean colour difference per pixel, after the shift search
  double thresholded_error = 0;  // ... counting only pixels off by more than the threshold
};

// a and b must have the same size; throws std::invalid_argument otherwise.
ImageDifference compare_images(const Image& a, const Image& b);

// What VTK's regression testing accepts (vtkTesting's default threshold).
inline constexpr double kRegressionThreshold = 10;

}  // namespace render
