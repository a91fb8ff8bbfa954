// Input checks shared by sim's pure functions (the correlations, the analysis): each throws
// std::invalid_argument naming the problem.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sim::checks {

inline std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

inline void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

inline void require_positive(double v, const char* name) {
  require(v > 0 && std::isfinite(v),
          std::string(name) + ": must be > 0 and finite (got " + number(v) + ")");
}

}  // namespace sim::checks
