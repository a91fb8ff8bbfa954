// Tail masks of the AVX-512 loops in the neighbour search and the pair kernel: the first
// min(left, width) lanes of a vector. Only in builds that have AVX-512 (the portable build keeps
// the scalar loops).
#pragma once

#if defined(__AVX512F__)
#include <cstddef>
#include <immintrin.h>

namespace sim {

inline __mmask8 first_lanes8(std::size_t left) {
  return left >= 8 ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << left) - 1u);
}

inline __mmask16 first_lanes16(std::size_t left) {
  return left >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << left) - 1u);
}

}  // namespace sim
#endif
