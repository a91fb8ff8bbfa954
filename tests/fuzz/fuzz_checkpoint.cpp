// Fuzz target: the checkpoint reader (sim::read_checkpoint_extras, sim::read_checkpoint). The input
// is a checkpoint file. Each input is read twice: as it is (the header checks: magic, version,
// length, checksum) and, when it starts with the magic, once more with its length and checksum
// made to match, so that mutations reach the record parser behind the checksum. Only a
// sim::CheckpointError may come out.
#include "sim/checkpoint.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>

#include "tests/fuzz/fuzz_common.h"

namespace {

constexpr std::size_t kHeaderSize = 8 + 4 + 8 + 8;  // magic, version, length, checksum

void read(const std::string& bytes) {
  const auto file = fuzz::input_file(
      "checkpoint", reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), ".fbck");
  try {
    sim::read_checkpoint_extras(file);
  } catch (const sim::CheckpointError&) {
  } catch (const std::exception& e) {
    fuzz::unexpected("read_checkpoint_extras threw something other than CheckpointError", e.what());
  } catch (...) {
    fuzz::unexpected("read_checkpoint_extras threw something other than CheckpointError",
                     "not a std::exception");
  }
  try {
    sim::State state;
    sim::CheckpointExtras extras;
    sim::read_checkpoint(file, state, extras);
  } catch (const sim::CheckpointError&) {
  } catch (const std::exception& e) {
    fuzz::unexpected("read_checkpoint threw something other than CheckpointError", e.what());
  } catch (...) {
    fuzz::unexpected("read_checkpoint threw something other than CheckpointError",
                     "not a std::exception");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  read(bytes);
  if (size >= kHeaderSize && std::memcmp(data, "FBCKPT\r\n", 8) == 0) {
    const std::uint64_t length = size - kHeaderSize;
    const std::uint64_t checksum =
        sim::checkpoint_checksum(std::string_view(bytes).substr(kHeaderSize));
    std::string fixed = bytes;
    std::memcpy(fixed.data() + 12, &length, 8);
    std::memcpy(fixed.data() + 20, &checksum, 8);
    if (fixed != bytes) read(fixed);
  }
  return 0;
}
