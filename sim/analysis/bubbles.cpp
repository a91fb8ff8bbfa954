// Bubble detection and tracking; see bubbles.h.
#include "sim/analysis/bubbles.h"

#include "sim/analysis/bubble_volume.h"
#include "sim/analysis/checks.h"
#include "sim/analysis/regions.h"
#include "sim/analysis/statistics.h"
#include "sim/angles.h"
#include "sim/case.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

namespace sim {

using namespace analysis_detail;

namespace {

void require_eps_field(const GasField& g) {
  const auto cells =
      static_cast<std::size_t>(std::max(g.ny, 0)) * static_cast<std::size_t>(std::max(g.nz, 0));
  require(g.ny > 0 && g.nz > 0 && !g.empty(), "bubbles: empty gas field (the gas is off)");
  require(g.eps.size() == cells, "bubbles: eps must hold ny * nz cells");
  require(g.dy > 0 && g.dz > 0, "bubbles: cell size dy, dz must be > 0");
}

// The bubble a closed-off region makes (centroid, size and shape from its cells).
Bubble bubble_of(const CellRegion& r, const GasField& g) {
  Bubble b;
  b.cells = static_cast<int>(r.cells.size());
  double sy = 0, sz = 0;
  for (const std::size_t c : r.cells) {
    const auto j = static_cast<int>(c % static_cast<std::size_t>(g.ny));
    const auto k = static_cast<int>(c / static_cast<std::size_t>(g.ny));
    sy += (j + 0.5) * g.dy;
    sz += (k + 0.5) * g.dz;
  }
  b.y = sy / b.cells;
  b.z = sz / b.cells;
  b.area = b.cells * g.dy * g.dz;
  b.diameter = std::sqrt(4 * b.area / kPi);
  b.aspect = (r.k_max - r.k_min + 1) * g.dz / ((r.j_max - r.j_min + 1) * g.dy);
  b.wall = r.j_min == 0 || r.j_max == g.ny - 1;
  b.distributor = r.k_min == 0;
  return b;
}

// Whether a freeboard cell's centre lies within radius of (y, z).
bool freeboard_near(const BubbleFrame& f, double y, double z, double radius) {
  const int j0 = std::max(0, static_cast<int>(std::floor((y - radius) / f.dy)));
  const int j1 = std::min(f.ny - 1, static_cast<int>(std::floor((y + radius) / f.dy)));
  const int k0 = std::max(0, static_cast<int>(std::floor((z - radius) / f.dz)));
  const int k1 = std::min(f.nz - 1, static_cast<int>(std::floor((z + radius) / f.dz)));
  for (int k = k0; k <= k1; ++k)
    for (int j = j0; j <= j1; ++j)
      if (f.freeboard[cell_index(j, k, f.ny)] &&
          std::hypot((j + 0.5) * f.dy - y, (k + 0.5) * f.dz - z) <= radius)
        return true;
  return false;
}

// Least-squares slope of v against t; NaN with < 3 points.
double slope(const std::vector<std::pair<double, double>>& tv) {
  if (tv.size() < 3) return kNaN;
  double tm = 0, vm = 0;
  for (const auto& [t, v] : tv) {
    tm += t;
    vm += v;
  }
  tm /= static_cast<double>(tv.size());
  vm /= static_cast<double>(tv.size());
  double stt = 0, stv = 0;
  for (const auto& [t, v] : tv) {
    stt += (t - tm) * (t - tm);
    stv += (t - tm) * (v - vm);
  }
  return stv / stt;
}

}  // namespace

// --- Detection ---

BubbleFrame detect_bubbles(const GasField& g, double bed_height, double angle_deg, double width,
                           double bubble_eps) {
  require_eps_field(g);
  require_angle(angle_deg);
  require(bubble_eps > 0 && bubble_eps <= 1,
          "bubbles: bubble_eps must be in (0, 1] (got " + number(bubble_eps) + ")");
  require(std::isfinite(bed_height) && bed_height >= 0,
          "bubbles: bed_height must be >= 0 and finite (got " + number(bed_height) + ")");
  require_positive(width, "bubbles: width");
  BubbleFrame f;
  f.ny = g.ny;
  f.nz = g.nz;
  f.dy = g.dy;
  f.dz = g.dz;
  std::vector<std::uint8_t> gas(g.cells(), 0);
  for (std::size_t c = 0; c < g.cells(); ++c) gas[c] = g.eps[c] >= bubble_eps;
  const CellRegions regions = label_regions(g.ny, g.nz, gas);
  f.freeboard.assign(g.cells(), 0);
  const double tan_t = std::tan(sim::radians(angle_deg));
  for (const CellRegion& r : regions.regions) {
    if (r.k_max == g.nz - 1) {  // joined to the top row: the freeboard
      for (const std::size_t c : r.cells) f.freeboard[c] = 1;
      continue;
    }
    Bubble b = bubble_of(r, g);
    // Wholly above the level surface at its centroid: gas between particles in the freeboard.
    if (r.k_min * g.dz >= bed_height + (b.y - 0.5 * width) * tan_t) {
      ++f.pockets;
      continue;
    }
    const VoidKind kind = void_kind(r, g.ny);
    f.kind = std::max(f.kind, kind);
    if (kind == VoidKind::bubbles) f.bubbles.push_back(b);
  }
  return f;
}

// --- Tracking ---

BubbleTracker::BubbleTracker(BubbleTrackerSettings settings) : settings_(settings) {
  require(
      settings_.bubble_eps > 0 && settings_.bubble_eps <= 1,
      "bubble tracker: bubble_eps must be in (0, 1] (got " + number(settings_.bubble_eps) + ")");
  require_positive(settings_.radius_cells, "bubble tracker: radius_cells");
  require_positive(settings_.radius_diameters, "bubble tracker: radius_diameters");
  require(settings_.first_track >= 0, "bubble tracker: first_track must be >= 0");
  next_id_ = settings_.first_track;
}

double BubbleTracker::radius(double d_prev, double d_now) const {
  return std::max(settings_.radius_cells * cell_,
                  settings_.radius_diameters * 0.5 * (d_prev + d_now));
}

const std::vector<BubbleRecord>& BubbleTracker::add(double time, const GasField& gas,
                                                    double bed_height, double angle_deg,
                                                    double width, const GasField3* gas3) {
  require(std::isfinite(time), "bubble tracker: time must be finite");
  require(snapshots_ == 0 || time > last_time_,
          "bubble tracker: snapshots must come in time order (got t = " + number(time) +
              " s after " + number(last_time_) + " s)");
  BubbleFrame f = detect_bubbles(gas, bed_height, angle_deg, width, settings_.bubble_eps);
  cell_ = std::max(f.dy, f.dz);
  std::vector<Bubble>& now = f.bubbles;
  if (gas3 != nullptr && !gas3->empty()) measure_volumes(now, *gas3, settings_.bubble_eps);
  const std::size_t np = previous_.size(), nc = now.size();
  const auto dist = [](const Bubble& a, const Bubble& b) {
    return std::hypot(a.y - b.y, a.z - b.z);
  };
  // succ: each previous bubble's nearest current one within R; pred: the reverse.
  std::vector<int> succ(np, -1), pred(nc, -1);
  std::vector<double> succ_d(np, std::numeric_limits<double>::infinity());
  std::vector<double> pred_d(nc, std::numeric_limits<double>::infinity());
  for (std::size_t p = 0; p < np; ++p)
    for (std::size_t c = 0; c < nc; ++c) {
      const double d = dist(previous_[p], now[c]);
      if (d > radius(previous_[p].diameter, now[c].diameter)) continue;
      if (d < succ_d[p]) succ_d[p] = d, succ[p] = static_cast<int>(c);
      if (d < pred_d[c]) pred_d[c] = d, pred[c] = static_cast<int>(p);
    }
  // Each current bubble inherits the track of the largest previous bubble that went into it.
  std::vector<int> heir(nc, -1), joined(nc, 0);
  for (std::size_t p = 0; p < np; ++p) {
    const Bubble& b = previous_[p];
    if (succ[p] < 0) {  // lost: to the surface, or gone
      if (freeboard_near(f, b.y, b.z, radius(b.diameter, b.diameter)))
        ++eruptions_;
      else
        ++disappearances_;
      continue;
    }
    const auto c = static_cast<std::size_t>(succ[p]);
    ++joined[c];
    const int h = heir[c];
    if (h < 0 || b.area > previous_[static_cast<std::size_t>(h)].area ||
        (b.area == previous_[static_cast<std::size_t>(h)].area &&
         b.track < previous_[static_cast<std::size_t>(h)].track))
      heir[c] = static_cast<int>(p);
  }
  current_.clear();
  for (std::size_t c = 0; c < nc; ++c) {
    if (joined[c] > 0) {
      now[c].track = previous_[static_cast<std::size_t>(heir[c])].track;
      merges_ += joined[c] - 1;
    } else {
      now[c].track = next_id_++;
      ++(pred[c] >= 0 ? splits_ : births_);
    }
    current_.push_back({time, now[c], f.slug()});
  }
  records_.insert(records_.end(), current_.begin(), current_.end());
  pockets_ += f.pockets;
  slugs_ += f.slug() ? 1 : 0;
  bubbling_ += !now.empty() && !f.slug() ? 1 : 0;
  previous_ = std::move(now);
  last_time_ = time;
  ++snapshots_;
  return current_;
}

const std::vector<BubbleRecord>& BubbleTracker::add(const Snapshot& s) {
  const double t = s.time_since_gas_on >= 0 ? s.time_since_gas_on : s.time;
  return add(t, s.gas, s.diagnostics.bed_height, s.angle_deg, s.box.ly, &s.gas3);
}

std::vector<BubbleTrack> BubbleTracker::tracks() const {
  std::map<int, std::vector<const BubbleRecord*>> by_id;
  for (const BubbleRecord& r : records_) by_id[r.bubble.track].push_back(&r);
  std::vector<BubbleTrack> out;
  for (const auto& [id, rs] : by_id) {
    BubbleTrack t;
    t.id = id;
    t.points = static_cast<int>(rs.size());
    t.t_first = rs.front()->time;
    t.t_last = rs.back()->time;
    std::vector<std::pair<double, double>> tz;
    for (const BubbleRecord* r : rs) {
      t.slug = t.slug || r->slugging;
      t.mean_diameter += r->bubble.diameter / static_cast<double>(rs.size());
      if (!r->bubble.distributor) tz.emplace_back(r->time, r->bubble.z);
    }
    t.rise_velocity = slope(tz);
    out.push_back(t);
  }
  return out;
}

BubbleSummary BubbleTracker::summary() const {
  BubbleSummary s;
  s.snapshots = snapshots_;
  // Bubbles only: a slug or a plug spans the column, and its "rise" is the bed's (a 2.9 m/s
  // "bubble" with a rise coefficient of 6 in the default run): counted apart.
  double diameters = 0;
  for (const BubbleRecord& r : records_) {
    if (r.slugging) {
      ++s.slug_observations;
      continue;
    }
    ++s.bubbles;
    diameters += r.bubble.diameter;
  }
  s.bubbles_per_snapshot = snapshots_ > 0 ? static_cast<double>(s.bubbles) / snapshots_ : kNaN;
  s.mean_diameter = s.bubbles > 0 ? diameters / s.bubbles : kNaN;
  const std::vector<BubbleTrack> all = tracks();
  s.tracks = static_cast<int>(all.size());
  s.births = births_;
  s.merges = merges_;
  s.splits = splits_;
  s.eruptions = eruptions_;
  s.disappearances = disappearances_;
  s.pockets = pockets_;
  std::vector<double> u, c;
  for (const BubbleTrack& t : all) {
    if (t.slug) ++s.slug_tracks;
    if (t.slug || !std::isfinite(t.rise_velocity)) continue;
    u.push_back(t.rise_velocity);
    if (t.mean_diameter > 0) c.push_back(t.rise_velocity / std::sqrt(kGravity * t.mean_diameter));
  }
  s.rise_tracks = static_cast<int>(u.size());
  s.rise_velocity_mean = mean_sd(u, &s.rise_velocity_sd);
  s.rise_coefficient_mean = mean_sd(c, &s.rise_coefficient_sd);
  s.bubbling_fraction = snapshots_ > 0 ? static_cast<double>(bubbling_) / snapshots_ : kNaN;
  s.slug_fraction = snapshots_ > 0 ? static_cast<double>(slugs_) / snapshots_ : kNaN;
  return s;
}

std::vector<BubblePath> live_paths(const BubbleTracker& tracker) {
  const std::vector<BubbleRecord>& all = tracker.records();
  // The last snapshot's records are those at its time (none if it held no bubble).
  if (all.empty() || tracker.snapshots() == 0 || all.back().time != tracker.last_time()) return {};
  const double last = all.back().time;
  std::vector<int> ids;
  for (auto it = all.rbegin(); it != all.rend() && it->time == last; ++it)
    ids.push_back(it->bubble.track);
  std::sort(ids.begin(), ids.end());
  std::vector<BubblePath> paths(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) paths[k].track = ids[k];
  for (const BubbleRecord& r : all) {
    const auto at = std::lower_bound(ids.begin(), ids.end(), r.bubble.track);
    if (at == ids.end() || *at != r.bubble.track) continue;
    BubblePath& p = paths[static_cast<std::size_t>(at - ids.begin())];
    p.y.push_back(r.bubble.y);
    p.z.push_back(r.bubble.z);
  }
  return paths;
}

}  // namespace sim
