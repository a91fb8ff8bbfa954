// Run under mpirun (tests/CMakeLists.txt: mpi.units_np2, mpi.units_np3): the scheduler of
// app/cluster/units.h across real ranks. Three calls in a row, as a command makes them:
//  1. seven units of known results (each rank must get all of them, exact, in unit order; more
//     than one rank must have run some; the longest went first);
//  2. a call with no units (the other ranks still stop at its end);
//  3. five units of which one throws: the other four finish and reach on_result, and rank 0's
//     error names the failed unit, its rank and the message.
// Rank 0 prints what failed and exits 1, or "cluster units: ok" and 0; the others leave when
// rank 0 does (cluster::leave), never returning past the last call.
#include "app/studies/cluster/units.h"
#include "app/studies/cluster/world.h"

#include <chrono>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

namespace {

struct Piece {
  int unit = 0, rank = 0;
  double value = 0;
  long started_ns = 0;
};
void to_json(nlohmann::json& j, const Piece& p) {
  j = {{"unit", p.unit}, {"rank", p.rank}, {"value", p.value}, {"started_ns", p.started_ns}};
}
void from_json(const nlohmann::json& j, Piece& p) {
  j.at("unit").get_to(p.unit);
  j.at("rank").get_to(p.rank);
  j.at("value").get_to(p.value);
  j.at("started_ns").get_to(p.started_ns);
}

long now_ns() {
  return static_cast<long>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                               std::chrono::steady_clock::now().time_since_epoch())
                               .count());
}

// An exact value no rounding reproduces by accident.
double value_of(int k) { return 1.0 / (3.0 + k) + 1e-17 * k; }

int failures = 0;
void expect(bool ok, const std::string& what) {
  if (!ok) {
    ++failures;
    std::fprintf(stderr, "cluster units: FAILED: %s\n", what.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  app::cluster::join(argc, argv);
  const int rank = app::cluster::rank();

  app::cluster::UnitPlan seven;
  seven.count = 7;
  seven.cost = [](std::size_t k) { return static_cast<double>(k); };  // 6 is the longest
  seven.label = [](std::size_t k) { return "unit-" + std::to_string(k); };
  const std::vector<Piece> got = app::cluster::run_units<Piece>(seven, [&](std::size_t k) {
    Piece p{static_cast<int>(k), rank, value_of(static_cast<int>(k)), now_ns()};
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    return p;
  });
  std::set<int> ranks;
  expect(got.size() == 7, "seven results");
  for (std::size_t k = 0; k < got.size(); ++k) {
    expect(got[k].unit == static_cast<int>(k), "unit order");
    expect(got[k].value == value_of(static_cast<int>(k)),
           "exact value of unit " + std::to_string(k));
    ranks.insert(got[k].rank);
  }
  expect(ranks.size() == static_cast<std::size_t>(std::min(app::cluster::size(), 7)),
         "every rank ran units (" + std::to_string(ranks.size()) + " did)");
  for (std::size_t k = 0; k + 1 < got.size(); ++k)  // no unit began before a longer one (+10 ms)
    expect(got[k].started_ns + 10'000'000 >= got[6].started_ns, "longest first");

  app::cluster::UnitPlan none;
  expect(app::cluster::run_units<Piece>(none, [](std::size_t) { return Piece{}; }).empty(),
         "no units, no results");

  app::cluster::UnitPlan five;
  five.count = 5;
  five.label = [](std::size_t k) { return "unit-" + std::to_string(k); };
  int kept = 0;
  try {
    app::cluster::run_units<Piece>(
        five,
        [&](std::size_t k) {
          std::this_thread::sleep_for(std::chrono::milliseconds(100));
          if (k == 2) throw std::runtime_error("boom");
          return Piece{static_cast<int>(k), rank, value_of(static_cast<int>(k)), now_ns()};
        },
        [&](std::size_t, const Piece&) { ++kept; });
    expect(false, "a failed unit throws on rank 0");
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    expect(m.find("1 of 5 units failed") != std::string::npos, "count in: " + m);
    expect(m.find("unit-2 (rank ") != std::string::npos, "label and rank in: " + m);
    expect(m.find("boom") != std::string::npos, "message in: " + m);
    expect(kept == 4, "the other four kept (" + std::to_string(kept) + ")");
  }
  if (rank == 0 && failures == 0)
    std::printf("cluster units: ok (%d ranks)\n", app::cluster::size());
  app::cluster::leave();
  return failures == 0 ? 0 : 1;
}
