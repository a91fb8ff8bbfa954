// inlet.jets = [{ center = 0.075, width = 0.01, velocity = 10.0, start = 0.0, duration = 0.0 }]:
// the orifices of the distributor (sim::InletJet), read with each field's range checked and
// written back as TOML. Internal to sim/case*; the key's row is in sim/case/parameters.cpp, the
// rules against the column and the grid in sim/case/validate.cpp.
#pragma once

#include "sim/case.h"
#include "sim/case/reader.h"

#include <string>

namespace sim::casefile {

void read_jets(CaseReader& in, Case& setup);
std::string write_jets(const Case& setup);

}  // namespace sim::casefile
