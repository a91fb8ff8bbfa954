#include "app/version.h"

namespace app {

std::string version_line() {
  std::string s = "fluidbed ";
  s.append(version()).append(" (git ").append(git_commit()).append(", ");
  s.append(build_type()).append(")");
  return s;
}

nlohmann::json build_json() {
  return {{"version", std::string(version())},
          {"git_commit", std::string(git_commit())},
          {"build_type", std::string(build_type())}};
}

}  // namespace app
