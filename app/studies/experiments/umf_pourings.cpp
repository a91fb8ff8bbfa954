// u_mf over several pourings of each angle: every read-out's mean and pouring spread, the held
// levels, the plateau's flatness, and the error bar of the quoted u_mf; its section of the report.
#include "sim/analysis/statistics.h"
#include "sim/angles.h"

#include "app/studies/experiments.h"
#include "app/studies/experiments/internal.h"
#include "app/studies/experiments/jobs.h"
#include "app/studies/experiments/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace app {

using namespace detail;

namespace {

double or_zero(double x) { return std::isfinite(x) ? x : 0.0; }

}  // namespace

MeanSpread spread_of(const std::vector<double>& v) {
  std::vector<double> finite;
  for (double x : v)
    if (std::isfinite(x)) finite.push_back(x);
  MeanSpread s;
  s.n = static_cast<int>(finite.size());
  s.mean = finite.empty() ? std::nan("") : sim::mean_sd(finite, &s.sd);
  if (finite.empty()) s.sd = std::nan("");
  return s;
}

UmfPourings combine_pourings(const std::vector<UmfAngle>& pourings, const UmfDtBias& bias) {
  UmfPourings out;
  out.pourings = pourings;
  if (pourings.empty()) return out;
  out.angle_deg = pourings.front().angle_deg;
  std::vector<double> weight, fit, onset, eps, settled, protocol, statistical;
  for (const UmfAngle& a : pourings) {
    weight.push_back(a.readouts.weight);
    fit.push_back(a.fit.umf);
    // A "plateau" of one level (the top one) is no plateau: dP never stopped changing.
    onset.push_back(a.readouts.onset_levels >= 2 ? a.readouts.onset : std::nan(""));
    eps.push_back(a.eps_mf);
    settled.push_back(a.settled_height);
    protocol.push_back(a.umf_uncertainty_protocol);
    statistical.push_back(a.umf_uncertainty_statistical);
    const double weight_cos = a.weight_per_area * std::cos(sim::radians(a.angle_deg));
    for (const UmfLevel& l : a.levels) {
      ++out.levels;
      if (l.lid_supported) ++(l.lid_contact >= 0.5 ? out.held_lid : out.held_walls);
      if (std::isfinite(a.fit.umf) && l.u > 1.15 * a.fit.umf && weight_cos > 0)
        out.worst_plateau = std::max(out.worst_plateau, std::abs(l.dp / weight_cos - 1));
    }
  }
  out.weight = spread_of(weight);
  out.fit = spread_of(fit);
  out.onset = spread_of(onset);
  out.eps_mf = spread_of(eps);
  out.settled_height = spread_of(settled);
  // The read-out spread: half the range of the read-outs' means (those that exist at this angle).
  double lo = INFINITY, hi = -INFINITY;
  for (double m : {out.weight.mean, out.fit.mean, out.onset.mean})
    if (std::isfinite(m)) lo = std::min(lo, m), hi = std::max(hi, m);
  out.readout_spread = hi >= lo ? (hi - lo) / 2 : std::nan("");
  // The protocol and fit terms: their rms over the pourings.
  double pp = 0, ss = 0;
  for (std::size_t k = 0; k < pourings.size(); ++k) {
    pp += or_zero(protocol[k]) * or_zero(protocol[k]);
    ss += or_zero(statistical[k]) * or_zero(statistical[k]);
  }
  out.protocol = std::sqrt(pp / static_cast<double>(pourings.size()));
  out.statistical = std::sqrt(ss / static_cast<double>(pourings.size()));
  out.bias = bias;
  out.dt_bias = bias.found ? std::abs(bias.relative) * or_zero(out.fit.mean) : 0.0;
  const double pouring = or_zero(out.fit.sd);
  out.total = std::sqrt(
      pouring * pouring + or_zero(out.readout_spread) * or_zero(out.readout_spread) +
      out.protocol * out.protocol + out.statistical * out.statistical + out.dt_bias * out.dt_bias);
  return out;
}

namespace detail {

std::vector<UmfPourings> run_umf_pourings(const sim::Case& bed, const ExperimentOptions& options,
                                          const UmfSweep& sweep, int seeds) {
  const std::size_t angles = options.angles.size(), n = static_cast<std::size_t>(seeds);
  const std::vector<UmfAngle> units = for_each_unit<UmfAngle>(
      bed, options, angles * n,
      [&](std::size_t k) {
        return "u_mf sweep " + angle_label(options.angles[k / n]) + " pouring " +
               std::to_string(k % n + 1);
      },
      [&](std::size_t k, const sim::Case& b, bool progress) {
        sim::Case poured = b;
        poured.particles.seed = b.particles.seed + static_cast<std::uint64_t>(k % n);
        return run_umf_sweep(poured, options.angles[k / n], sweep, progress);
      });
  const UmfDtBias& bias = options.umf_dt_bias;
  std::vector<UmfPourings> out;
  for (std::size_t i = 0; i < angles; ++i)
    out.push_back(combine_pourings(
        std::vector<UmfAngle>(units.begin() + static_cast<std::ptrdiff_t>(i * n),
                              units.begin() + static_cast<std::ptrdiff_t>((i + 1) * n)),
        bias));
  return out;
}

int umf_seeds(const sim::Case& bed, const ExperimentOptions& options) {
  return options.quick ? 1 : std::max(1, bed.experiment.umf_seeds);
}

void umf_pourings_section(Report& r, const std::vector<UmfPourings>& angles) {
  if (angles.empty()) return;
  const UmfPourings& first = angles.front();
  std::ostringstream& md = r.md;
  md << "### u_mf over " << first.pourings.size() << " pouring"
     << (first.pourings.size() > 1 ? "s" : "") << " per angle\n\n"
     << "Each read-out's mean +- its pouring-to-pouring standard deviation (particles.seed, +1, "
        "...). The quoted u_mf is the break fit; its error bar *total* is, in quadrature, the "
        "pouring spread, the read-out spread (half the range of the three means), the protocol "
        "term (the hold: first against second half of the held windows, rms over the pourings), "
        "the fit's statistics, and the dt bias";
  if (first.bias.found)
    md << " (u_mf at this fidelity against `resolved`, from " << first.bias.source << ")";
  else
    md << " (not measured for this fidelity: left out)";
  md << ". *Held*: levels above 1.2 W cos theta / A, against the lid or carried by the walls. "
        "*Worst plateau*: the largest |dP / (W cos theta / A) - 1| of the levels above 1.15 u_mf "
        "(break fit).\n\n"
     << "| angle | u_mf (break fit) | total error | pouring sd | read-out spread | protocol | dt "
        "bias | weight | onset | eps_mf | settled bed, m | held (lid, walls) of levels | worst "
        "plateau | paper |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  nlohmann::json json = nlohmann::json::array();
  for (const UmfPourings& a : angles) {
    md << "| " << a.angle_deg << " | " << fixed(a.fit.mean, 2) << " | " << fixed(a.total, 2)
       << " | " << fixed(a.fit.sd, 2) << " | " << fixed(a.readout_spread, 2) << " | "
       << fixed(a.protocol, 2) << " | " << fixed(a.dt_bias, 2) << " | " << plus_minus(a.weight, 2)
       << " | " << plus_minus(a.onset, 2) << " | " << plus_minus(a.eps_mf, 3) << " | "
       << plus_minus(a.settled_height, 3) << " | " << a.held_lid << ", " << a.held_walls << " of "
       << a.levels << " | " << fixed(a.worst_plateau, 2) << " | "
       << fixed(r.reference.umf_at(a.angle_deg), 1) << " |\n";
    const auto spread_json = [](const MeanSpread& s) {
      return nlohmann::json{
          {"mean", finite_or_null(s.mean)}, {"sd", finite_or_null(s.sd)}, {"n", s.n}};
    };
    nlohmann::json each = nlohmann::json::array();
    for (const UmfAngle& p : a.pourings)
      each.push_back({{"fit", finite_or_null(p.fit.umf)},
                      {"weight", finite_or_null(p.readouts.weight)},
                      {"onset", finite_or_null(p.readouts.onset)},
                      {"eps_mf", p.eps_mf},
                      {"settled_height", p.settled_height}});
    json.push_back({{"angle_deg", a.angle_deg},
                    {"pourings", a.pourings.size()},
                    {"umf", finite_or_null(a.fit.mean)},
                    {"umf_error_total", finite_or_null(a.total)},
                    {"pouring_sd", finite_or_null(a.fit.sd)},
                    {"readout_spread", finite_or_null(a.readout_spread)},
                    {"protocol", a.protocol},
                    {"statistical", a.statistical},
                    {"dt_bias", a.dt_bias},
                    {"dt_bias_source", a.bias.found ? a.bias.source : ""},
                    {"weight", spread_json(a.weight)},
                    {"fit", spread_json(a.fit)},
                    {"onset", spread_json(a.onset)},
                    {"eps_mf", spread_json(a.eps_mf)},
                    {"settled_height", spread_json(a.settled_height)},
                    {"held_lid", a.held_lid},
                    {"held_walls", a.held_walls},
                    {"levels", a.levels},
                    {"worst_plateau", a.worst_plateau},
                    {"paper_umf", finite_or_null(r.reference.umf_at(a.angle_deg))},
                    {"each", each}});
  }
  r.json["umf_pourings"] = json;
  md << "\nThe curves, tables and fits above are of the first pouring.\n\n";
}

void print_umf_pourings(const std::vector<UmfPourings>& angles) {
  for (const UmfPourings& a : angles)
    std::fprintf(stderr,
                 "  %4.0f deg, %zu pouring(s): u_mf %.2f +- %.2f m/s (pouring sd %.2f, read-out "
                 "spread %.2f); weight %.2f, onset %.2f; held %d (lid) %d (walls) of %d\n",
                 a.angle_deg, a.pourings.size(), a.fit.mean, a.total, or_zero(a.fit.sd),
                 or_zero(a.readout_spread), a.weight.mean, a.onset.mean, a.held_lid, a.held_walls,
                 a.levels);
}

}  // namespace detail

}  // namespace app
