// Reading and writing inlet.jets (see jets.h).
#include "sim/case/jets.h"

#include "sim/case/format.h"
#include "sim/parameters.h"

#include <optional>

namespace sim::casefile {
namespace {

struct JetField {
  const char* name;
  double InletJet::*field;
  Range range;
  bool required;
  const char* unit;
};

// center and width against the column are checked in validate.cpp (they need column.width).
const JetField kJetFields[] = {
    {"center", &InletJet::center, Range{0, kUnbounded}, true, "m"},
    {"width", &InletJet::width, Range{0, kUnbounded, true}, true, "m"},
    {"velocity", &InletJet::velocity, kInletVelocityRange, true, "m/s"},
    {"start", &InletJet::start, Range{0, kUnbounded}, false, "s"},
    {"duration", &InletJet::duration, Range{0, kUnbounded}, false, "s"},
    {"x_center", &InletJet::x_center, Range{0, kUnbounded}, false, "m"},
    {"x_width", &InletJet::x_width, Range{0, kUnbounded}, false, "m"},
};

constexpr const char* kJetExample =
    "[{ center = 0.075, width = 0.01, velocity = 10.0 }] (m, m, m/s; optional start and duration "
    "in s)";

}  // namespace

void read_jets(CaseReader& in, Case& setup) {
  const std::string path = "inlet.jets";
  const toml::node* node = in.find(path);
  if (node == nullptr) return;
  const auto* array = node->as_array();
  if (array == nullptr) {
    in.problem(path, std::string("must be an array of jets, e.g. ") + kJetExample,
               format_node(*node));
    return;
  }
  std::vector<InletJet> jets;
  bool ok = true;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const std::string entry = path + "[" + std::to_string(i) + "]";
    const auto* table = (*array)[i].as_table();
    if (table == nullptr) {
      in.problems.push_back(entry + ": must be a table such as " + std::string(kJetExample) +
                            " (got " + format_node((*array)[i]) + ")");
      ok = false;
      continue;
    }
    for (const auto& [key, value] : *table) {
      bool known = false;
      for (const JetField& f : kJetFields) known = known || key.str() == f.name;
      if (!known) {
        in.problems.push_back(entry + "." + std::string(key.str()) +
                              ": unknown field; a jet has center, width, velocity, start, "
                              "duration, x_center, x_width");
        ok = false;
      }
    }
    InletJet jet;
    for (const JetField& f : kJetFields) {
      const toml::node* v = table->get(f.name);
      if (v == nullptr) {
        if (f.required) {
          in.problems.push_back(entry + "." + f.name + ": missing (" + f.unit + "); e.g. " +
                                kJetExample);
          ok = false;
        }
        continue;
      }
      const std::optional<double> x = number_of(*v);
      if (!x || !f.range.contains(*x)) {
        in.problems.push_back(entry + "." + f.name + ": must be a number " + f.range.text() + " " +
                              f.unit + " (got " + format_node(*v) + ")");
        ok = false;
        continue;
      }
      jet.*f.field = *x;
    }
    jets.push_back(jet);
  }
  if (ok) {
    setup.inlet.jets = std::move(jets);
  } else {
    in.mark_bad(path);
  }
}

std::string write_jets(const Case& setup) {
  std::string out = "[";
  for (const InletJet& jet : setup.inlet.jets) {
    out += out.size() > 1 ? ", " : "";
    out += "{ ";
    bool first = true;
    for (const JetField& f : kJetFields) {
      const bool depth_field = f.field == &InletJet::x_center || f.field == &InletJet::x_width;
      if (depth_field && jet.x_width <= 0) continue;  // the whole depth: not written
      out += first ? "" : ", ";
      out += f.name;
      out += " = ";
      out += format_double(jet.*f.field);
      first = false;
    }
    out += " }";
  }
  return out + "]";
}

}  // namespace sim::casefile
