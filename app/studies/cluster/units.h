// Independent units of work (an angle's sweep, a rung's pouring) spread over the MPI world: rank 0
// hands them out one at a time, longest first, to every rank including itself, gathers what they
// return and sends the whole set back to every rank, so that the command goes on from identical
// results everywhere. Rank 0 alone goes on to write the command's files: the other ranks wait at
// the end of each call for the next call (rank 0 has reached it) or for rank 0's cluster::leave,
// where they leave the world without returning into the command.
//
// A unit's result travels as CBOR of its nlohmann::json form (to_json / from_json found by ADL):
// doubles keep every bit, so a result read back equals the one computed.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace app::cluster {

struct UnitPlan {
  std::size_t count = 0;
  std::function<double(std::size_t)> cost;        // expected work (any unit): longest first
  std::function<std::string(std::size_t)> label;  // for progress and errors: "u_mf sweep 30 deg"
  bool progress = true;                           // rank 0 prints a line per finished unit
};

using Bytes = std::vector<std::uint8_t>;

// Called on rank 0 as each unit's result arrives (one call at a time), before the others have
// finished: to keep it on disk at once (a job that dies later loses only the units in flight).
using OnResult = std::function<void(std::size_t unit, const Bytes& result)>;

// Every rank calls it with the same plan (the same command line gives the same plan). `run(k)`
// returns unit k's result, encoded; every rank gets every unit's. A unit that throws is reported
// by its label, rank and message once every other unit has finished: rank 0 then throws
// std::runtime_error naming each failed unit (the other ranks wait for cluster::leave).
std::vector<Bytes> run_encoded(const UnitPlan& plan, const std::function<Bytes(std::size_t)>& run,
                               const OnResult& on_result = {});

// The same with results of a type nlohmann::json converts both ways.
// `on_result(k, result)` as OnResult (may be omitted).
template <class Result, class Fn>
std::vector<Result> run_units(
    const UnitPlan& plan, Fn one,
    const std::function<void(std::size_t, const Result&)>& on_result = {}) {
  OnResult decoded;
  if (on_result)
    decoded = [&](std::size_t k, const Bytes& b) {
      on_result(k, nlohmann::json::from_cbor(b).get<Result>());
    };
  const std::vector<Bytes> encoded = run_encoded(
      plan, [&](std::size_t k) { return nlohmann::json::to_cbor(nlohmann::json(one(k))); },
      decoded);
  std::vector<Result> results;
  results.reserve(encoded.size());
  for (const Bytes& b : encoded) results.push_back(nlohmann::json::from_cbor(b).get<Result>());
  return results;
}

}  // namespace app::cluster
