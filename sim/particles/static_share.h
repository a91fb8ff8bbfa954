// The share of n items that OpenMP's schedule(static) (no chunk size) gives thread t of nth: n /
// nth each, one more for the first n % nth, in order. Loops that must touch the same items as a
// static loop before them (so that the cache lines stay on one core) take it by hand.
#pragma once

#include <algorithm>
#include <cstddef>

namespace sim {

struct ItemRange {
  std::size_t lo = 0, hi = 0;  // [lo, hi)
};

inline ItemRange static_share(std::size_t n, std::size_t t, std::size_t nth) {
  const std::size_t q = n / nth, r = n % nth;
  const std::size_t lo = t * q + std::min(t, r);
  return {lo, lo + q + (t < r ? 1 : 0)};
}

}  // namespace sim
