#include "render/scene.h"

#include "sim/angles.h"

#include "render/layout.h"
#include "render/offscreen_window.h"
#include "render/palette.h"
#include "render/perspective_fit.h"
#include "render/scene_parts.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkArrowSource.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkContourFilter.h>
#include <vtkCoordinate.h>
#include <vtkDataSetMapper.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkLegendBoxActor.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace render {

using namespace detail;

namespace {

using sim::kPi;
constexpr double kEpsLow = 0.3, kEpsHigh = 1.0;  // range of the void-fraction colour map

// Sphere splat: discard outside the unit disc (TriangleScale 1 makes the disc the true radius),
// shade as a sphere lit from the viewer.
constexpr const char* kSphereSplat =
    "//VTK::Color::Impl\n"
    "float r2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
    "if (r2 > 1.0) { discard; }\n"
    "float shade = 0.35 + 0.65 * sqrt(1.0 - r2);\n"
    "ambientColor *= shade;\n"
    "diffuseColor *= shade;\n";

}  // namespace

struct Scene::Impl {
  ViewOptions options;
  std::unique_ptr<HeadlessContext> context;
  detail::OffscreenWindow offscreen;
  vtkGenericOpenGLRenderWindow* window = offscreen.window;
  vtkNew<vtkRenderer> renderer;

  // Transforms: column frame -> lab (rotation about X), and the panels' offsets.
  vtkNew<vtkTransform> lab;
  vtkNew<vtkTransform> front;      // particle panel overlays, just in front of the particles
  vtkNew<vtkTransform> map;        // the void-fraction panel beside the column
  vtkNew<vtkTransform> map_front;  // overlays on that panel
  vtkNew<vtkTransform> identity;   // lab-frame overlays (scale bar)
  vtkSmartPointer<vtkPolyData> scale_bar = segment(0, 0, 0, 1, 0);
  vtkSmartPointer<vtkActor> scale_bar_actor;

  // Particles.
  vtkNew<vtkPolyData> particles;
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> radius;
  vtkNew<vtkUnsignedCharArray> colours;
  vtkNew<vtkPointGaussianMapper> particle_mapper;
  vtkNew<vtkActor> particle_actor;

  // Gas.
  vtkNew<vtkImageData> cells;    // cell data eps, for the map
  vtkNew<vtkImageData> centres;  // point data eps at the cell centres, for the outlines
  vtkNew<vtkDataSetMapper> map_mapper;
  vtkNew<vtkActor> map_actor;
  vtkNew<vtkContourFilter> contour;
  // Bubble outlines: white over a wider black line, so that they show on the light and the dark
  // colours of both panels.
  vtkSmartPointer<vtkActor> outline_on_particles, outline_on_map, halo_on_particles, halo_on_map;
  vtkNew<vtkPolyData> tracks;  // the tracked bubbles' centroid paths (Snapshot::bubble_paths)
  vtkSmartPointer<vtkActor> tracks_on_map;
  vtkSmartPointer<vtkLookupTable> eps_table = sequential_table(kEpsLow, kEpsHigh);

  // Frame, captions, bars.
  std::vector<vtkSmartPointer<vtkActor>> frame_actors;
  vtkNew<vtkActor> gravity_arrow;
  vtkNew<vtkTextActor> caption;
  vtkNew<vtkTextActor> scale_label;
  vtkNew<vtkTextActor> gravity_label;
  vtkNew<vtkTextActor> particle_title;
  vtkNew<vtkTextActor> map_title;
  vtkNew<vtkScalarBarActor> eps_bar;
  vtkNew<vtkScalarBarActor> velocity_bar;
  vtkNew<vtkLegendBoxActor> legend;
  vtkNew<vtkSphereSource> legend_dot;       // the legend's symbol
  std::vector<std::int32_t> groups_seen;    // distinct groups of the snapshot being drawn
  std::vector<std::int32_t> legend_groups;  // those the legend shows
  std::vector<std::string> legend_names;    // ... under the names they had
  vtkSmartPointer<vtkLookupTable> velocity_table;

  // Geometry of the last frame.
  sim::Box box;
  double map_offset = 0;  // Y offset of the void-fraction panel, m
  double angle_deg = 0;
  double shown_height = 0;  // m of the column drawn (ViewOptions::view_height, at most box.lz)
  bool built = false;
  double built_shown = 0;
  sim::Box built_box;
  bool built_map = false;

  explicit Impl(const ViewOptions& o) : options(o) {
    context = std::make_unique<HeadlessContext>(o.backend, o.width, o.height);
    window->AddRenderer(renderer);
    renderer->SetBackground(1.0, 1.0, 1.0);
    offscreen.attach(*context, o.width, o.height);

    particles->SetPoints(points);
    radius->SetName("radius");
    colours->SetName("colour");
    colours->SetNumberOfComponents(3);
    particles->GetPointData()->AddArray(radius);
    particles->GetPointData()->SetScalars(colours);
    particle_mapper->SetInputData(particles);
    particle_mapper->SetScaleArray("radius");
    particle_mapper->SetScaleFactor(1.0);
    particle_mapper->SetSplatShaderCode(kSphereSplat);
    particle_mapper->SetTriangleScale(1.0f);
    particle_mapper->EmissiveOff();
    particle_mapper->SetColorModeToDirectScalars();
    particle_mapper->ScalarVisibilityOn();
    particle_actor->SetMapper(particle_mapper);
    particle_actor->SetUserTransform(lab);
    renderer->AddActor(particle_actor);

    map_mapper->SetInputData(cells);
    map_mapper->SetLookupTable(eps_table);
    map_mapper->SetScalarModeToUseCellData();
    map_mapper->SetScalarRange(kEpsLow, kEpsHigh);
    map_mapper->UseLookupTableScalarRangeOn();
    map_actor->SetMapper(map_mapper);
    map_actor->SetUserTransform(map);
    map_actor->GetProperty()->LightingOff();
    contour->SetInputData(centres);
    halo_on_particles = line_actor(nullptr, front, 0.0, 0.0, 0.0, 4.5);
    halo_on_map = line_actor(nullptr, map_front, 0.0, 0.0, 0.0, 4.5);
    // Behind the white lines (the camera looks along -X): the depth test keeps white on top.
    for (auto* halo : {halo_on_particles.Get(), halo_on_map.Get()}) halo->SetPosition(-2e-4, 0, 0);
    outline_on_particles = line_actor(nullptr, front, 1.0, 1.0, 1.0, 2.0);
    outline_on_map = line_actor(nullptr, map_front, 1.0, 1.0, 1.0, 2.0);
    tracks_on_map = line_actor(tracks, map_front, 0.95, 0.15, 0.55, 2.5);  // magenta on the map
    scale_bar_actor = line_actor(scale_bar, identity, 0.1, 0.1, 0.1, 3.0);
    renderer->AddActor(scale_bar_actor);
    for (auto* a : {halo_on_particles.Get(), halo_on_map.Get(), outline_on_particles.Get(),
                    outline_on_map.Get()}) {
      static_cast<vtkPolyDataMapper*>(a->GetMapper())->SetInputConnection(contour->GetOutputPort());
    }

    for (auto* t : {caption.Get(), scale_label.Get(), gravity_label.Get(), particle_title.Get(),
                    map_title.Get()})
      renderer->AddActor2D(t);
    particle_title->SetInput("particles");
    map_title->SetInput("gas void fraction");
    caption->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    caption->SetPosition(0.01, 0.955);
    for (auto* t : {scale_label.Get(), gravity_label.Get(), particle_title.Get(), map_title.Get()})
      t->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    for (auto* t : {particle_title.Get(), map_title.Get()})  // placed in pixels (place_camera)
      t->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
    for (auto* t : {particle_title.Get(), map_title.Get(), scale_label.Get()})
      t->GetTextProperty()->SetJustificationToCentered();

    for (auto* bar : {eps_bar.Get(), velocity_bar.Get()}) {
      bar->SetOrientationToVertical();
      bar->SetWidth(0.06);
      bar->SetHeight(0.4);
      bar->UnconstrainedFontSizeOn();
      renderer->AddActor2D(bar);
    }
    eps_bar->SetLookupTable(eps_table);
    const BarTicks eps_ticks = fixed_ticks(kEpsLow, kEpsHigh, 0.1);  // 0.3, 0.4, ... 1.0
    eps_bar->SetNumberOfLabels(eps_ticks.count);
    eps_bar->SetLabelFormat(eps_ticks.format.c_str());
    eps_bar->SetTitle("void fraction");
    renderer->AddActor2D(legend);  // the bars and the legend placed by place_camera
    legend->SetPosition2(0.11, 0.15);
    legend->BorderOff();
    legend_dot->SetThetaResolution(16);
    legend_dot->Update();

    vtkNew<vtkArrowSource> arrow;
    arrow->SetShaftRadius(0.04);
    arrow->SetTipRadius(0.12);
    arrow->SetTipLength(0.3);
    vtkNew<vtkPolyDataMapper> arrow_mapper;
    arrow_mapper->SetInputConnection(arrow->GetOutputPort());
    gravity_arrow->SetMapper(arrow_mapper);
    gravity_arrow->GetProperty()->SetColor(0.2, 0.2, 0.2);
    gravity_arrow->GetProperty()->LightingOff();
    renderer->AddActor(gravity_arrow);
    apply_text_sizes();
  }

  void apply_text_sizes() {
    const int size = std::max(8, std::min(options.height / 32, options.width / 48));
    for (auto* t : {caption.Get(), scale_label.Get(), gravity_label.Get(), particle_title.Get(),
                    map_title.Get()})
      style_text(t->GetTextProperty(), size);
    for (auto* bar : {eps_bar.Get(), velocity_bar.Get()}) {
      style_text(bar->GetLabelTextProperty(), std::max(7, size * 3 / 4));
      style_text(bar->GetTitleTextProperty(), std::max(7, size * 3 / 4));
      bar->GetLabelTextProperty()->ItalicOff();
      bar->GetTitleTextProperty()->ItalicOff();
      bar->GetLabelTextProperty()->ShadowOff();
      bar->GetTitleTextProperty()->ShadowOff();
      bar->GetTitleTextProperty()->BoldOff();
    }
    style_text(legend->GetEntryTextProperty(), std::max(7, size * 3 / 4));
  }

  // Column outline, distributor, scale bar and titles for a box (rebuilt when the box changes).
  void build_frame(const sim::Box& b, bool with_map) {
    for (auto& a : frame_actors) renderer->RemoveActor(a);
    frame_actors.clear();
    const double W = b.ly, H = shown_height, D = b.lx;
    const bool cut = shown_height < b.lz;  // the column goes on above the picture: no lid drawn
    const double x_front = D * 1.01;
    const double plate = 0.015 * H;  // distributor plate thickness as drawn
    const auto add = [&](vtkSmartPointer<vtkActor> a) {
      frame_actors.push_back(a);
      renderer->AddActor(a);
    };
    add(line_actor(rectangle(x_front, 0, W, 0, H, cut), lab, 0.15, 0.15, 0.15, 2.0));
    add(line_actor(filled_rectangle(x_front, -0.02 * W, 1.02 * W, -plate, 0), lab, 0.45, 0.45, 0.45,
                   1.0));
    if (with_map) {
      add(line_actor(rectangle(x_front, map_offset, map_offset + W, 0, H, cut), lab, 0.15, 0.15,
                     0.15, 2.0));
      add(line_actor(
          filled_rectangle(x_front, map_offset - 0.02 * W, map_offset + 1.02 * W, -plate, 0), lab,
          0.45, 0.45, 0.45, 1.0));
    }
  }

  void update_transforms(double angle) {
    lab->Identity();
    if (options.frame == sim::ViewMode::lab) lab->RotateX(-angle);  // column-frame gravity -> -Z
    front->Identity();
    front->Concatenate(lab);
    front->Translate(box.lx * 1.005, 0, 0);
    map->Identity();
    map->Concatenate(lab);
    map->Translate(0, map_offset, 0);
    map_front->Identity();
    map_front->Concatenate(map);
    map_front->Translate(box.lx * 1.005, 0, 0);
  }

  void update_particles(const sim::Snapshot& s) {
    groups_seen.clear();
    // The particles below the top of the picture (all of them unless view_height cuts it).
    vtkIdType n = 0;
    for (std::size_t k = 0; k < s.size(); ++k) n += s.z[k] <= shown_height ? 1 : 0;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(n);
    radius->SetNumberOfTuples(n);
    colours->SetNumberOfTuples(n);
    auto* xyz = static_cast<float*>(points->GetVoidPointer(0));
    float* r = radius->GetPointer(0);
    std::uint8_t* rgb = colours->GetPointer(0);
    const double a = sim::radians(s.angle_deg);
    const double up_y = -std::sin(a), up_z = std::cos(a);  // -g direction in the column frame
    double top = options.speed_max;
    std::int32_t last_group = 0;
    BarTicks ticks;
    if (top <= 0 && options.colour_by != sim::ColourMode::group) {
      // The 98th percentile of |value|, so that a few fast particles do not wash out the rest.
      std::vector<double> v(s.size());
      for (std::size_t i = 0; i < s.size(); ++i)
        v[i] = options.colour_by == sim::ColourMode::speed
                   ? std::sqrt(s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i])
                   : std::abs(s.vy[i] * up_y + s.vz[i] * up_z);
      if (!v.empty()) {
        const auto k = static_cast<std::ptrdiff_t>(0.98 * static_cast<double>(v.size() - 1));
        std::nth_element(v.begin(), v.begin() + k, v.end());
        top = v[static_cast<std::size_t>(k)];
      }
      top = std::max(top, 0.05);
    }
    if (options.colour_by !=
        sim::ColourMode::group) {  // the bar ends on a round value at or above it
      ticks = velocity_ticks(top, options.colour_by == sim::ColourMode::vertical_velocity);
      top = ticks.high;
    }
    std::size_t j = 0;  // the particle's place among those drawn
    for (std::size_t k = 0; k < s.size(); ++k) {
      if (s.z[k] > shown_height) continue;
      xyz[3 * j] = static_cast<float>(s.x[k]);
      xyz[3 * j + 1] = static_cast<float>(s.y[k]);
      xyz[3 * j + 2] = static_cast<float>(s.z[k]);
      r[j] = static_cast<float>(s.radius[k]);
      Rgb c;
      switch (options.colour_by) {
        case sim::ColourMode::group:
          c = group_colour(s.group[k]);
          // The legend's groups (few: the linear search runs on a change of group only).
          if ((j == 0 || s.group[k] != last_group) &&
              std::find(groups_seen.begin(), groups_seen.end(), s.group[k]) == groups_seen.end())
            groups_seen.push_back(s.group[k]);
          last_group = s.group[k];
          break;
        case sim::ColourMode::speed:
          c = speed_colour(std::sqrt(s.vx[k] * s.vx[k] + s.vy[k] * s.vy[k] + s.vz[k] * s.vz[k]) /
                           top);
          break;
        case sim::ColourMode::vertical_velocity:
          c = diverging_colour((s.vy[k] * up_y + s.vz[k] * up_z) / top);
          break;
      }
      rgb[3 * j] = to_byte(c[0]);
      rgb[3 * j + 1] = to_byte(c[1]);
      rgb[3 * j + 2] = to_byte(c[2]);
      ++j;
    }
    points->Modified();
    radius->Modified();
    colours->Modified();
    particles->Modified();

    legend->SetVisibility(options.caption && options.colour_by == sim::ColourMode::group);
    velocity_bar->SetVisibility(options.caption && options.colour_by != sim::ColourMode::group);
    if (options.colour_by == sim::ColourMode::group) {
      // The distinct groups, from the colouring loop above; the legend is rebuilt only when they
      // change (not every frame).
      std::sort(groups_seen.begin(), groups_seen.end());
      if (groups_seen != legend_groups || options.group_names != legend_names) {
        legend_groups = groups_seen;
        legend_names = options.group_names;
        const int shown = static_cast<int>(std::min<std::size_t>(legend_groups.size(), 8));
        legend->SetNumberOfEntries(shown);
        for (int e = 0; e < shown; ++e) {
          const std::int32_t g = legend_groups[static_cast<std::size_t>(e)];
          const Rgb c = group_colour(g);
          double colour[3] = {c[0], c[1], c[2]};
          legend->SetEntry(e, legend_dot->GetOutput(), group_label(options.group_names, g).c_str(),
                           colour);
        }
        legend->SetPosition2(0.21, 0.045 * shown + 0.02);  // placed by place_camera
      }
    } else {
      velocity_table = options.colour_by == sim::ColourMode::speed
                           ? sequential_table(0, top, speed_colour)
                           : diverging_table(top);
      velocity_bar->SetLookupTable(velocity_table);
      velocity_bar->SetNumberOfLabels(ticks.count);
      velocity_bar->SetLabelFormat(ticks.format.c_str());
      velocity_bar->SetTitle(
          options.colour_by == sim::ColourMode::speed ? "speed, m/s" : "vertical velocity, m/s");
    }
  }

  void update_gas(const sim::GasField& g) {
    const bool show = options.voidage_map && !g.empty();
    map_actor->SetVisibility(show);
    eps_bar->SetVisibility(show && options.caption);
    const bool outlines = !g.empty() && options.bubble_eps > 0 && options.bubble_eps < 1;
    outline_on_particles->SetVisibility(outlines);
    outline_on_map->SetVisibility(outlines && show);
    halo_on_particles->SetVisibility(outlines);
    halo_on_map->SetVisibility(outlines && show);
    if (g.empty()) return;
    // The rows of cells below the top of the picture (row-major: Y fastest, Z slowest).
    const int nz = std::clamp(static_cast<int>(std::ceil(shown_height / g.dz - 1e-9)), 1, g.nz);
    const auto drawn = static_cast<std::size_t>(g.ny) * static_cast<std::size_t>(nz);
    cells->SetDimensions(1, g.ny + 1, nz + 1);
    cells->SetSpacing(1, g.dy, g.dz);
    cells->SetOrigin(map_x(), 0, 0);
    vtkNew<vtkFloatArray> eps;
    eps->SetName("eps");
    eps->SetNumberOfTuples(static_cast<vtkIdType>(drawn));
    for (std::size_t c = 0; c < drawn; ++c)
      eps->SetValue(static_cast<vtkIdType>(c), static_cast<float>(g.eps[c]));
    cells->GetCellData()->SetScalars(eps);
    cells->Modified();
    centres->SetDimensions(1, g.ny, nz);
    centres->SetSpacing(1, g.dy, g.dz);
    centres->SetOrigin(0, 0.5 * g.dy, 0.5 * g.dz);
    centres->GetPointData()->SetScalars(eps);
    centres->Modified();
    contour->SetValue(0, options.bubble_eps);
  }

  // The paths as polylines through their centroids (at x = 0, like the outlines' contour).
  void update_tracks(const std::vector<sim::BubblePath>& paths) {
    vtkNew<vtkPoints> centroids;
    vtkNew<vtkCellArray> lines;
    for (const sim::BubblePath& p : paths) {
      if (p.y.size() < 2) continue;
      lines->InsertNextCell(static_cast<vtkIdType>(p.y.size()));
      for (std::size_t i = 0; i < p.y.size(); ++i)
        lines->InsertCellPoint(centroids->InsertNextPoint(0.0, p.y[i], p.z[i]));
    }
    tracks->SetPoints(centroids);
    tracks->SetLines(lines);
    tracks->Modified();
    tracks_on_map->SetVisibility(map_actor->GetVisibility() && lines->GetNumberOfCells() > 0);
  }

  // The void map lies in the column's front face (just behind its outlines and the bubble
  // contours, 1.005-1.01 D), so that a perspective view of a deep column draws it the size of its
  // outline.
  double map_x() const { return 0.99 * box.lx; }

  void place_camera() {
    // Bounds of the drawn column(s) in the lab frame, plus margins for titles and the scale bar.
    const double W = box.ly, H = shown_height;  // the drawn part of the column
    const double y1 = map_actor->GetVisibility() ? map_offset + W : W;
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (double y : {-0.02 * W, y1 + 0.02 * W})
      for (double z : {-0.02 * H, 1.0 * H}) {
        double p[3] = {0, y, z};
        lab->TransformPoint(p, p);
        for (int d = 0; d < 3; ++d) {
          lo[d] = std::min(lo[d], p[d]);
          hi[d] = std::max(hi[d], p[d]);
        }
      }
    const int text_px = std::max(8, std::min(options.height / 32, options.width / 48));
    FrameFit fit = fit_frame(lo[1], hi[1], lo[2], hi[2], options.width, options.height, text_px);
    const double aspect = static_cast<double>(options.width) / options.height;
    const double scale = fit.scale, centre_y = fit.centre_y, centre_z = fit.centre_z;
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->SetFocalPoint(0.5 * box.lx, centre_y, centre_z);
    cam->SetPosition(0.5 * box.lx + 10 * H, centre_y, centre_z);
    cam->SetViewUp(0, 0, 1);
    if (options.three_d) {
      // The fit's frame is the front face's: the focal plane there draws it as fitted, whatever the
      // depth (the column's back, further away, draws smaller, inside it).
      cam->ParallelProjectionOff();
      cam->SetViewAngle(30);
      const double distance = scale / std::tan(sim::radians(15.0));
      cam->SetFocalPoint(box.lx, centre_y, centre_z);
      cam->SetPosition(box.lx + distance, centre_y, centre_z);
      cam->Azimuth(options.azimuth_deg);
      cam->Elevation(options.elevation_deg);
      cam->OrthogonalizeViewUp();
      fit.side_x = detail::fit_perspective(renderer, lab, box,
                                           {fit, y1, H, text_px, options.width, options.height});
    } else {
      cam->ParallelProjectionOn();
      cam->SetParallelScale(scale);
    }
    cam->Zoom(options.zoom);
    renderer->ResetCameraClippingRange();

    // Scale bar: horizontal in the picture, 2.4 text heights below the lowest point (under the
    // titles), from the leftmost point; its label 1.5 text heights under it (a line of text is
    // about 1.2 text heights tall; layout.h leaves room for both).
    const double per_px = fit.per_px / options.zoom;  // m per pixel
    const double bar = scale_bar_length(W);
    const double z_bar = lo[2] - 2.4 * text_px * per_px;
    const double label_gap = 1.5 * text_px * per_px;
    vtkPoints* bp = scale_bar->GetPoints();
    bp->SetPoint(0, box.lx * 1.01, lo[1], z_bar);
    bp->SetPoint(1, box.lx * 1.01, lo[1] + bar, z_bar);
    bp->Modified();
    scale_bar->Modified();
    scale_bar_actor->SetVisibility(options.caption);
    scale_label->SetInput(format("%.0f mm", bar * 1000).c_str());
    scale_label->GetPositionCoordinate()->SetValue(box.lx, lo[1] + 0.5 * bar, z_bar - label_gap);
    // Titles on one line under the lowest distributor corner, each centred under its panel as far
    // as the title before it allows (a tilted pair of panels sits close together).
    const auto display = [&](vtkTransform* t, double y, double z) {
      double p[3] = {box.lx, y, z};
      t->TransformPoint(p, p);
      renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
      renderer->WorldToDisplay();
      double d[3];
      renderer->GetDisplayPoint(d);
      return std::array<double, 2>{d[0], d[1]};
    };
    double lowest = 1e300;
    std::vector<TitleBox> titles;
    std::vector<vtkTextActor*> title_actors = {particle_title};
    if (map_actor->GetVisibility()) title_actors.push_back(map_title);
    for (vtkTextActor* text : title_actors) {
      vtkTransform* t = text == particle_title.Get() ? lab.Get() : map.Get();
      const double plate = -0.015 * H;
      for (double y : {-0.02 * W, 1.02 * W}) lowest = std::min(lowest, display(t, y, plate)[1]);
      const double chars = static_cast<double>(std::string(text->GetInput()).size());
      titles.push_back({display(t, 0.5 * W, plate)[0], 0.55 * text_px * chars});
    }
    const std::vector<double> title_x = spread_titles(titles, 1.0 * text_px);
    for (std::size_t k = 0; k < title_actors.size(); ++k)
      title_actors[k]->SetPosition(title_x[k], lowest - 1.6 * text_px);

    // The side block right of the drawing (layout.h): the legend at its left edge, the colour
    // bars 0.13 of the width in, the gravity arrow between them: a unit arrow along +X rotated to
    // -Z (lab).
    // (the legend sits as low as the panel titles: right of the last one where that reaches
    // further than the drawing, as under a pair of narrow upright panels)
    double titles_right = 0;
    for (std::size_t k = 0; k < titles.size(); ++k)
      titles_right = std::max(titles_right, title_x[k] + 0.5 * titles[k].width);
    legend->SetPosition(std::max(fit.side_x, (titles_right + kSideGap * text_px) / options.width),
                        0.05);
    eps_bar->SetPosition(fit.side_x + 0.13, 0.5);
    velocity_bar->SetPosition(fit.side_x + 0.13, 0.05);
    double length = 0.2 * scale;
    const double view_left = centre_y - scale * aspect;
    double ax = 0.5 * box.lx, ay = view_left + (fit.side_x + 0.05) * 2 * scale * aspect,
           az = centre_z;
    if (options.three_d) {
      // In the focal plane at the side block's place in the picture, 0.2 of the focal plane's
      // half-height long (before the zoom, as the front view's): where the fitted camera sees it.
      const double at[2] = {(fit.side_x + 0.05) * options.width, 0.5 * options.height};
      const std::array<double, 3> a = detail::focal_plane_point(renderer, at);
      ax = a[0], ay = a[1], az = a[2];
      length = 0.2 * options.zoom * cam->GetDistance() *
               std::tan(sim::radians(0.5 * cam->GetViewAngle()));
    }
    gravity_arrow->SetVisibility(options.caption);
    gravity_arrow->SetOrientation(0, 0, 0);
    gravity_arrow->SetScale(length, length, length);
    if (options.frame == sim::ViewMode::lab) {
      gravity_arrow->SetPosition(ax, ay, az + 0.5 * length);
      gravity_arrow->RotateY(90);  // +X -> -Z
    } else {
      // In the column frame gravity is g0 (0, sin theta, -cos theta).
      const double a = sim::radians(angle_deg);
      gravity_arrow->SetPosition(ax, ay - 0.5 * length * std::sin(a),
                                 az + 0.5 * length * std::cos(a));
      gravity_arrow->RotateY(90);                           // +X -> -Z, then about the world X
      gravity_arrow->RotateWXYZ(angle_deg, 1.0, 0.0, 0.0);  // axis: -Z -> (0, sin, -cos)
    }
    gravity_label->SetVisibility(options.caption);
    gravity_label->SetInput("g");
    gravity_label->GetPositionCoordinate()->SetValue(ax, ay + 0.25 * length, az + 0.6 * length);
  }

  void to_pixel(const double column[3], vtkTransform* t, PixelPoint& out) const {
    double p[3] = {column[0], column[1], column[2]};
    t->TransformPoint(p, p);
    renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
    renderer->WorldToDisplay();
    double d[3];
    renderer->GetDisplayPoint(d);
    out.x = d[0];
    out.y = options.height - 1 - d[1];
  }
};

Scene::Scene(const ViewOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Scene::~Scene() {
  impl_->context->make_current();
  impl_->window->Finalize();
}

void Scene::set_options(const ViewOptions& options) {
  if (options.backend != impl_->options.backend)
    throw std::invalid_argument("Scene::set_options: the backend is fixed when the scene is made");
  const bool resized =
      options.width != impl_->options.width || options.height != impl_->options.height;
  impl_->options = options;
  if (resized) {
    impl_->context->resize(options.width, options.height);
    impl_->window->SetSize(options.width, options.height);
  }
  impl_->apply_text_sizes();
  impl_->built = false;
}

const ViewOptions& Scene::options() const { return impl_->options; }
sim::RenderBackend Scene::backend() const { return impl_->options.backend; }

Image Scene::render(const sim::Snapshot& s) {
  Impl& m = *impl_;
  m.context->make_current();
  const bool with_map = m.options.voidage_map && !s.gas.empty();
  m.box = s.box;
  m.angle_deg = s.angle_deg;
  m.map_offset = s.box.ly * 1.3;
  m.shown_height = m.options.view_height > 0 ? std::min(m.options.view_height, s.box.lz) : s.box.lz;
  m.update_transforms(s.angle_deg);
  if (!m.built || m.built_box.ly != s.box.ly || m.built_box.lz != s.box.lz ||
      m.built_box.lx != s.box.lx || m.built_map != with_map || m.built_shown != m.shown_height) {
    m.build_frame(s.box, with_map);
    m.built = true;
    m.built_box = s.box;
    m.built_map = with_map;
    m.built_shown = m.shown_height;
  }
  m.update_particles(s);
  m.update_gas(s.gas);
  m.particle_actor->Modified();
  m.map_actor->Modified();
  m.caption->SetVisibility(m.options.caption);
  m.scale_label->SetVisibility(m.options.caption);
  m.particle_title->SetVisibility(m.options.caption);
  m.map_title->SetVisibility(m.options.caption && with_map);
  char text[160];
  // One clock for users: the time since the gas went on (without gas: since pouring, said so).
  if (s.time_since_gas_on >= 0)
    std::snprintf(text, sizeof text, "t = %.3f s    U = %.2f m/s    angle = %.1f deg    N = %zu",
                  s.time_since_gas_on, s.inlet_velocity, s.angle_deg, s.size());
  else
    std::snprintf(text, sizeof text,
                  "t = %.3f s since pouring (no gas)    angle = %.1f deg    N = %zu", s.time,
                  s.angle_deg, s.size());
  m.caption->SetInput(text);
  if (with_map && !m.renderer->HasViewProp(m.map_actor)) {
    m.renderer->AddActor(m.map_actor);
  }
  if (!with_map && m.renderer->HasViewProp(m.map_actor)) m.renderer->RemoveActor(m.map_actor);
  m.update_tracks(s.bubble_paths);
  for (auto* a : {m.halo_on_particles.Get(), m.halo_on_map.Get(), m.outline_on_particles.Get(),
                  m.outline_on_map.Get(), m.tracks_on_map.Get()})
    if (!m.renderer->HasViewProp(a)) m.renderer->AddActor(a);
  m.place_camera();
  m.window->Render();

  return m.offscreen.read(m.options.width, m.options.height);
}

PixelPoint Scene::particle_pixel(double y, double z) const {
  PixelPoint out;
  const double p[3] = {0.5 * impl_->box.lx, y, z};
  impl_->to_pixel(p, impl_->lab, out);
  return out;
}

PixelPoint Scene::voidage_pixel(double y, double z) const {
  PixelPoint out;
  const double p[3] = {impl_->map_x(), y, z};
  impl_->to_pixel(p, impl_->map, out);
  return out;
}

}  // namespace render
