// The VTK pieces render::Scene is built of: lookup tables from the palette, line geometry and the
// actors that draw it, text style. Internal to render/ (VTK headers stay in render/ sources).
#pragma once

#include "render/palette.h"

#include <vtkActor.h>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>

class vtkLookupTable;
class vtkPolyData;
class vtkTextProperty;
class vtkTransform;

namespace render::detail {

// 256 colours of `colour` over [low, high].
vtkSmartPointer<vtkLookupTable> sequential_table(double low, double high,
                                                 Rgb (*colour)(double) = sequential_colour);
// diverging_colour over [-half_range, half_range].
vtkSmartPointer<vtkLookupTable> diverging_table(double half_range);

std::uint8_t to_byte(float c);
void style_text(vtkTextProperty* p, int size);

// A closed rectangle y in [y0, y1], z in [z0, z1] at depth x, as a polyline (without its top
// side when open_top: a column cut off above); filled, as a quad.
vtkSmartPointer<vtkPolyData> rectangle(double x, double y0, double y1, double z0, double z1,
                                       bool open_top = false);
vtkSmartPointer<vtkPolyData> filled_rectangle(double x, double y0, double y1, double z0, double z1);
// One line from (y0, z0) to (y1, z1) at depth x.
vtkSmartPointer<vtkPolyData> segment(double x, double y0, double z0, double y1, double z1);
// Draws poly (may be null: an input connection set later) through transform in one colour.
vtkSmartPointer<vtkActor> line_actor(vtkPolyData* poly, vtkTransform* transform, double r, double g,
                                     double b, double width);

// printf of one number.
std::string format(const char* fmt, double a);

}  // namespace render::detail
