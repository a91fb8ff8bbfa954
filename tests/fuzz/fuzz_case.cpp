// Fuzz target: the case reader, the `--set` override parser and the validator
// (sim::load_case_string). The input is the TOML text, then after each '\0' one override
// ("key=value"). Only a Case or a sim::CaseError may come out; a loaded case must load again from
// sim::to_toml, and that case must be written the same.
#include "sim/case.h"

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t end_of_text = input.find('\0');
  const std::string text = input.substr(0, end_of_text);
  std::vector<std::string> overrides;
  if (end_of_text != std::string::npos) {
    std::size_t start = end_of_text + 1;
    while (overrides.size() < 8) {
      const std::size_t next = input.find('\0', start);
      overrides.push_back(input.substr(start, next == std::string::npos ? next : next - start));
      if (next == std::string::npos) break;
      start = next + 1;
    }
  }

  sim::Case loaded;
  try {
    loaded = sim::load_case_string(text, overrides);
  } catch (const sim::CaseError&) {
    return 0;
  } catch (const std::exception& e) {
    fuzz::unexpected("load_case_string threw something other than CaseError", e.what());
  } catch (...) {
    fuzz::unexpected("load_case_string threw something other than CaseError",
                     "not a std::exception");
  }

  std::string written;
  try {
    written = sim::to_toml(loaded);
    // The resolved case is written in full: reading it back gives the same case, written the same.
    const std::string again = sim::to_toml(sim::load_case_string(written));
    if (again != written) {
      std::fprintf(stderr, "fuzz: to_toml of the reloaded case differs:\n%s\n--- then ---\n%s\n",
                   written.c_str(), again.c_str());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: the loaded case does not load again from to_toml:\n%s\n",
                 written.c_str());
    fuzz::unexpected("round trip", e.what());
  } catch (...) {
    fuzz::unexpected("round trip", "not a std::exception");
  }
  return 0;
}
