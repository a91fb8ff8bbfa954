#include "sim/coupling/drag_model.h"

#include <cmath>

namespace sim {

double drag_cd_re(DragModel model, double re) {
  const double c_inf = model == DragModel::seed ? 0.43 : 0.44;
  return re <= 1000.0 ? 24.0 * (1.0 + 0.15 * std::pow(re, 0.687)) : c_inf * re;
}

namespace {

double ergun(const DragParameters& q, double eps, double re) {
  return q.viscosity * (1.0 - eps) / (q.diameter * q.diameter * eps) *
         (150.0 * (1.0 - eps) + 1.75 * re);
}

double wen_yu(const DragParameters& q, double eps, double re) {
  const double n = q.model == DragModel::seed ? 2.7 : 2.65;
  return 0.75 * drag_cd_re(q.model, re) * q.viscosity * (1.0 - eps) / (q.diameter * q.diameter) *
         std::pow(eps, -n);
}

}  // namespace

double drag_beta(const DragParameters& q, double eps, double slip) {
  const double re = eps * q.density * std::fabs(slip) * q.diameter / q.viscosity;
  switch (q.model) {
    case DragModel::seed:
    case DragModel::gidaspow:
      return eps <= 0.8 ? ergun(q, eps, re) : wen_yu(q, eps, re);
    case DragModel::gidaspow_smooth: {
      const double phi = 0.5 + std::atan(262.5 * (eps - 0.8)) / M_PI;
      return phi * wen_yu(q, eps, re) + (1.0 - phi) * ergun(q, eps, re);
    }
  }
  return 0.0;
}

}  // namespace sim
