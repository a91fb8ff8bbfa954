// The VTK pieces render::Scene is built of (render/scene_parts.h).
#include "render/scene_parts.h"

#include "render/font.h"

#include <vtkCellArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace render::detail {

vtkSmartPointer<vtkLookupTable> sequential_table(double low, double high, Rgb (*colour)(double)) {
  auto t = vtkSmartPointer<vtkLookupTable>::New();
  t->SetNumberOfTableValues(256);
  t->SetRange(low, high);
  for (int i = 0; i < 256; ++i) {
    const Rgb c = colour(i / 255.0);
    t->SetTableValue(i, c[0], c[1], c[2], 1.0);
  }
  t->Build();
  return t;
}

vtkSmartPointer<vtkLookupTable> diverging_table(double half_range) {
  auto t = vtkSmartPointer<vtkLookupTable>::New();
  t->SetNumberOfTableValues(256);
  t->SetRange(-half_range, half_range);
  for (int i = 0; i < 256; ++i) {
    const Rgb c = diverging_colour(2.0 * i / 255.0 - 1.0);
    t->SetTableValue(i, c[0], c[1], c[2], 1.0);
  }
  t->Build();
  return t;
}

std::uint8_t to_byte(float c) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

void style_text(vtkTextProperty* p, int size) {
  p->SetFontSize(size);
  p->SetColor(0.1, 0.1, 0.1);
  apply_font(p);
}

// A rectangle y in [y0, y1], z in [z0, z1] at depth x, as a polyline.
vtkSmartPointer<vtkPolyData> rectangle(double x, double y0, double y1, double z0, double z1,
                                       bool open_top) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->InsertNextPoint(x, y0, z0);
  points->InsertNextPoint(x, y1, z0);
  points->InsertNextPoint(x, y1, z1);
  points->InsertNextPoint(x, y0, z1);
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType closed[5] = {0, 1, 2, 3, 0}, open[4] = {3, 0, 1, 2};
  if (open_top)
    lines->InsertNextCell(4, open);
  else
    lines->InsertNextCell(5, closed);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  return poly;
}

// A filled rectangle (the distributor plate).
vtkSmartPointer<vtkPolyData> filled_rectangle(double x, double y0, double y1, double z0,
                                              double z1) {
  auto poly = rectangle(x, y0, y1, z0, z1);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType ids[4] = {0, 1, 2, 3};
  polys->InsertNextCell(4, ids);
  poly->SetLines(nullptr);
  poly->SetPolys(polys);
  return poly;
}

vtkSmartPointer<vtkPolyData> segment(double x, double y0, double z0, double y1, double z1) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->InsertNextPoint(x, y0, z0);
  points->InsertNextPoint(x, y1, z1);
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType ids[2] = {0, 1};
  lines->InsertNextCell(2, ids);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  return poly;
}

vtkSmartPointer<vtkActor> line_actor(vtkPolyData* poly, vtkTransform* transform, double r, double g,
                                     double b, double width) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->SetUserTransform(transform);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width));
  actor->GetProperty()->LightingOff();
  return actor;
}

std::string format(const char* fmt, double a) {
  char text[64];
  std::snprintf(text, sizeof text, fmt, a);
  return text;
}

}  // namespace render::detail
