// Writes the seed checkpoints of corpus/fuzz_checkpoint into DIR: a poured 4-particle bed without
// and with the gas (the smallest real checkpoints), and cut, flipped and other-version copies.
// Usage: make_checkpoint_seeds DIR
#include "sim/case.h"
#include "sim/checkpoint.h"
#include "sim/step.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void put(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const fs::path dir = argv[1];
  fs::create_directories(dir);
  for (const bool gas : {false, true}) {
    const sim::Case setup = sim::load_case_string(
        "[column]\nwidth = 0.04\nheight = 0.05\n[particles]\ncount = 4\n[gas]\nmodel = \"" +
            std::string(
                gas ? "coupled\"\ncells = [2, 3]\n[inlet]\nschedule = [[0, 0.5], [0.1, 1.0]]"
                    : "none\"") +
            "\n[fill]\nmax_time = 0.05\n",
        {"numerics.threads=1"});
    sim::State state = sim::make_state(setup);
    sim::prepare_bed(state, setup);
    if (gas) sim::enable_gas(state, setup);
    for (int n = 0; n < 3; ++n) sim::step(state);
    sim::CheckpointExtras extras;
    extras.case_toml = sim::to_toml(setup);
    extras.numbers["next_output"] = 0.01;
    extras.texts["phase"] = "run";
    const std::string name = gas ? "gas" : "dem";
    const fs::path file = dir / ("real_" + name + ".fbck");
    sim::write_checkpoint(file, state, extras);
    // The seed must be a checkpoint the reader takes (else the fuzzer starts from refusals only).
    sim::State back;
    sim::CheckpointExtras extras_back;
    sim::read_checkpoint(file, back, extras_back);
    if (back.particles.size() != state.particles.size() || back.gas_on != gas) {
      std::fprintf(stderr, "%s does not read back as written\n", file.c_str());
      return 1;
    }
    const std::string bytes = slurp(file);
    put(dir / ("cut_header_" + name + ".fbck"), bytes.substr(0, 20));
    put(dir / ("cut_half_" + name + ".fbck"), bytes.substr(0, bytes.size() / 2));
    std::string flipped = bytes;
    flipped[bytes.size() / 3] ^= 0x10;
    put(dir / ("flipped_" + name + ".fbck"), flipped);
    std::string version = bytes;
    version[8] = static_cast<char>(sim::kCheckpointVersion + 1);
    put(dir / ("version_" + name + ".fbck"), version);
  }
  put(dir / "empty.fbck", "");
  put(dir / "not_a_checkpoint.fbck", "id,group,x,y,z\n");
  return 0;
}
