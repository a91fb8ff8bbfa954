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

// The payload's records (name, tag, count, elements) from `at`; false when they do not parse.
struct Record {
  std::size_t count_at, data_at, width;
  std::uint64_t count;
};
bool records_of(const std::string& b, std::vector<Record>& out) {
  std::size_t at = kHeaderSize;
  while (at < b.size()) {
    std::uint32_t name = 0;
    if (b.size() - at < 4) return false;
    std::memcpy(&name, b.data() + at, 4);
    at += 4;
    if (b.size() - at < std::size_t{name} + 9) return false;
    at += name;
    const char tag = b[at++];
    const std::size_t width = tag == 'd' || tag == 'l' || tag == 'L' ? 8
                              : tag == 'i' || tag == 'u'             ? 4
                                                                     : 1;
    Record r{at, at + 8, width, 0};
    std::memcpy(&r.count, b.data() + at, 8);
    at += 8;
    if (r.count > (b.size() - at) / width) return false;
    at += r.count * width;
    out.push_back(r);
  }
  return !out.empty();
}

// One record changed as the plan (the input's last 4 bytes) says, the header made to match.
std::string crafted(const std::string& bytes, const std::vector<Record>& records) {
  std::uint32_t plan = 0;
  std::memcpy(&plan, bytes.data() + bytes.size() - 4, 4);
  const Record& r = records[plan % records.size()];
  std::string out = bytes;
  const unsigned op = (plan >> 16) % 5;
  if (op == 0 && r.count > 0) {  // one element short
    const std::uint64_t fewer = r.count - 1;
    std::memcpy(out.data() + r.count_at, &fewer, 8);
    out.erase(r.data_at + fewer * r.width, r.width);
  } else if (r.count > 0) {  // one element set
    const std::size_t i = r.data_at + ((plan >> 8) % 256 % r.count) * r.width;
    const double values[] = {1e300, -1.0, 0.0, std::numeric_limits<double>::quiet_NaN()};
    if (r.width == 8) {
      const double d = values[op - 1];
      const std::int64_t l = op == 1 ? std::int64_t{1} << 62 : op == 2 ? -1 : 0;
      if (plan & 0x80000000u)
        std::memcpy(out.data() + i, &d, 8);
      else
        std::memcpy(out.data() + i, &l, 8);
    } else if (r.width == 4) {
      const std::uint32_t u = op == 1 ? 0xfffffff0u : op == 2 ? 0xffffffffu : 0u;
      std::memcpy(out.data() + i, &u, 4);
    } else {
      out[i] = static_cast<char>(op == 1 ? 0xff : 0);
    }
  }
  const std::uint64_t length = out.size() - kHeaderSize;
  const std::uint64_t checksum =
      sim::checkpoint_checksum(std::string_view(out).substr(kHeaderSize));
  std::memcpy(out.data() + 12, &length, 8);
  std::memcpy(out.data() + 20, &checksum, 8);
  return out;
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
    std::vector<Record> records;
    if (records_of(fixed, records)) read(crafted(fixed, records));
  }
  return 0;
}
