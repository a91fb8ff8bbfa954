// One side of tools/ab: compiled with -Dsim=simX -DSIDE=X, it drives that copy of sim/.
#include "sim/case.h"
#include "sim/state.h"
#include "sim/step.h"
// ab.sh compiles this file against sim/ at any revision: those before sim/run_start.h spell the
// start themselves (below).
#if __has_include("sim/run_start.h")
#include "sim/run_start.h"
#define AB_HAVE_RUN_START 1
#endif

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define STR2(a) #a
#define STR(a) STR2(a)

namespace {
std::unique_ptr<sim::State> g_state;  // this side's bed (a tool, not the simulator)
}

// Pour and settle on 2 threads, switch the gas on and let the sudden start pass (0.05 s at the
// case dt), then step at dt on `threads` threads: the state bench cfd-dem measures.
// Case overrides for this side from the environment: AB_SET_A / AB_SET_B = "key=value;key=value".
static std::vector<std::string> overrides() {
  std::vector<std::string> out;
  const char* env = std::getenv(STR(CAT(AB_SET_, SIDE)));
  std::string rest = env ? env : "";
  for (std::size_t at; !rest.empty(); rest = at == std::string::npos ? "" : rest.substr(at + 1)) {
    at = rest.find(';');
    if (at != 0) out.push_back(rest.substr(0, at));
  }
  return out;
}

extern "C" void CAT(setup_, SIDE)(const char* path, double dt, int threads) {
  sim::Case setup = sim::load_case(path, overrides());
#ifdef AB_HAVE_RUN_START
  setup.numerics.threads = 2;  // make_state takes the set-up's threads from here
  sim::RunStartOptions start;
  start.gas = sim::GasStart::always;
  g_state = std::make_unique<sim::State>(sim::start_run(setup, start).state);
#else
  g_state = std::make_unique<sim::State>(sim::make_state(setup));
  g_state->threads = 2;
  sim::prepare_bed(*g_state, setup);
  sim::enable_gas(*g_state, setup);
#endif
  for (int k = 0; k < static_cast<int>(0.05 / g_state->dt); ++k) sim::step(*g_state);
  g_state->dt = dt;
  g_state->threads = threads;
}
extern "C" double CAT(run_, SIDE)(int steps) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) sim::step(*g_state);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
