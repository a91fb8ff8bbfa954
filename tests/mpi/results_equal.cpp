// results_equal A.json B.json: exit 0 when two results.json hold the same numbers, member for
// member, leaving out what a run's circumstances change (wall times and costs, the build, the
// command line, the number of jobs or MPI ranks); else each difference on stderr and exit 1.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <string>

namespace {

bool circumstance(const std::string& key) {
  for (const char* s : {"wall", "fluidbed", "command", "jobs", "mpi_ranks", "cost"})
    if (key.find(s) != std::string::npos) return true;
  return false;
}

int differences(const nlohmann::json& a, const nlohmann::json& b, const std::string& at) {
  if (a.type() != b.type() && !(a.is_number() && b.is_number())) {
    std::fprintf(stderr, "%s: %s against %s\n", at.c_str(), a.dump().c_str(), b.dump().c_str());
    return 1;
  }
  int n = 0;
  if (a.is_object()) {
    for (const auto& [key, value] : a.items())
      if (!circumstance(key)) {
        if (!b.contains(key)) {
          std::fprintf(stderr, "%s/%s: only in the first\n", at.c_str(), key.c_str());
          ++n;
        } else {
          n += differences(value, b.at(key), at + "/" + key);
        }
      }
    for (const auto& [key, value] : b.items())
      if (!circumstance(key) && !a.contains(key)) {
        std::fprintf(stderr, "%s/%s: only in the second\n", at.c_str(), key.c_str());
        ++n;
      }
  } else if (a.is_array()) {
    if (a.size() != b.size()) {
      std::fprintf(stderr, "%s: %zu against %zu entries\n", at.c_str(), a.size(), b.size());
      return 1;
    }
    for (std::size_t i = 0; i < a.size(); ++i)
      n += differences(a[i], b[i], at + "[" + std::to_string(i) + "]");
  } else if (a != b) {
    std::fprintf(stderr, "%s: %s against %s\n", at.c_str(), a.dump().c_str(), b.dump().c_str());
    ++n;
  }
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: results_equal A.json B.json\n");
    return 2;
  }
  nlohmann::json j[2];
  for (int i = 0; i < 2; ++i) {
    std::ifstream in(argv[1 + i]);
    if (!in) {
      std::fprintf(stderr, "results_equal: cannot read %s\n", argv[1 + i]);
      return 2;
    }
    j[i] = nlohmann::json::parse(in);
  }
  const int n = differences(j[0], j[1], "");
  std::printf("%d difference(s) between %s and %s\n", n, argv[1], argv[2]);
  return n == 0 ? 0 : 1;
}
