// The table of case keys (declared in sim/case/parameters.cpp): each key's name, type, unit,
// allowed values, doc line, how it is read (with its range check) and how it is written back.
// Internal to sim/case*; sim/parameters.h is the public view.
#pragma once

#include "sim/case.h"
#include "sim/case/reader.h"

#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sim::casefile {

inline constexpr std::int64_t kMaxGasCells = 2000;  // most gas cells along one direction
inline constexpr double kMaxGasCells3 = 4e6;        // most cells of the 3-D gas (nx ny nz)

struct Parameter {
  std::string path;         // section.key
  std::string type;         // number | integer | boolean | string | the array's shape
  std::string unit;         // SI, "-" for none
  std::string allowed;      // the range or the choices, as in the messages
  std::string doc;          // one line
  std::string alternative;  // the key of this section it replaces when set ("" for none)
  // Reads the key (when given) into the case; a wrong type or a value out of range is a problem
  // and marks the key bad.
  std::function<void(CaseReader&, Case&)> read;
  // The value as TOML text; "" when the key is not written (its alternative is).
  std::function<std::string(const Case&)> write;

  std::string_view section() const { return std::string_view(path).substr(0, path.find('.')); }
  std::string_view key() const { return std::string_view(path).substr(path.find('.') + 1); }
};

// Every key, in case-file order.
const std::vector<Parameter>& parameter_table();

// The sections and their keys, for the unknown-key check.
std::vector<std::pair<std::string_view, std::vector<std::string_view>>> known_sections();

// "schedule" for "inlet.velocity" and the other way round; "" when the key has no alternative.
std::string_view alternative_of(std::string_view path);

// Reads every key of the table.
void read_values(CaseReader& in, Case& setup);

}  // namespace sim::casefile
