// Fuzz target: the checkpoint reader (sim::read_checkpoint_extras, sim::read_checkpoint). The input
// is a checkpoint file. Each input is read twice: as it is (the header checks: magic, version,
// length, checksum) and, when it starts with the magic, once more with its length and checksum
// made to match, so that mutations reach the record parser behind the checksum, and, when its
// records parse, a third time with one record changed by a plan read from the input's last bytes
// (cut short by one element, one element set to a huge, negative, zero or NaN value) and the
// checksum recomputed: a valid file with one crafted record, which is what reaches the state's
// checks (sim/state_check.h). Only a sim::CheckpointError may come out.
#include "sim/checkpoint.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "tests/checkpoint_records.h"
#include "tests/fuzz/fuzz_common.h"

namespace {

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

// One record of `file` changed as the plan (the input's last 4 bytes) says, the header made to
// match.
std::string crafted(const std::string& file, std::vector<checkpoint_records::Record> records) {
  std::uint32_t plan = 0;
  std::memcpy(&plan, file.data() + file.size() - 4, 4);
  checkpoint_records::Record& r = records[plan % records.size()];
  const unsigned op = (plan >> 16) % 5;
  if (op == 0 && r.count > 0) {
    checkpoint_records::drop_last(r);
  } else if (r.count > 0) {  // one element set to a huge, negative, zero or NaN value
    const std::size_t i = (plan >> 8) % 256 % r.count;
    const double reals[] = {1e300, -1.0, 0.0, std::numeric_limits<double>::quiet_NaN()};
    const std::int64_t integers[] = {std::int64_t{1} << 62, -1, 0, 0};
    const std::uint32_t words[] = {0xfffffff0u, 0xffffffffu, 0u, 0u};
    if (checkpoint_records::width_of(r.tag) == 8 && (plan & 0x80000000u))
      checkpoint_records::set(r, i, reals[op - 1]);
    else if (checkpoint_records::width_of(r.tag) == 8)
      checkpoint_records::set(r, i, integers[op - 1]);
    else if (checkpoint_records::width_of(r.tag) == 4)
      checkpoint_records::set(r, i, words[op - 1]);
    else
      r.data[i] = static_cast<char>(op == 1 ? 0xff : 0);
  }
  return checkpoint_records::file_of(file, records);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  read(bytes);
  if (size >= checkpoint_records::kHeader && std::memcmp(data, "FBCKPT\r\n", 8) == 0) {
    const std::uint64_t length = size - checkpoint_records::kHeader;
    const std::uint64_t checksum =
        sim::checkpoint_checksum(std::string_view(bytes).substr(checkpoint_records::kHeader));
    std::string fixed = bytes;
    std::memcpy(fixed.data() + 12, &length, 8);
    std::memcpy(fixed.data() + 20, &checksum, 8);
    if (fixed != bytes) read(fixed);
    if (auto records = checkpoint_records::records_of(fixed); records && !records->empty())
      read(crafted(fixed, std::move(*records)));
  }
  return 0;
}
