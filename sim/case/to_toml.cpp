// The resolved case as TOML text: every key of the table with the value in use and its unit and
// doc as a comment (an optional key left unset, experiment.ladder_bed, left out), loadable by
// load_case_string.
#include "sim/case.h"
#include "sim/case/parameter_table.h"

#include <iomanip>
#include <sstream>

namespace sim {

std::string to_toml(const Case& setup) {
  std::ostringstream out;
  out << "# FluidBed case as resolved by sim::to_toml: every key, the value in use, SI units.\n";
  std::string_view section;
  for (const casefile::Parameter& p : casefile::parameter_table()) {
    if (p.section() != section) {
      section = p.section();
      out << "\n[" << section << "]\n";
    }
    const std::string value = p.write(setup);
    if (value.empty()) {  // an alternative's, or an optional key left unset
      if (!p.alternative.empty())
        out << "# " << p.key() << ": not used, " << p.alternative << " sets it\n";
      continue;
    }
    std::string assignment = std::string(p.key()) + " = " + value;
    if (assignment.size() >= 32) assignment += "  ";  // a long value still gets its gap
    out << std::left << std::setw(32) << assignment << "# " << p.unit << ", " << p.doc << '\n';
  }
  return out.str();
}

}  // namespace sim
