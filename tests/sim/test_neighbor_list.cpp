// The Verlet half list (sim/particles/neighbor_list.h): exactly the pairs within r_i + r_j + skin,
// rows well formed, tangential springs carried over a rebuild that reorders the pair, and the
// blow-up checks of sim::step.
#include "sim/case.h"
#include "sim/particles/neighbor_list.h"
#include "sim/particles/particles.h"
#include "sim/state.h"
#include "sim/step.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "dem_scene.h"

namespace {

using fbtest::Ball;
using fbtest::index_of;
using fbtest::make_scene;
using fbtest::scene_case;

using IdPair = std::pair<std::int64_t, std::int64_t>;

using fbtest::Rng;

// 500 polydisperse spheres (r in 1.5..2.5 mm, overlaps allowed) anywhere in the box, including a
// few on and just beyond its faces (a particle may be up to a radius outside before a blow-up).
sim::Particles random_particles(const sim::Box& box, std::uint64_t seed) {
  Rng rng(seed);
  sim::Particles p;
  const std::size_t n = 500;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.radius[i] = 1.5e-3 + 1.0e-3 * rng.uniform();
    p.x[i] = box.lx * rng.uniform();
    p.y[i] = box.ly * rng.uniform();
    p.z[i] = box.lz * rng.uniform();
    p.inv_mass[i] = p.inv_inertia[i] = 1.0;
  }
  p.x[0] = 0.0;
  p.y[1] = box.ly;
  p.z[2] = -0.5 * p.radius[2];
  p.z[3] = box.lz + 0.5 * p.radius[3];
  return p;
}

// Every pair (by id) closer than r_i + r_j + skin, by brute force.
std::set<IdPair> brute_force_pairs(const sim::Particles& p, double skin) {
  std::set<IdPair> pairs;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
      const double cut = p.radius[i] + p.radius[j] + skin;
      if (dx * dx + dy * dy + dz * dz < cut * cut)
        pairs.insert({std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])});
    }
  return pairs;
}

// The list's structure: rows, owners, ascending partners > i, the force blocks, each pair
// once and inside the cutoff. Returns the pairs by id.
std::set<IdPair> checked_list_pairs(const sim::Particles& p, const sim::NeighborList& nl,
                                    double skin) {
  std::set<IdPair> pairs;
  const std::size_t n = p.size();
  EXPECT_EQ(nl.row_start.size(), n + 1);
  EXPECT_EQ(nl.row_start[0], 0u);
  EXPECT_EQ(nl.row_start[n], nl.pairs());
  EXPECT_EQ(nl.owner.size(), nl.pairs());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      EXPECT_EQ(nl.owner[k], i);
      EXPECT_GT(j, i);
      if (k > nl.row_start[i]) {
        EXPECT_GT(j, nl.partner[k - 1]) << "row " << i << " not ascending";
      }
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
      const double cut = p.radius[i] + p.radius[j] + skin;
      EXPECT_LT(dx * dx + dy * dy + dz * dz, cut * cut) << "listed pair beyond the cutoff";
      const bool fresh =
          pairs.insert({std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])}).second;
      EXPECT_TRUE(fresh) << "pair listed twice";
    }
  }
  // Force blocks: each block's band reaches every partner of its rows (and no further than the
  // farthest), and the first block covering a block is the first whose band reaches into it.
  const std::size_t nb = (n + sim::kPairBlock - 1) / sim::kPairBlock;
  EXPECT_EQ(nl.block_reach.size(), nb);
  EXPECT_EQ(nl.block_cover.size(), nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const std::size_t lo = b * sim::kPairBlock, hi = std::min(n, lo + sim::kPairBlock);
    std::uint32_t farthest = static_cast<std::uint32_t>(hi - 1);
    for (std::uint32_t k = nl.row_start[lo]; k < nl.row_start[hi]; ++k)
      farthest = std::max(farthest, nl.partner[k]);
    EXPECT_EQ(nl.block_reach[b], farthest) << "block " << b;
    for (std::size_t c = 0; c < nb; ++c) {
      const bool reaches = c <= b && nl.block_reach[c] >= lo;
      if (c < nl.block_cover[b]) {
        EXPECT_FALSE(reaches) << "block " << c << " reaches into " << b << " before its cover";
      }
      if (c == nl.block_cover[b]) {
        EXPECT_TRUE(reaches) << "cover of block " << b;
      }
    }
  }
  return pairs;
}

TEST(NeighborList, HoldsExactlyThePairsWithinCutoffOnce) {
  const sim::Box box{0.02, 0.15, 0.03};
  const double skin = 1.0e-3;
  sim::Particles p = random_particles(box, 3);
  const std::set<IdPair> expect = brute_force_pairs(p, skin);
  ASSERT_GT(expect.size(), 500u);  // a meaningful number of candidates
  sim::NeighborList nl;
  sim::rebuild_neighbor_list(p, nl, box, skin, 1);
  EXPECT_EQ(checked_list_pairs(p, nl, skin), expect);
  // Without an old list no spring can be carried.
  for (std::size_t k = 0; k < nl.pairs(); ++k)
    EXPECT_EQ(nl.hx[k] * nl.hx[k] + nl.hy[k] * nl.hy[k] + nl.hz[k] * nl.hz[k], 0.0);

  // Move everyone by up to 2 mm and rebuild over the old list (the reordering path).
  Rng rng(5);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = std::clamp(p.x[i] + 2e-3 * (2 * rng.uniform() - 1), 0.0, box.lx);
    p.y[i] = std::clamp(p.y[i] + 2e-3 * (2 * rng.uniform() - 1), 0.0, box.ly);
    p.z[i] = std::clamp(p.z[i] + 2e-3 * (2 * rng.uniform() - 1), 0.0, box.lz);
  }
  const std::set<IdPair> expect2 = brute_force_pairs(p, skin);
  sim::rebuild_neighbor_list(p, nl, box, skin, 1);
  EXPECT_EQ(checked_list_pairs(p, nl, skin), expect2);
  EXPECT_EQ(nl.builds, 2);
}

// Thin boxes (at most 4 cells across x) search two merged ranges of cells per particle, others
// five rows of cells: both must give exactly the pairs within the cutoff. The cell here is
// 2 r_max + skin = 6 mm.
TEST(NeighborList, HoldsExactlyThePairsWithinCutoffInEveryGridShape) {
  const double skin = 1.0e-3;
  for (const double lx :
       {0.006, 0.013, 0.018, 0.024, 0.05}) {  // 1, 2, 3 (cells exactly 6 mm), 4, 8
    const sim::Box box{lx, 0.05, 0.05};
    sim::Particles p = random_particles(box, 11);
    const std::set<IdPair> expect = brute_force_pairs(p, skin);
    ASSERT_GT(expect.size(), 300u) << "lx " << lx;
    sim::NeighborList nl;
    sim::rebuild_neighbor_list(p, nl, box, skin, 2);
    EXPECT_EQ(checked_list_pairs(p, nl, skin), expect) << "lx " << lx;
  }
}

TEST(NeighborList, ListDoesNotDependOnThreadCount) {
  const sim::Box box{0.02, 0.15, 0.03};
  const double skin = 1.0e-3;
  sim::Particles a = random_particles(box, 9), b = a;
  sim::NeighborList la, lb;
  sim::rebuild_neighbor_list(a, la, box, skin, 1);
  sim::rebuild_neighbor_list(b, lb, box, skin, 2);
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(la.row_start, lb.row_start);
  EXPECT_EQ(la.partner, lb.partner);
  EXPECT_EQ(la.owner, lb.owner);
  EXPECT_EQ(la.block_reach, lb.block_reach);
}

// Rows far longer than one 16-lane group (a dense cluster, a wide skin): every pair's owner is
// written, and every flagged spring is carried to its pair in the new list, sign and all, wherever
// it sits in its row. Springs are labelled by their pair's ids, so a spring put in the wrong slot,
// or a row cut short at 16, fails.
TEST(NeighborList, SpringsCarriedAcrossLongRows) {
  const sim::Box box{0.01, 0.01, 0.01};
  const double skin = 3.0e-3;  // cells of 2 r + skin = 5 mm: 2 x 2 x 2
  Rng rng(17);
  sim::Particles p;
  const std::size_t n = 300;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.radius[i] = 1.0e-3;
    p.x[i] = box.lx * rng.uniform();
    p.y[i] = box.ly * rng.uniform();
    p.z[i] = box.lz * rng.uniform();
    p.inv_mass[i] = p.inv_inertia[i] = 1.0;
  }
  for (int threads : {1, 2}) {
    sim::Particles q = p;
    sim::NeighborList nl;
    sim::rebuild_neighbor_list(q, nl, box, skin, threads);
    std::uint32_t longest = 0;
    for (std::size_t i = 0; i < n; ++i)
      longest = std::max(longest, nl.row_start[i + 1] - nl.row_start[i]);
    ASSERT_GT(longest, 40u) << "rows must span several 16-lane groups";
    // Label every pair's spring by its ids (first id relative to the second) and flag it.
    auto label = [](std::int64_t a, std::int64_t b) {
      return std::array<double, 3>{static_cast<double>(a * 1000 + b), 0.5 * static_cast<double>(a),
                                   -0.25 * static_cast<double>(b)};
    };
    std::set<IdPair> old_pairs;
    for (std::size_t k = 0; k < nl.pairs(); ++k) {
      const std::int64_t a = q.id[nl.owner[k]], b = q.id[nl.partner[k]];
      const auto h = label(a, b);
      nl.hx[k] = h[0];
      nl.hy[k] = h[1];
      nl.hz[k] = h[2];
      nl.contact[k] = 1;
      old_pairs.insert({std::min(a, b), std::max(a, b)});
    }
    // Move everyone by up to 0.8 mm (the sort reorders them) and rebuild over the old list.
    for (std::size_t i = 0; i < n; ++i) {
      q.x[i] = std::clamp(q.x[i] + 0.8e-3 * (2 * rng.uniform() - 1), 0.0, box.lx);
      q.y[i] = std::clamp(q.y[i] + 0.8e-3 * (2 * rng.uniform() - 1), 0.0, box.ly);
      q.z[i] = std::clamp(q.z[i] + 0.8e-3 * (2 * rng.uniform() - 1), 0.0, box.lz);
    }
    const std::set<IdPair> expect = brute_force_pairs(q, skin);
    sim::rebuild_neighbor_list(q, nl, box, skin, threads);
    EXPECT_EQ(checked_list_pairs(q, nl, skin), expect);  // owners included
    std::size_t carried = 0;
    for (std::size_t k = 0; k < nl.pairs(); ++k) {
      const std::int64_t a = q.id[nl.owner[k]], b = q.id[nl.partner[k]];
      const bool was_listed = old_pairs.count({std::min(a, b), std::max(a, b)}) > 0;
      ASSERT_EQ(nl.contact[k], was_listed ? 1 : 0) << "pair " << a << "-" << b;
      if (!was_listed) continue;
      // The old spring was of the lower old index's particle; labels say which that was.
      const auto same = label(a, b), flipped = label(b, a);
      const bool kept = nl.hx[k] == same[0];
      const auto& h = kept ? same : flipped;
      const double sign = kept ? 1.0 : -1.0;
      if (!kept) {
        ASSERT_EQ(nl.hx[k], -flipped[0]) << "pair " << a << "-" << b;
      }
      EXPECT_EQ(nl.hy[k], sign * h[1]) << "pair " << a << "-" << b;
      EXPECT_EQ(nl.hz[k], sign * h[2]) << "pair " << a << "-" << b;
      ++carried;
    }
    EXPECT_GT(carried, expect.size() / 2) << "threads " << threads;
  }
}

// --- Tangential springs across a rebuild ---

// A (id 0) and B (id 1) touch across the cell corner (y, z) = (0.075, 0.05) (cells are 5 mm:
// cutoff 2 r + skin), normal n = (0, -1, 1)/sqrt 2 from A to B, overlap 0.05 mm, approaching at
// 0.2 m/s and sliding along X at 0.1 m/s, plus three spectators far away. A is in cell row z 9, B
// in row 10, so A comes first. Shifting both up by 2 mm puts them in row 10, where B's Y cell (14)
// precedes A's (15): the rebuild swaps them. Shifting by 0.5 mm keeps the order.
constexpr double kR = 2.0e-3;

sim::State corner_pair() {
  const double a = (2 * kR - 5e-5) / (2 * std::sqrt(2.0));
  const double vn = 0.1 / std::sqrt(2.0);  // each, along +-n
  std::vector<Ball> balls = {
      Ball{.x = 0.01, .y = 0.075 + a, .z = 0.05 - a, .vx = 0.05, .vy = -vn, .vz = vn, .wz = 5.0},
      Ball{.x = 0.01, .y = 0.075 - a, .z = 0.05 + a, .vx = -0.05, .vy = vn, .vz = -vn},
      Ball{.x = 0.005, .y = 0.02, .z = 0.02},
      Ball{.x = 0.015, .y = 0.13, .z = 0.08},
      Ball{.x = 0.01, .y = 0.075, .z = 0.03},
  };
  sim::Case setup = scene_case(0.9, 0.3);
  setup.numerics.skin = 0.25;  // 1 mm: the 5 mm cells the geometry above is laid out on
  sim::derive(setup);
  return make_scene(setup, balls, 0.0);
}

struct PairSpring {
  std::int64_t owner_id = -1;
  double h[3] = {0, 0, 0};
};

PairSpring spring_of(const sim::State& s, std::int64_t id_a, std::int64_t id_b) {
  const sim::Particles& p = s.particles;
  const sim::NeighborList& nl = s.neighbors;
  for (std::size_t k = 0; k < nl.pairs(); ++k) {
    const std::int64_t i = p.id[nl.owner[k]], j = p.id[nl.partner[k]];
    if ((i == id_a && j == id_b) || (i == id_b && j == id_a))
      return {i, {nl.hx[k], nl.hy[k], nl.hz[k]}};
  }
  ADD_FAILURE() << "pair not in the list";
  return {};
}

void check_spring_carried(double shift_z, bool expect_swap) {
  sim::State s = corner_pair();
  sim::State reference = corner_pair();
  for (int n = 0; n < 4; ++n) {
    sim::step(s);
    sim::step(reference);
  }
  ASSERT_EQ(s.neighbors.builds, 1);  // no rebuild so far
  ASSERT_EQ(s.contact_stats.pp_contacts, 1u);
  const PairSpring before = spring_of(s, 0, 1);
  const double len =
      std::sqrt(before.h[0] * before.h[0] + before.h[1] * before.h[1] + before.h[2] * before.h[2]);
  ASSERT_GT(len, 1e-6);  // a real spring (~0.1 m/s x 4 steps x dt = 15 um)
  ASSERT_EQ(before.owner_id, 0);

  // Rebuild by hand. Inside step() a rebuild sits between the drift and the force evaluation, so
  // the forces are not permuted with the particles; here the forces of this step are still needed
  // by the next kick, so carry them over by id.
  sim::Particles& p = s.particles;
  std::vector<std::array<double, 6>> force(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.z[i] += shift_z;
    force[static_cast<std::size_t>(p.id[i])] = {p.fx[i], p.fy[i], p.fz[i],
                                                p.tx[i], p.ty[i], p.tz[i]};
  }
  sim::rebuild_neighbor_list(p, s.neighbors, s.box, s.skin, s.threads);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& f = force[static_cast<std::size_t>(p.id[i])];
    p.fx[i] = f[0];
    p.fy[i] = f[1];
    p.fz[i] = f[2];
    p.tx[i] = f[3];
    p.ty[i] = f[4];
    p.tz[i] = f[5];
  }
  const bool swapped = index_of(s.particles, 1) < index_of(s.particles, 0);
  EXPECT_EQ(swapped, expect_swap);
  const PairSpring after = spring_of(s, 0, 1);
  // The spring is of the lower new index relative to the higher: it flips sign with the order.
  const double sign = after.owner_id == before.owner_id ? 1.0 : -1.0;
  EXPECT_EQ(after.owner_id, expect_swap ? 1 : 0);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(after.h[c], sign * before.h[c]) << "component " << c;

  // And the collision goes on as if nothing happened (translation invariance, gravity off): the
  // run without shift or rebuild ends with the same velocities and spins (round-off of the
  // shifted coordinates only; a spring carried with the wrong sign would change them by O(1)).
  for (int n = 0; n < 40; ++n) {
    sim::step(s);
    sim::step(reference);
  }
  EXPECT_EQ(s.contact_stats.pp_contacts, 0u);  // separated
  for (std::int64_t id : {0, 1}) {
    const std::size_t i = index_of(p, id), j = index_of(reference.particles, id);
    const sim::Particles& q = reference.particles;
    EXPECT_NEAR(p.vx[i], q.vx[j], 1e-9) << "id " << id;
    EXPECT_NEAR(p.vy[i], q.vy[j], 1e-9) << "id " << id;
    EXPECT_NEAR(p.vz[i], q.vz[j], 1e-9) << "id " << id;
    EXPECT_NEAR(p.wx[i], q.wx[j], 1e-6) << "id " << id;  // spins ~ 10..100 rad/s
    EXPECT_NEAR(p.wy[i], q.wy[j], 1e-6) << "id " << id;
    EXPECT_NEAR(p.wz[i], q.wz[j], 1e-6) << "id " << id;
  }
}

TEST(NeighborList, TangentialSpringSurvivesRebuildThatKeepsThePairOrder) {
  check_spring_carried(0.5e-3, false);
}

TEST(NeighborList, TangentialSpringSurvivesRebuildThatSwapsThePair) {
  check_spring_carried(2.0e-3, true);
}

// --- Blow-up detection ---

std::string blow_up_message(sim::State& s, int max_steps) {
  try {
    for (int n = 0; n < max_steps; ++n) sim::step(s);
  } catch (const sim::BlowUpError& e) {
    return e.what();
  }
  return "";
}

TEST(BlowUp, ParticleLeavingTheBoxIsReported) {
  // 1e4 m/s carries the particle 0.37 m out of the 0.1 m column in one step.
  sim::State s = make_scene(scene_case(), {Ball{.x = 0.01, .y = 0.075, .z = 0.05, .vz = 1e4}}, 0);
  const std::string what = blow_up_message(s, 1);
  EXPECT_NE(what.find("particle 0"), std::string::npos) << what;
  EXPECT_NE(what.find("outside the column"), std::string::npos) << what;
}

TEST(BlowUp, NaNVelocityIsReported) {
  sim::State s = make_scene(
      scene_case(),
      {Ball{.x = 0.01, .y = 0.075, .z = 0.05},
       Ball{.x = 0.01, .y = 0.03, .z = 0.05, .vy = std::numeric_limits<double>::quiet_NaN()}},
      0);
  const std::string what = blow_up_message(s, 1);
  EXPECT_NE(what.find("particle 1"), std::string::npos) << what;
  EXPECT_NE(what.find("outside the column"), std::string::npos) << what;
}

TEST(BlowUp, GiantOverlapIsReported) {
  // Centres 0.4 d apart: overlap 0.6 d, above the 0.5 d limit. The repulsion (k delta = 1.9 N,
  // 2e4 m/s^2) moves them only ~15 um in a step, so the overlap is still ~0.6 d after it.
  sim::State s = make_scene(
      scene_case(),
      {Ball{.x = 0.01, .y = 0.075, .z = 0.05}, Ball{.x = 0.01, .y = 0.075 + 1.6e-3, .z = 0.05}}, 0);
  const std::string what = blow_up_message(s, 1);
  EXPECT_NE(what.find("overlaps by"), std::string::npos) << what;
  EXPECT_NE(what.find("limit 0.5"), std::string::npos) << what;
}

}  // namespace
