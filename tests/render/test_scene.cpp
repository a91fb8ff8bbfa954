// Offscreen rendering on both headless backends (OSMesa, EGL surfaceless): the picture is not
// blank, the tracer groups and a known bubble appear where they are, a splat has the particle's
// true radius, both backends agree, and a small scene matches its golden image.
//
// Golden image: assets/golden/scene_320x180.png, made by this test with
// FLUIDBED_UPDATE_GOLDEN=1. Mesa is pinned by Debian 12 and repeated renders are bit-identical,
// but the comparison (vtkImageDifference: two pixels' shift, VTK's regression threshold) leaves
// room for a rasteriser update that moves edge pixels.
#include "render/font.h"
#include "render/image_compare.h"
#include "render/palette.h"
#include "render/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

using sim::RenderBackend;

sim::Snapshot column(double width = 0.15, double depth = 0.02, double height = 1.0) {
  sim::Snapshot s;
  s.box.lx = depth;
  s.box.ly = width;
  s.box.lz = height;
  return s;
}

void add_particle(sim::Snapshot& s, double x, double y, double z, double r, int group,
                  double vz = 0) {
  for (auto* a : {&s.vx, &s.vy, &s.wx, &s.wy, &s.wz, &s.fx, &s.fy, &s.fz}) a->push_back(0);
  s.x.push_back(x);
  s.y.push_back(y);
  s.z.push_back(z);
  s.vz.push_back(vz);
  s.radius.push_back(r);
  s.group.push_back(group);
}

// A packed layer of 4 mm particles filling y in [0, W], z in [0, h]: group 0 left, 1 right.
sim::Snapshot split_bed(double h = 0.3) {
  sim::Snapshot s = column();
  const double d = 0.004;
  for (double z = d / 2; z < h; z += d)
    for (double y = d / 2; y < s.box.ly; y += d)
      for (double x = d / 2; x < s.box.lx; x += d)
        add_particle(s, x, y, z, d / 2, y < s.box.ly / 2 ? 0 : 1);
  return s;
}

// A gas field of 15 x 100 cells at eps 0.42 with one bubble of eps 1 around (y0, z0).
sim::GasField gas_with_bubble(const sim::Snapshot& s, double y0, double z0, double radius) {
  sim::GasField g;
  g.ny = 15;
  g.nz = 100;
  g.dy = s.box.ly / g.ny;
  g.dz = s.box.lz / g.nz;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) {
      const double y = (j + 0.5) * g.dy, z = (k + 0.5) * g.dz;
      g.eps.push_back(std::hypot(y - y0, z - z0) < radius ? 1.0 : 0.42);
    }
  for (auto* a : {&g.pressure, &g.uy, &g.uz, &g.drag_y, &g.drag_z}) a->assign(g.eps.size(), 0);
  return g;
}

double luminance(const std::uint8_t* p) {
  return (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
}

double luminance_stddev(const render::Image& im) {
  double sum = 0, sum2 = 0;
  const double n = static_cast<double>(im.width) * im.height;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const double l = luminance(im.pixel(x, y));
      sum += l;
      sum2 += l * l;
    }
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

// Mean colour (0..1) of a (2h+1)^2 window around a pixel.
render::Rgb window_mean(const render::Image& im, render::PixelPoint p, int h = 2) {
  render::Rgb c{0, 0, 0};
  int count = 0;
  for (int dy = -h; dy <= h; ++dy)
    for (int dx = -h; dx <= h; ++dx) {
      const int x = static_cast<int>(std::lround(p.x)) + dx;
      const int y = static_cast<int>(std::lround(p.y)) + dy;
      if (x < 0 || y < 0 || x >= im.width || y >= im.height) continue;
      for (int k = 0; k < 3; ++k) c[k] += im.pixel(x, y)[k] / 255.0f;
      ++count;
    }
  for (auto& v : c) v /= static_cast<float>(std::max(count, 1));
  return c;
}

// Cosine similarity of two colours as directions (shading scales a colour, not its direction).
double similarity(const render::Rgb& a, const render::Rgb& b) {
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  return dot / std::max(na * nb, 1e-12);
}

// Of the coloured pixels (not near-white background) in a (2h+1)^2 window, the fraction whose
// colour direction is nearer to `a` than to `b`.
double fraction_nearer(const render::Image& im, render::PixelPoint p, const render::Rgb& a,
                       const render::Rgb& b, int h = 4) {
  int nearer = 0, coloured = 0;
  for (int dy = -h; dy <= h; ++dy)
    for (int dx = -h; dx <= h; ++dx) {
      const int x = static_cast<int>(std::lround(p.x)) + dx;
      const int y = static_cast<int>(std::lround(p.y)) + dy;
      if (x < 0 || y < 0 || x >= im.width || y >= im.height) continue;
      const std::uint8_t* q = im.pixel(x, y);
      const render::Rgb c{q[0] / 255.0f, q[1] / 255.0f, q[2] / 255.0f};
      if (c[0] + c[1] + c[2] > 2.7f) continue;  // background between the spheres
      ++coloured;
      nearer += similarity(c, a) > similarity(c, b) ? 1 : 0;
    }
  return coloured > 0 ? static_cast<double>(nearer) / coloured : 0.0;
}

double distance(const render::Rgb& a, const render::Rgb& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

render::ViewOptions small(sim::RenderBackend backend) {
  render::ViewOptions o;
  o.backend = backend;
  o.width = 320;
  o.height = 180;
  return o;
}

// A 640 x 360 picture on OSMesa without bubble outlines: for measuring where things are drawn.
render::ViewOptions plain_640x360() {
  render::ViewOptions o = small(sim::RenderBackend::osmesa);
  o.width = 640;
  o.height = 360;
  o.bubble_eps = 0;
  return o;
}

class SceneOn : public ::testing::TestWithParam<sim::RenderBackend> {};

TEST_P(SceneOn, ImageIsNotBlank) {
  render::Scene scene(small(GetParam()));
  sim::Snapshot s = split_bed();
  s.gas = gas_with_bubble(s, 0.05, 0.15, 0.03);
  const render::Image im = scene.render(s);
  ASSERT_EQ(im.width, 320);
  ASSERT_EQ(im.height, 180);
  // Silent failures (e.g. glvnd's libGL ahead of OSMesa) give an all-black image: std 0.
  EXPECT_GT(luminance_stddev(im), 0.05);
}

TEST_P(SceneOn, GroupColoursAppearWhereTheirParticlesAre) {
  render::ViewOptions o = small(GetParam());
  o.width = 400;
  o.height = 400;
  o.frame = sim::ViewMode::column;
  o.voidage_map = false;
  o.caption = false;
  render::Scene scene(o);
  const sim::Snapshot s = split_bed();
  const render::Image im = scene.render(s);
  const render::Rgb g0 = render::group_colour(0), g1 = render::group_colour(1);
  for (double z : {0.05, 0.15, 0.25}) {
    // Every coloured pixel of a 9 x 9 window a quarter width in from either wall.
    EXPECT_EQ(fraction_nearer(im, scene.particle_pixel(0.25 * s.box.ly, z), g0, g1), 1.0)
        << "z = " << z;
    EXPECT_EQ(fraction_nearer(im, scene.particle_pixel(0.75 * s.box.ly, z), g1, g0), 1.0)
        << "z = " << z;
  }
  // Above the bed: background (white).
  const render::Rgb above = window_mean(im, scene.particle_pixel(0.5 * s.box.ly, 0.6));
  EXPECT_GT(above[0] + above[1] + above[2], 2.9);
}

TEST_P(SceneOn, VoidFractionMapShowsTheBubbleWhereItIs) {
  render::ViewOptions o = small(GetParam());
  o.width = 640;
  o.height = 360;
  o.caption = false;
  o.bubble_eps = 0;  // no outline over the sampled pixels
  for (const auto frame : {sim::ViewMode::column, sim::ViewMode::lab}) {
    o.frame = frame;
    render::Scene scene(o);
    sim::Snapshot s = split_bed(0.2);
    s.angle_deg = 30;
    const double y0 = 0.04, z0 = 0.12;
    s.gas = gas_with_bubble(s, y0, z0, 0.03);
    const render::Image im = scene.render(s);
    const render::Rgb bubble = render::sequential_colour(1.0);
    const render::Rgb dense = render::sequential_colour((0.42 - 0.3) / 0.7);
    EXPECT_LT(distance(window_mean(im, scene.voidage_pixel(y0, z0)), bubble), 0.05);
    EXPECT_LT(distance(window_mean(im, scene.voidage_pixel(0.12, 0.12)), dense), 0.05);
    EXPECT_LT(distance(window_mean(im, scene.voidage_pixel(y0, 0.3)), dense), 0.05);
  }
}

TEST_P(SceneOn, SplatHasTheTrueRadius) {
  render::ViewOptions o = small(GetParam());
  o.width = o.height = 400;
  o.frame = sim::ViewMode::column;
  o.voidage_map = false;
  o.caption = false;
  render::Scene scene(o);
  sim::Snapshot s = column(0.15, 0.02, 0.3);
  add_particle(s, 0.01, 0.075, 0.15, 0.03, 2);
  const render::Image im = scene.render(s);
  const render::PixelPoint c = scene.particle_pixel(0.075, 0.15);
  const render::PixelPoint e = scene.particle_pixel(0.075 + 0.03, 0.15);
  const double expected = std::abs(e.x - c.x);
  ASSERT_GT(expected, 10.0);
  // Walk right from the centre until the pixel is background (white).
  const int y = static_cast<int>(std::lround(c.y));
  int x = static_cast<int>(std::lround(c.x));
  while (x < im.width - 1 && luminance(im.pixel(x, y)) < 0.95) ++x;
  EXPECT_NEAR(x - c.x, expected, 1.5) << "expected radius " << expected << " px";
}

TEST_P(SceneOn, SpeedColouringAndThreeDViewRender) {
  render::ViewOptions o = small(GetParam());
  o.colour_by = sim::ColourMode::vertical_velocity;
  o.three_d = true;
  o.azimuth_deg = 35;
  o.elevation_deg = 20;
  render::Scene scene(o);
  sim::Snapshot s = column();
  for (int i = 0; i < 400; ++i) add_particle(s, 0.01, 0.01 + 0.0003 * i, 0.1, 0.002, 0, i - 200.0);
  EXPECT_GT(luminance_stddev(scene.render(s)), 0.05);
  o.colour_by = sim::ColourMode::speed;
  o.width = 200;  // a resize keeps the scene usable
  scene.set_options(o);
  const render::Image im = scene.render(s);
  EXPECT_EQ(im.width, 200);
  EXPECT_GT(luminance_stddev(im), 0.05);
}

INSTANTIATE_TEST_SUITE_P(Backends, SceneOn,
                         ::testing::Values(sim::RenderBackend::osmesa, sim::RenderBackend::egl),
                         [](const auto& param_info) {
                           return std::string(render::backend_name(param_info.param));
                         });

// The split bed at 4 m/s with a bubble in its gas, t seconds after the gas went on (the caption's
// clock) and as long after pouring.
sim::Snapshot bubbling_bed(double t) {
  sim::Snapshot s = split_bed(0.25);
  s.time = t;
  s.time_since_gas_on = t;
  s.inlet_velocity = 4;
  s.gas = gas_with_bubble(s, 0.05, 0.12, 0.035);
  return s;
}

// A small tilted scene with gas, the caption and the legend, on the given backend.
render::Image golden_scene(sim::RenderBackend backend) {
  render::Scene scene(small(backend));
  sim::Snapshot s = bubbling_bed(0.125);
  s.angle_deg = 20;
  return scene.render(s);
}

// A tracked bubble's path is drawn on the map in magenta (0.95, 0.15, 0.55); none without paths.
TEST(BubbleTracks, PathsAreDrawnOnTheMap) {
  render::Scene scene(small(sim::RenderBackend::osmesa));
  sim::Snapshot s = bubbling_bed(0.1);
  const auto magenta = [](const render::Image& im) {
    int n = 0;
    for (std::size_t i = 0; i < im.rgba.size(); i += 4)
      n += im.rgba[i] > 200 && im.rgba[i + 1] < 90 && im.rgba[i + 2] > 100 && im.rgba[i + 2] < 190;
    return n;
  };
  EXPECT_EQ(magenta(scene.render(s)), 0);
  s.bubble_paths = {{7, {0.05, 0.05, 0.05}, {0.01, 0.06, 0.12}}};
  EXPECT_GT(magenta(scene.render(s)), 10);
}

// output.view_height: the picture shows the column up to that height, magnified to fill it; the
// particles and gas cells above are left out (here a large particle and a bubble just above the
// cut, both drawn when the whole column is shown).
TEST(ViewHeight, CropsTheFreeboardAndWhatIsInIt) {
  render::ViewOptions o = plain_640x360();
  o.caption = false;
  sim::Snapshot s = split_bed(0.2);
  const double y0 = 0.075, z_above = 0.415, cut = 0.4;
  add_particle(s, 0.01, y0, z_above, 0.008, 1);
  s.gas = gas_with_bubble(s, y0, z_above, 0.012);
  const render::Rgb bubble = render::sequential_colour(1.0);
  const render::Rgb particle = render::group_colour(1);

  render::Scene whole(o);
  const render::Image full = whole.render(s);
  const double full_px = whole.particle_pixel(y0, 0).y - whole.particle_pixel(y0, cut).y;
  EXPECT_GT(similarity(window_mean(full, whole.particle_pixel(y0, z_above), 1), particle), 0.97);
  const render::Rgb dense = render::sequential_colour((0.42 - 0.3) / 0.7);
  const render::Rgb map_colour = window_mean(full, whole.voidage_pixel(y0, z_above), 1);
  EXPECT_LT(distance(map_colour, bubble), 0.5 * distance(map_colour, dense));

  o.view_height = cut;
  render::Scene cropped(o);
  const render::Image im = cropped.render(s);
  const double cropped_px = cropped.particle_pixel(y0, 0).y - cropped.particle_pixel(y0, cut).y;
  // 0.4 m of 1.0 m fills the height: about 2.5x larger (less the margins' share).
  EXPECT_GT(cropped_px, 2.0 * full_px);
  const render::PixelPoint p = cropped.particle_pixel(y0, z_above),
                           m = cropped.voidage_pixel(y0, z_above);
  ASSERT_GT(p.y, 0);  // inside the picture, above the cut: the background shows there
  ASSERT_GT(m.y, 0);
  EXPECT_GT(luminance(im.pixel(static_cast<int>(p.x), static_cast<int>(p.y))), 0.95);
  EXPECT_GT(luminance(im.pixel(static_cast<int>(m.x), static_cast<int>(m.y))), 0.95);
  // Below the cut the bed is still drawn in its colours.
  EXPECT_GT(fraction_nearer(im, cropped.particle_pixel(0.12, 0.1), render::group_colour(1),
                            render::group_colour(0)),
            0.8);
}

// The 3-D view of a square column (D = W): the void map lies in the column's front face, so it is
// as wide as the row of particles along that face beside it. (Drawn at the back of the column, as
// it was, the map came out narrower than its outline and off it.)
TEST(ThreeDView, TheVoidMapOfADeepColumnIsAsWideAsItsFace) {
  render::ViewOptions o = plain_640x360();
  o.caption = false;
  o.three_d = true;
  sim::Snapshot s = column(0.24, 0.24, 0.3);
  const double r = 0.003, z0 = 0.15;
  for (double y = r; y < s.box.ly; y += 2 * r) add_particle(s, s.box.lx - r, y, z0, r, 0);
  s.gas = gas_with_bubble(s, 0.12, z0, 1.0);  // eps = 1 in every cell
  render::Scene scene(o);
  const render::Image im = scene.render(s);
  const int row = static_cast<int>(std::lround(scene.voidage_pixel(0.12, z0).y));
  // The gap between the panels (1.0 W to 1.3 W of the lab's Y): left of it the particles.
  const double split = scene.voidage_pixel(-0.15 * s.box.ly, z0).x;
  const render::Rgb bead = render::group_colour(0), eps1 = render::sequential_colour(1.0);
  int p0 = im.width, p1 = -1, m0 = im.width, m1 = -1;
  for (int x = 0; x < im.width; ++x) {
    const std::uint8_t* q = im.pixel(x, row);
    const render::Rgb c{q[0] / 255.0f, q[1] / 255.0f, q[2] / 255.0f};
    if (x < split && c[0] + c[1] + c[2] > 0.3f && similarity(c, bead) > 0.98) {
      p0 = std::min(p0, x);
      p1 = std::max(p1, x);
    }
    if (x > split && distance(c, eps1) < 0.1) {
      m0 = std::min(m0, x);
      m1 = std::max(m1, x);
    }
  }
  ASSERT_GT(p1, p0);
  ASSERT_GT(m1, m0);
  const double particles = p1 - p0 + 1, map = m1 - m0 + 1;
  EXPECT_GT(particles, 100);  // the face fills a good part of the picture
  // Within 3% and 2 px (the splats' shaded rims, the map's edge pixels).
  EXPECT_NEAR(map, particles, 0.03 * particles + 2) << "map " << map << " px, face " << particles;
  // And where voidage_pixel() says its edges are.
  EXPECT_NEAR(m0, scene.voidage_pixel(0, z0).x, 2);
  EXPECT_NEAR(m1, scene.voidage_pixel(s.box.ly, z0).x, 2);
}

TEST(ThreeDView, ATallDeepColumnTurnedAsideStaysOutOfTheCaption) {
  // 0.12 x 0.12 x 0.3 m seen from 30 degrees aside and 15 above: the nearer corners draw larger
  // than the front face the front view's fit is made for, and (before the camera was fitted to
  // every corner) the void map ran up through the caption's band to the picture's top. Its
  // picture now lies below the caption (1.8 text heights) and still fills most of the room.
  render::ViewOptions o = plain_640x360();
  o.three_d = true;
  o.azimuth_deg = 30;
  o.elevation_deg = 15;
  sim::Snapshot s = column(0.12, 0.12, 0.3);
  s.gas = gas_with_bubble(s, 0.06, 0.15, 1.0);  // eps = 1 in every cell: the map all one colour
  render::Scene scene(o);
  const render::Image im = scene.render(s);
  const render::Rgb eps1 = render::sequential_colour(1.0);
  int top = im.height, bottom = -1;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const std::uint8_t* q = im.pixel(x, y);
      if (distance(render::Rgb{q[0] / 255.0f, q[1] / 255.0f, q[2] / 255.0f}, eps1) < 0.1) {
        top = std::min(top, y);
        bottom = std::max(bottom, y);
      }
    }
  const int text_px = std::max(8, std::min(o.height / 32, o.width / 48));
  ASSERT_GT(bottom, top);
  EXPECT_GE(top, 1.8 * text_px) << "the map's top row";
  // The room between the caption and the 4.4 text heights below: the map spans most of it.
  EXPECT_GT(bottom - top, 0.6 * (o.height - 6.2 * text_px));
}

// The typeface set at start is the one drawn (DejaVu Sans from fonts-dejavu-core, which the setup
// script installs); unset, VTK's Arial (the golden image's).
TEST(Caption, IsDrawnInTheFontInUse) {
  const std::filesystem::path dejavu = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  if (!std::filesystem::exists(dejavu)) GTEST_SKIP() << dejavu << " is not installed";
  const sim::Snapshot s = bubbling_bed(0.1);
  const auto draw = [&] { return render::Scene(small(sim::RenderBackend::osmesa)).render(s); };
  const render::Image arial = draw();
  render::use_font_file(dejavu);  // for the scenes made from now on
  const render::Image own = draw();
  render::use_font_file({});
  const render::Image again = draw();
  EXPECT_FALSE(own.rgba == arial.rgba);
  EXPECT_TRUE(again.rgba == arial.rgba);
}

// One clock: the caption shows the time since the gas went on, whatever the time since pouring.
TEST(Caption, CountsFromGasOn) {
  render::Scene scene(small(sim::RenderBackend::osmesa));
  sim::Snapshot s = bubbling_bed(0.1);
  s.time = 0.5;
  const render::Image a = scene.render(s);
  s.time = 0.9;  // a longer pour: the same caption
  const render::Image b = scene.render(s);
  s.time_since_gas_on = 0.3;  // later in the run: another caption
  const render::Image c = scene.render(s);
  EXPECT_TRUE(a.rgba == b.rgba);
  EXPECT_FALSE(a.rgba == c.rgba);
}

TEST(Golden, BothBackendsMatchTheGoldenImage) {
  const std::filesystem::path golden =
      std::filesystem::path(FLUIDBED_SOURCE_DIR) / "assets/golden/scene_320x180.png";
  const render::Image osmesa = golden_scene(sim::RenderBackend::osmesa);
  if (std::getenv("FLUIDBED_UPDATE_GOLDEN") != nullptr) {
    std::filesystem::create_directories(golden.parent_path());
    render::write_png(osmesa, golden, 9);
    GTEST_SKIP() << "wrote " << golden;
  }
  // Compared as VTK's regression tests compare (render::compare_images, vtkImageDifference).
  const render::Image expected = render::read_png(golden);
  for (const auto backend : {sim::RenderBackend::osmesa, sim::RenderBackend::egl}) {
    const render::Image im = backend == sim::RenderBackend::osmesa ? osmesa : golden_scene(backend);
    ASSERT_EQ(im.width, expected.width);
    ASSERT_EQ(im.height, expected.height);
    EXPECT_LE(render::compare_images(im, expected).thresholded_error, render::kRegressionThreshold)
        << render::backend_name(backend);
  }
  // The comparison tells a changed picture apart: the same bed 5 degrees steeper fails it.
  render::Scene scene(small(sim::RenderBackend::osmesa));
  sim::Snapshot s = bubbling_bed(0.125);
  s.angle_deg = 25;
  EXPECT_GT(render::compare_images(scene.render(s), expected).thresholded_error,
            render::kRegressionThreshold);
}

}  // namespace
