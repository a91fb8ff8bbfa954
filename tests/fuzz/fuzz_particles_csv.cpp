// Fuzz target: the particle CSV reader and the placement checks (sim::read_particles_csv,
// sim::place_particles) against a 4-particle case. The input is the CSV file. Only a
// sim::InitialStateError may come out.
#include "sim/case.h"
#include "sim/initial_state.h"
#include "sim/state.h"
#include "sim/step.h"

#include <cstddef>
#include <cstdint>
#include <exception>

#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const sim::Case setup = sim::load_case_string(
      "[column]\nwidth = 0.04\nheight = 0.2\n[particles]\ncount = 4\n", {"numerics.threads=1"});
  const auto file = fuzz::input_file("particles", data, size, ".csv");
  try {
    const sim::ParticleTable table = sim::read_particles_csv(file);
    sim::State state = sim::make_state(setup);
    sim::place_particles(state, setup, table);
  } catch (const sim::InitialStateError&) {
  } catch (const std::exception& e) {
    fuzz::unexpected(
        "read_particles_csv/place_particles threw something other than "
        "InitialStateError",
        e.what());
  } catch (...) {
    fuzz::unexpected(
        "read_particles_csv/place_particles threw something other than "
        "InitialStateError",
        "not a std::exception");
  }
  return 0;
}
