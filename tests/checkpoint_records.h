// A checkpoint file's records as values (tests and the checkpoint fuzz target): parse a file into
// its records, change one, and write the file again with a header whose length and checksum
// match, so that the change reaches the reader's checks behind the checksum (sim/checkpoint.h
// describes the format).
#pragma once

#include "sim/checkpoint.h"

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace checkpoint_records {

inline constexpr std::size_t kHeader = 8 + 4 + 8 + 8;  // magic, version, length, checksum

// One record: name, type tag, element count, raw elements.
struct Record {
  std::string name;
  char tag = 0;
  std::uint64_t count = 0;
  std::string data;
};

inline std::size_t width_of(char tag) {
  return tag == 'd' || tag == 'l' || tag == 'L' ? 8 : tag == 'i' || tag == 'u' ? 4 : 1;
}

// The records after the header, in file order; nothing when they do not parse (a record cut
// short, a file shorter than its header).
inline std::optional<std::vector<Record>> records_of(const std::string& file) {
  if (file.size() < kHeader) return std::nullopt;
  std::vector<Record> out;
  std::size_t at = kHeader;
  while (at < file.size()) {
    Record r;
    std::uint32_t size = 0;
    if (file.size() - at < 4) return std::nullopt;
    std::memcpy(&size, file.data() + at, 4);
    at += 4;
    if (file.size() - at < std::size_t{size} + 9) return std::nullopt;
    r.name = file.substr(at, size);
    at += size;
    r.tag = file[at++];
    std::memcpy(&r.count, file.data() + at, 8);
    at += 8;
    if (r.count > (file.size() - at) / width_of(r.tag)) return std::nullopt;
    r.data = file.substr(at, r.count * width_of(r.tag));
    at += r.data.size();
    out.push_back(std::move(r));
  }
  return out;
}

// The file of these records after `header` (its magic and version: the first 12 bytes used),
// with the length and checksum of the new payload.
inline std::string file_of(const std::string& header, const std::vector<Record>& records) {
  std::string payload;
  for (const Record& r : records) {
    const auto size = static_cast<std::uint32_t>(r.name.size());
    payload.append(reinterpret_cast<const char*>(&size), 4);
    payload += r.name;
    payload.push_back(r.tag);
    payload.append(reinterpret_cast<const char*>(&r.count), 8);
    payload += r.data;
  }
  std::string out = header.substr(0, 12);
  const std::uint64_t length = payload.size(), checksum = sim::checkpoint_checksum(payload);
  out.append(reinterpret_cast<const char*>(&length), 8);
  out.append(reinterpret_cast<const char*>(&checksum), 8);
  return out + payload;
}

// One element fewer.
inline void drop_last(Record& r) {
  r.count -= 1;
  r.data.resize(r.data.size() - width_of(r.tag));
}

// Element i set to `value` (of the record's width).
template <class T>
void set(Record& r, std::size_t i, T value) {
  std::memcpy(r.data.data() + i * sizeof(T), &value, sizeof(T));
}

}  // namespace checkpoint_records
