#include "app/run/version.h"

#include <ctime>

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

std::string today_utc() {
  const std::time_t now = std::time(nullptr);
  char text[16];
  std::strftime(text, sizeof text, "%Y-%m-%d", std::gmtime(&now));
  return text;
}

}  // namespace app
