// The messages between rank 0 and the other ranks (app/cluster/units.cpp, world.cpp).
// Rank 0 -> rank r, tag kTagWork, one int64: a unit index (>= 0) to run, or a code below.
// Rank r -> rank 0, tag kTagResult: int64 unit (-1: "ready", no result), int64 ok (1) or failed
// (0), double wall seconds, then the encoded result (ok) or the error text (failed).
// Rank 0 -> rank r, tag kTagResults, after kEndOfPhase: uint8 1 (all ran) or 0 (a unit failed),
// then per unit a uint64 length and its bytes.
#pragma once

#include <cstdint>

namespace app::cluster::detail {

inline constexpr std::int64_t kEndOfPhase = -1;  // no more units in this call
inline constexpr std::int64_t kContinue = -2;    // rank 0 reached the next call
inline constexpr std::int64_t kDone = -3;        // rank 0 is done: leave the world
inline constexpr int kTagWork = 11, kTagResult = 12, kTagResults = 13;

#ifdef FLUIDBED_MPI
void send_code(int rank, std::int64_t code);
#endif

}  // namespace app::cluster::detail
