// Helpers shared by the fuzz targets: the fuzz input as a file (one per process) and the report
// of an exception the target must not let out.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace fuzz {

// A file under the temp directory named after the target and this process, holding `data`.
inline std::filesystem::path input_file(const char* target, const std::uint8_t* data,
                                        std::size_t size, const char* extension) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      (std::string("fluidbed_fuzz_") + target + "_" + std::to_string(::getpid()) + extension);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", file.c_str());
    std::abort();
  }
  return file;
}

// An exception other than the documented one: a bug. Prints it and aborts (libFuzzer keeps the
// input as a crash).
[[noreturn]] inline void unexpected(const char* what_failed, const char* detail) {
  std::fprintf(stderr, "fuzz: %s: %s\n", what_failed, detail);
  std::abort();
}

}  // namespace fuzz
