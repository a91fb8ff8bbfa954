// The DEM loops (docs/model.md section 2): pair forces into the block bands, the gather with the
// wall contacts and gravity, and the velocity Verlet kick-drift; the contact law they call,
// linear_contact, is inline in contact_law.h (it must inline into the vectorised pair loop).
#include "sim/particles/dem.h"

#include "sim/particles/static_share.h"

#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512BW__)
#include "sim/particles/lanes.h"
#define FLUIDBED_AVX512_PAIRS 1
#endif

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>

namespace sim {

namespace {

// Pairs are taken in chunks: a first pass finds the touching ones (and flags them, so that a new
// contact's spring starts from 0), the contact law runs on those only (in a fluidized bed most
// listed pairs are apart), and their forces are added into the block's band in pair order.
constexpr std::size_t kChunk = 256;

// The pairs k0 .. k0 + len - 1 that touch: their indices into tk (ascending), returns how many.
// Updates the contact flags and zeroes the spring of a pair that has just come into contact.
// tk must have room for len + 16 entries (the vector path stores whole lanes). kRadius: every
// radius is r_uniform.
template <bool kRadius>
inline std::size_t touching_pairs(const double* __restrict x, const double* __restrict y,
                                  const double* __restrict z, const double* __restrict rad,
                                  double r_uniform, const std::uint32_t* __restrict own,
                                  const std::uint32_t* __restrict pj,
                                  std::uint8_t* __restrict was_touching, std::size_t k0,
                                  std::size_t len, double* __restrict hx, double* __restrict hy,
                                  double* __restrict hz, std::uint32_t* __restrict tk) {
  std::uint8_t touch[kChunk], fresh[kChunk];
#pragma omp simd simdlen(8)
  for (std::size_t q = 0; q < len; ++q) {
    const std::size_t k = k0 + q;
    const std::uint32_t i = own[k], j = pj[k];
    const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
    const double rsum = kRadius ? r_uniform + r_uniform : rad[i] + rad[j];
    const std::uint8_t t = dx * dx + dy * dy + dz * dz < rsum * rsum ? 1 : 0;
    touch[q] = t;
    fresh[q] = t & (was_touching[k] ^ 1);
    was_touching[k] = t;
  }
  std::size_t nt = 0;
#ifdef FLUIDBED_AVX512_PAIRS
  // The indices of the touching pairs, 16 flags at a time (no branch per pair).
  const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  for (std::size_t q = 0; q < len; q += 16) {
    const __mmask16 m = first_lanes16(len - q);
    const __m128i t = _mm_maskz_loadu_epi8(m, touch + q);
    const __m128i f = _mm_maskz_loadu_epi8(m, fresh + q);
    const __mmask16 hit = _mm_test_epi8_mask(t, t);
    for (unsigned bits = _mm_test_epi8_mask(f, f); bits != 0; bits &= bits - 1) {
      const std::size_t k = k0 + q + static_cast<std::size_t>(__builtin_ctz(bits));
      hx[k] = hy[k] = hz[k] = 0.0;
    }
    const __m512i idx = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(k0 + q)), lane);
    _mm512_storeu_si512(tk + nt, _mm512_maskz_compress_epi32(hit, idx));
    nt += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(hit)));
  }
#else
  for (std::size_t q = 0; q < len; ++q) {
    const auto k = static_cast<std::uint32_t>(k0 + q);
    tk[nt] = k;
    nt += touch[q];
    if (fresh[q]) hx[k] = hy[k] = hz[k] = 0.0;
  }
#endif
  return nt;
}

// The contact law's results for a chunk's touching pairs, by their place in tk: the force on i,
// n x F_t, the updated spring (stored back by store_chunk: scalar stores cost less than the vector
// loop's scatter) and (kRolling) the rolling torque on i.
struct ChunkForces {
  double fx[kChunk], fy[kChunk], fz[kChunk], gx[kChunk], gy[kChunk], gz[kChunk];
  double hx[kChunk], hy[kChunk], hz[kChunk];
  double mx[kChunk], my[kChunk], mz[kChunk];
};

// The springs back to their pairs; into the band, in pair order: i gets f, j gets -f, both get
// n x F_t; and the per-pair record (nl.record_pair_forces).
template <bool kUniform, bool kRolling>
void store_chunk(const ChunkForces& c, const std::uint32_t* __restrict tk, std::size_t nt,
                 NeighborList& nl, double* __restrict acc, std::size_t base,
                 const double* __restrict rad, double r_uniform) {
  const std::uint32_t* __restrict own = nl.owner.data();
  const std::uint32_t* __restrict pj = nl.partner.data();
  double* __restrict hx = nl.hx.data();
  double* __restrict hy = nl.hy.data();
  double* __restrict hz = nl.hz.data();
  for (std::size_t t = 0; t < nt; ++t) {
    const std::uint32_t k = tk[t];
    hx[k] = c.hx[t];
    hy[k] = c.hy[t];
    hz[k] = c.hz[t];
    double* ai = acc + 6 * (own[k] - base);
    double* aj = acc + 6 * (pj[k] - base);
    ai[0] += c.fx[t];
    ai[1] += c.fy[t];
    ai[2] += c.fz[t];
    ai[3] += c.gx[t];
    ai[4] += c.gy[t];
    ai[5] += c.gz[t];
    aj[0] -= c.fx[t];
    aj[1] -= c.fy[t];
    aj[2] -= c.fz[t];
    aj[3] += c.gx[t];
    aj[4] += c.gy[t];
    aj[5] += c.gz[t];
    if constexpr (kRolling) {  // the band holds torque / r: i gets +M / r_i, j -M / r_j
      const double inv_ri = kUniform ? 1.0 / r_uniform : 1.0 / rad[own[k]];
      const double inv_rj = kUniform ? inv_ri : 1.0 / rad[pj[k]];
      ai[3] += c.mx[t] * inv_ri;
      ai[4] += c.my[t] * inv_ri;
      ai[5] += c.mz[t] * inv_ri;
      aj[3] -= c.mx[t] * inv_rj;
      aj[4] -= c.my[t] * inv_rj;
      aj[5] -= c.mz[t] * inv_rj;
    }
  }
  if (nl.record_pair_forces)
    for (std::size_t t = 0; t < nt; ++t) {
      const std::uint32_t k = tk[t];
      nl.fx[k] = c.fx[t];
      nl.fy[k] = c.fy[t];
      nl.fz[k] = c.fz[t];
      nl.gx[k] = c.gx[t];
      nl.gy[k] = c.gy[t];
      nl.gz[k] = c.gz[t];
    }
}

// The blocks a thread of the pair loop takes, in turn. Without a task beside: its share of
// schedule(static) (the share of the particles' loops too, so the bands are in its cache at the
// gather). With one: the blocks are shared through `ends` (the next from the front in the low 32
// bits, one past the next from the back above), the threads taking them from the front and the
// thread that ran the task, once done, from the back, until the two meet. Every block is done
// once, by whichever thread, into its own band: the same bits either way.
class BlockTaker {
 public:
  BlockTaker(std::size_t nb, int thread, int threads) {
    const ItemRange share =
        static_share(nb, static_cast<std::size_t>(thread), static_cast<std::size_t>(threads));
    next_ = share.lo;
    end_ = share.hi;
  }
  BlockTaker(std::atomic<std::uint64_t>& ends, bool front) : ends_(&ends), front_(front) {}

  bool next(std::size_t& b) {
    if (!ends_) {
      b = next_++;
      return b < end_;
    }
    std::uint64_t cur = ends_->load(std::memory_order_relaxed);
    for (;;) {
      const std::uint64_t lo = cur & 0xffffffffu, hi = cur >> 32;
      if (lo >= hi) return false;
      const std::uint64_t to = front_ ? cur + 1 : cur - (std::uint64_t{1} << 32);
      if (ends_->compare_exchange_weak(cur, to, std::memory_order_relaxed)) {
        b = static_cast<std::size_t>(front_ ? lo : hi - 1);
        return true;
      }
    }
  }

 private:
  std::size_t next_ = 0, end_ = 0;
  std::atomic<std::uint64_t>* ends_ = nullptr;
  bool front_ = true;
};

// kUniform: every particle has the mass 1/p.uniform_inv_mass and the radius nl.uniform_radius, so
// the dashpots and the contact distance are constants (no per-pair loads of them). kHertz: the
// stiffnesses and dashpots follow the overlap (hertz_terms); otherwise they are the linear law's.
template <bool kUniform, bool kRolling, bool kHertz>
ContactStats pair_forces(const Particles& p, NeighborList& nl, const ContactLaw& law, double dt,
                         int threads, const std::function<void()>* beside) {
  const std::size_t n = p.size(), npairs = nl.pairs();
  const std::size_t nb = nl.block_reach.size();
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict z = p.z.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict vz = p.vz.data();
  const double* __restrict wx = p.wx.data();
  const double* __restrict wy = p.wy.data();
  const double* __restrict wz = p.wz.data();
  const double* __restrict rad = p.radius.data();
  const double* __restrict im = p.inv_mass.data();
  const double* __restrict ii = p.inv_inertia.data();
  const std::uint32_t* __restrict own = nl.owner.data();
  const std::uint32_t* __restrict pj = nl.partner.data();
  const std::uint32_t* __restrict rs = nl.row_start.data();
  double* __restrict hx = nl.hx.data();
  double* __restrict hy = nl.hy.data();
  double* __restrict hz = nl.hz.data();
  std::uint8_t* __restrict was_touching = nl.contact.data();
  const double k_n = law.k_n, k_t = law.k_t, c_n = law.c_n_pp, c_t = law.c_t_pp, mu = law.mu_pp;
  const bool clamp = law.clamp_normal;
  const double sqrt_mstar_uniform = kUniform ? std::sqrt(0.5 / p.uniform_inv_mass) : 0.0;
  const double r_uniform = nl.uniform_radius;
  const double mu_r = law.mu_r;
  const double mstar_uniform = kUniform ? 0.5 / p.uniform_inv_mass : 0.0;  // kHertz
  const double h_a = law.a_pp, h_rt = law.r_t_pp, h_gn = law.g_n_pp, h_gt = law.g_t_pp;
  // The reduced moment of inertia I_i I_j / (I_i + I_j) of equal spheres (rolling resistance).
  const double inertia_uniform =
      kUniform ? 0.5 * 0.4 * r_uniform * r_uniform / p.uniform_inv_mass : 0.0;

  const bool record = nl.record_pair_forces;
  if (record)
    for (auto* a : {&nl.fx, &nl.fy, &nl.fz, &nl.gx, &nl.gy, &nl.gz}) a->assign(npairs, 0.0);

  std::size_t contacts = 0;
  double max_overlap = 0;
  std::atomic<std::uint64_t> ends{static_cast<std::uint64_t>(nb) << 32};
  std::exception_ptr failed;
#pragma omp parallel num_threads(threads) reduction(+ : contacts) reduction(max : max_overlap)
  {
    const int thread = omp_get_thread_num(), nth = omp_get_num_threads();
    const bool side = beside && thread == nth - 1;
    if (side) {
      try {
        (*beside)();
      } catch (...) {
        failed = std::current_exception();
      }
    }
    BlockTaker take = beside ? BlockTaker(ends, !side) : BlockTaker(nb, thread, nth);
    for (std::size_t b = 0; take.next(b);) {
      const std::size_t base = b * kPairBlock;
      // Zeroed just before its pairs are added: the band is then in cache for them.
      double* __restrict acc = nl.band.data() + nl.band_start[b];
      std::fill(acc, nl.band.data() + nl.band_start[b + 1], 0.0);
      const std::size_t k_end = rs[std::min(n, base + kPairBlock)];
      for (std::size_t k0 = rs[base]; k0 < k_end; k0 += kChunk) {
        const std::size_t len = std::min(kChunk, k_end - k0);
        // 1. Which pairs touch (their indices into tk, in pair order), and which of those just came
        //    into contact (a fresh contact's spring starts from 0; a few per step).
        std::uint32_t tk[kChunk + 16];
        const std::size_t nt = kUniform
                                   ? touching_pairs<true>(x, y, z, rad, r_uniform, own, pj,
                                                          was_touching, k0, len, hx, hy, hz, tk)
                                   : touching_pairs<false>(x, y, z, rad, r_uniform, own, pj,
                                                           was_touching, k0, len, hx, hy, hz, tk);
        // 2. The contact law on the touching pairs.
        ChunkForces c;
#pragma omp simd simdlen(8) reduction(max : max_overlap)
        for (std::size_t t = 0; t < nt; ++t) {
          const std::uint32_t k = tk[t];
          const std::uint32_t i = own[k], j = pj[k];
          const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
          const double ri = kUniform ? r_uniform : rad[i], rj = kUniform ? r_uniform : rad[j];
          const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
          const double inv = 1.0 / dist;
          const double delta = ri + rj - dist;
          double kn = k_n, eta_n, kt = k_t, eta_t;
          if constexpr (kHertz) {
            const double mstar = kUniform ? mstar_uniform : 1.0 / (im[i] + im[j]);
            const HertzTerms h =
                hertz_terms(ri * rj / (ri + rj), delta, mstar, h_a, h_rt, h_gn, h_gt);
            kn = h.k_n;
            eta_n = h.eta_n;
            kt = h.k_t;
            eta_t = h.eta_t;
          } else {
            const double sqrt_mstar =
                kUniform ? sqrt_mstar_uniform : std::sqrt(1.0 / (im[i] + im[j]));
            eta_n = c_n * sqrt_mstar;
            eta_t = c_t * sqrt_mstar;
          }
          double h0 = hx[k], h1 = hy[k], h2 = hz[k];
          const ContactOut f = linear_contact(dx * inv, dy * inv, dz * inv, delta, vx[i] - vx[j],
                                              vy[i] - vy[j], vz[i] - vz[j], ri * wx[i] + rj * wx[j],
                                              ri * wy[i] + rj * wy[j], ri * wz[i] + rj * wz[j], kn,
                                              eta_n, kt, eta_t, mu, clamp, dt, h0, h1, h2);
          c.hx[t] = h0;
          c.hy[t] = h1;
          c.hz[t] = h2;
          c.fx[t] = f.fx;
          c.fy[t] = f.fy;
          c.fz[t] = f.fz;
          c.gx[t] = f.gx;
          c.gy[t] = f.gy;
          c.gz[t] = f.gz;
          if constexpr (kRolling) {
            const double inertia =
                kUniform ? inertia_uniform : 1.0 / (ii[i] + ii[j]);  // 1 / (1/I_i + 1/I_j)
            const RollingOut m = rolling_resistance(
                dx * inv, dy * inv, dz * inv, wx[i] - wx[j], wy[i] - wy[j], wz[i] - wz[j],
                mu_r * ri * rj / (ri + rj) * kn * delta, inertia / dt);
            c.mx[t] = m.tx;
            c.my[t] = m.ty;
            c.mz[t] = m.tz;
          }
          max_overlap = std::max(max_overlap, delta / (2.0 * std::min(ri, rj)));
        }
        contacts += nt;
        store_chunk<kUniform, kRolling>(c, tk, nt, nl, acc, base, rad, r_uniform);
      }
    }
  }
  if (failed) std::rethrow_exception(failed);
  ContactStats s;
  s.pp_contacts = contacts;
  s.max_overlap = max_overlap;
  return s;
}

// Dispatch to the kernel of the law and the bed (equal radii or not).
ContactStats pair_forces_of(const Particles& p, NeighborList& nl, const ContactLaw& law, double dt,
                            int threads, const std::function<void()>* beside) {
  const bool uniform = p.uniform_inv_mass > 0 && nl.uniform_radius > 0;
  if (law.hertz) {
    if (law.mu_r > 0)
      return uniform ? pair_forces<true, true, true>(p, nl, law, dt, threads, beside)
                     : pair_forces<false, true, true>(p, nl, law, dt, threads, beside);
    return uniform ? pair_forces<true, false, true>(p, nl, law, dt, threads, beside)
                   : pair_forces<false, false, true>(p, nl, law, dt, threads, beside);
  }
  if (law.mu_r > 0)
    return uniform ? pair_forces<true, true, false>(p, nl, law, dt, threads, beside)
                   : pair_forces<false, true, false>(p, nl, law, dt, threads, beside);
  return uniform ? pair_forces<true, false, false>(p, nl, law, dt, threads, beside)
                 : pair_forces<false, false, false>(p, nl, law, dt, threads, beside);
}

}  // namespace

ContactStats compute_pair_forces(const Particles& p, NeighborList& nl, const ContactLaw& law,
                                 double dt, int threads) {
  return pair_forces_of(p, nl, law, dt, threads, nullptr);
}

ContactStats compute_pair_forces_beside(const Particles& p, NeighborList& nl, const ContactLaw& law,
                                        double dt, int threads,
                                        const std::function<void()>& beside) {
  return pair_forces_of(p, nl, law, dt, threads, &beside);
}

void gather_forces_and_kick(Particles& p, const NeighborList& nl, const ContactLaw& law,
                            const Box& box, const Vec3& gravity, double dt, bool kick, int threads,
                            ContactStats& stats) {
  const std::size_t n = p.size();
  const double* __restrict band = nl.band.data();
  const std::size_t* __restrict band_start = nl.band_start.data();
  const std::uint32_t* __restrict reach = nl.block_reach.data();
  const std::uint32_t* __restrict cover = nl.block_cover.data();
  const double k_n = law.k_n, k_t = law.k_t, c_n = law.c_n_pw, c_t = law.c_t_pw;
  const double mu_wall[6] = {law.mu_fb, law.mu_fb, law.mu_pw, law.mu_pw, law.mu_pw, law.mu_pw};
  const double mu_r = law.mu_r;
  const bool clamp = law.clamp_normal, hertz = law.hertz;
  const double half = 0.5 * dt;
  const bool ext = p.ext_fx.size() == n;
  // Local restrict pointers: the stores below cannot alias the arrays' addresses.
  const double* __restrict P_x = p.x.data();
  const double* __restrict P_y = p.y.data();
  const double* __restrict P_z = p.z.data();
  const double* __restrict P_radius = p.radius.data();
  const double* __restrict P_inv_mass = p.inv_mass.data();
  const double* __restrict P_inv_inertia = p.inv_inertia.data();
  const double* __restrict P_ext_fx = p.ext_fx.data();
  const double* __restrict P_ext_fy = p.ext_fy.data();
  const double* __restrict P_ext_fz = p.ext_fz.data();
  double* __restrict P_vx = p.vx.data();
  double* __restrict P_vy = p.vy.data();
  double* __restrict P_vz = p.vz.data();
  double* __restrict P_wx = p.wx.data();
  double* __restrict P_wy = p.wy.data();
  double* __restrict P_wz = p.wz.data();
  double* __restrict P_fx = p.fx.data();
  double* __restrict P_fy = p.fy.data();
  double* __restrict P_fz = p.fz.data();
  double* __restrict P_tx = p.tx.data();
  double* __restrict P_ty = p.ty.data();
  double* __restrict P_tz = p.tz.data();
  double* __restrict P_wall_history = p.wall_history.data();
  std::uint8_t* __restrict P_wall_touch = p.wall_touch.data();
  // Walls: outward normal (from the particle to the wall) and the wall coordinate along it.
  constexpr double kWallN[6][3] = {{-1, 0, 0}, {1, 0, 0},  {0, -1, 0},
                                   {0, 1, 0},  {0, 0, -1}, {0, 0, 1}};

  std::size_t wall_contacts = 0;
  double max_overlap = stats.max_overlap;
#pragma omp parallel for schedule(static) num_threads(threads) \
    reduction(+ : wall_contacts) reduction(max : max_overlap)
  for (std::size_t i = 0; i < n; ++i) {
    const double ri = P_radius[i];
    const double inv_m = P_inv_mass[i], m = 1.0 / inv_m;
    double fx = gravity.x * m, fy = gravity.y * m, fz = gravity.z * m;
    if (ext) {
      fx += P_ext_fx[i];
      fy += P_ext_fy[i];
      fz += P_ext_fz[i];
    }
    double gx = 0, gy = 0, gz = 0;  // sum of n x F_t over pair contacts (torque / r_i)
    const std::size_t b = i / kPairBlock;
    for (std::size_t c = cover[b]; c <= b; ++c) {  // the bands holding i, in block order
      if (i > reach[c]) continue;
      const double* a = band + band_start[c] + 6 * (i - c * kPairBlock);
      fx += a[0];
      fy += a[1];
      fz += a[2];
      gx += a[3];
      gy += a[4];
      gz += a[5];
    }
    // Wall histories are sparse in memory (kWallHistory values a particle, read only at a wall):
    // fetch those of a particle a few iterations ahead that touched a wall last step.
    if (i + 8 < n && P_wall_touch[i + 8]) {
      __builtin_prefetch(&P_wall_history[kWallHistory * (i + 8)]);
      __builtin_prefetch(&P_wall_history[kWallHistory * (i + 8) + 8]);
      __builtin_prefetch(&P_wall_history[kWallHistory * (i + 8) + kWallHistory - 1]);
    }
    // Wall contacts: overlaps against the six faces.
    const double pos[3] = {P_x[i], P_y[i], P_z[i]};
    const double len[3] = {box.lx, box.ly, box.lz};
    double delta[6];
    std::uint8_t touch = 0;
    for (int a = 0; a < 3; ++a) {
      delta[2 * a] = ri - pos[a];
      delta[2 * a + 1] = pos[a] + ri - len[a];
      if (delta[2 * a] > 0) touch |= static_cast<std::uint8_t>(1u << (2 * a));
      if (delta[2 * a + 1] > 0) touch |= static_cast<std::uint8_t>(1u << (2 * a + 1));
    }
    const std::uint8_t had = P_wall_touch[i];
    if (touch | had) {
      double* h = &P_wall_history[kWallHistory * i];
      const double sqrt_m = std::sqrt(m);
      double twx = 0, twy = 0, twz = 0;
      for (int w = 0; w < 6; ++w) {
        const std::uint8_t bit = static_cast<std::uint8_t>(1u << w);
        if (!(touch & bit)) {
          if (had & bit) h[3 * w] = h[3 * w + 1] = h[3 * w + 2] = 0;
          continue;
        }
        ++wall_contacts;
        max_overlap = std::max(max_overlap, delta[w] / (2.0 * ri));
        // A wall is a sphere of infinite radius and mass: R* = r_i, m* = m.
        double kn = k_n, eta_n = c_n * sqrt_m, kt = k_t, eta_t = c_t * sqrt_m;
        if (hertz) {
          const HertzTerms ht =
              hertz_terms(ri, delta[w], m, law.a_pw, law.r_t_pw, law.g_n_pw, law.g_t_pw);
          kn = ht.k_n;
          eta_n = ht.eta_n;
          kt = ht.k_t;
          eta_t = ht.eta_t;
        }
        const ContactOut c =
            linear_contact(kWallN[w][0], kWallN[w][1], kWallN[w][2], delta[w], P_vx[i], P_vy[i],
                           P_vz[i], ri * P_wx[i], ri * P_wy[i], ri * P_wz[i], kn, eta_n, kt, eta_t,
                           mu_wall[w], clamp, dt, h[3 * w], h[3 * w + 1], h[3 * w + 2]);
        fx += c.fx;
        fy += c.fy;
        fz += c.fz;
        twx += c.gx;
        twy += c.gy;
        twz += c.gz;
        if (mu_r > 0) {  // a wall is a sphere of infinite radius and inertia: R* = r_i, I* = I_i
          const RollingOut roll =
              rolling_resistance(kWallN[w][0], kWallN[w][1], kWallN[w][2], P_wx[i], P_wy[i],
                                 P_wz[i], mu_r * ri * kn * delta[w], 1.0 / (P_inv_inertia[i] * dt));
          twx += roll.tx / ri;
          twy += roll.ty / ri;
          twz += roll.tz / ri;
        }
      }
      gx += twx;
      gy += twy;
      gz += twz;
      P_wall_touch[i] = touch;
    }
    const double tx = ri * gx, ty = ri * gy, tz = ri * gz;
    P_fx[i] = fx;
    P_fy[i] = fy;
    P_fz[i] = fz;
    P_tx[i] = tx;
    P_ty[i] = ty;
    P_tz[i] = tz;
    if (kick) {
      const double hm = half * inv_m, hi = half * P_inv_inertia[i];
      P_vx[i] += hm * fx;
      P_vy[i] += hm * fy;
      P_vz[i] += hm * fz;
      P_wx[i] += hi * tx;
      P_wy[i] += hi * ty;
      P_wz[i] += hi * tz;
    }
  }
  stats.pw_contacts += wall_contacts;
  stats.max_overlap = max_overlap;
}

DriftResult kick_drift(Particles& p, const NeighborList& nl, const Box& box, double dt,
                       int threads) {
  const std::size_t n = p.size();
  const double half = 0.5 * dt;
  double max_d2 = 0;
  int bad = 0;
  const bool have_ref = nl.x0.size() == n;
  const double* __restrict P_fx = p.fx.data();
  const double* __restrict P_fy = p.fy.data();
  const double* __restrict P_fz = p.fz.data();
  const double* __restrict P_tx = p.tx.data();
  const double* __restrict P_ty = p.ty.data();
  const double* __restrict P_tz = p.tz.data();
  const double* __restrict P_radius = p.radius.data();
  const double* __restrict P_inv_mass = p.inv_mass.data();
  const double* __restrict P_inv_inertia = p.inv_inertia.data();
  double* __restrict P_x = p.x.data();
  double* __restrict P_y = p.y.data();
  double* __restrict P_z = p.z.data();
  double* __restrict P_vx = p.vx.data();
  double* __restrict P_vy = p.vy.data();
  double* __restrict P_vz = p.vz.data();
  double* __restrict P_wx = p.wx.data();
  double* __restrict P_wy = p.wy.data();
  double* __restrict P_wz = p.wz.data();
  const double* __restrict L_x0 = nl.x0.data();
  const double* __restrict L_y0 = nl.y0.data();
  const double* __restrict L_z0 = nl.z0.data();
  const double sx = nl.shift_x, sy = nl.shift_y, sz = nl.shift_z;
#pragma omp parallel for simd schedule(static) num_threads(threads) reduction(max       \
                                                                              : max_d2) \
    reduction(|                                                                         \
              : bad)
  for (std::size_t i = 0; i < n; ++i) {
    const double hm = half * P_inv_mass[i], hi = half * P_inv_inertia[i];
    const double vx = P_vx[i] + hm * P_fx[i];
    const double vy = P_vy[i] + hm * P_fy[i];
    const double vz = P_vz[i] + hm * P_fz[i];
    P_vx[i] = vx;
    P_vy[i] = vy;
    P_vz[i] = vz;
    P_wx[i] += hi * P_tx[i];
    P_wy[i] += hi * P_ty[i];
    P_wz[i] += hi * P_tz[i];
    const double x = P_x[i] + dt * vx, y = P_y[i] + dt * vy, z = P_z[i] + dt * vz;
    P_x[i] = x;
    P_y[i] = y;
    P_z[i] = z;
    // Inside the box up to one radius (contacts push back); NaN fails every comparison.
    bad |= inside(box, x, y, z, P_radius[i]) ? 0 : 1;
    if (have_ref) {
      const double dx = x - L_x0[i] - sx, dy = y - L_y0[i] - sy, dz = z - L_z0[i] - sz;
      max_d2 = std::max(max_d2, dx * dx + dy * dy + dz * dz);
    } else {
      max_d2 = 1e300;
    }
  }
  return {max_d2, bad != 0};
}

}  // namespace sim
