// Reading a parsed case file: "--set key=value" overrides applied to the TOML table, and typed
// values read out of it with every problem collected ("key.path: message (got value)"). A key
// whose value was refused is remembered as bad, so later rules skip it instead of cascading.
// Internal to sim/case*.
#pragma once

#include "sim/case/format.h"

#include <toml++/toml.h>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sim::casefile {

// Applies "key.path=value" strings to the parsed table. The value is read as a TOML value
// (1000, 2e-4, true, "text"); what does not parse as one is taken as a bare string. Setting a key
// that has an alternative (alternative_of("inlet.velocity") = "schedule") removes the other from
// the file, so an override can replace either spelling.
void apply_overrides(toml::table& root, const std::vector<std::string>& overrides,
                     const std::function<std::string_view(std::string_view)>& alternative_of,
                     std::vector<std::string>& problems);

// A finite number (integer or float), or nothing.
std::optional<double> number_of(const toml::node& node);

class CaseReader {
 public:
  explicit CaseReader(const toml::table& root) : root_(root) {}

  std::vector<std::string> problems;
  std::vector<std::string> warnings;  // settings that run but cost accuracy

  void problem(std::string_view path, std::string_view message, std::string_view got);
  void problem(std::string_view path, std::string_view message);
  // Marks a key as refused without a problem of its own (one of its parts had the problem).
  void mark_bad(std::string_view path) { bad_.insert(std::string(path)); }
  bool bad(std::string_view path) const { return bad_.contains(std::string(path)); }
  // None of the paths was refused.
  bool good(std::initializer_list<std::string_view> paths) const;
  bool given(std::string_view path) const { return written_.contains(std::string(path)); }
  // The value as written in the case (or an override); "" when not given.
  std::string written(std::string_view path) const;
  // The value as written in the case (or an override), else the value in use.
  std::string got(std::string_view path, double value) const;

  // Unknown sections and keys (with a hint), and sections that are not tables.
  void check_names(const std::vector<std::pair<std::string_view, std::vector<std::string_view>>>&
                       known_sections);

  // The node of "section.key", nullptr when absent (and remembers its text for messages).
  const toml::node* find(std::string_view path);
  // Typed reads of "section.key": nothing happens when absent; a wrong type is a problem.
  std::optional<double> number(std::string_view path);
  std::optional<std::int64_t> integer(std::string_view path);
  std::optional<bool> boolean(std::string_view path);
  // One of `names`; a problem lists them and hints at the closest.
  std::optional<std::size_t> choice(std::string_view path,
                                    const std::vector<std::string_view>& names);

 private:
  const toml::table& root_;
  std::set<std::string> bad_;
  std::map<std::string, std::string> written_;
};

}  // namespace sim::casefile
