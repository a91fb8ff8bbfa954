// The experiments' results to and from nlohmann::json, every member (not the report's selection):
// what a unit run on another MPI rank sends back (app/cluster/units.h). A result read back equals
// the one written, bit for bit.
#pragma once

#include "app/studies/experiments.h"

#include <nlohmann/json.hpp>

#include <memory>

namespace sim {
void to_json(nlohmann::json& j, const UmfFit& v);
void from_json(const nlohmann::json& j, UmfFit& v);
void to_json(nlohmann::json& j, const PressureLevel& v);
void from_json(const nlohmann::json& j, PressureLevel& v);
void to_json(nlohmann::json& j, const WallSideVoidage& v);
void from_json(const nlohmann::json& j, WallSideVoidage& v);
void to_json(nlohmann::json& j, const BinStats& v);
void from_json(const nlohmann::json& j, BinStats& v);
void to_json(nlohmann::json& j, const ProfileBin& v);
void from_json(const nlohmann::json& j, ProfileBin& v);
void to_json(nlohmann::json& j, const FieldCell& v);
void from_json(const nlohmann::json& j, FieldCell& v);
void to_json(nlohmann::json& j, const Snapshot& v);
void from_json(const nlohmann::json& j, Snapshot& v);
void to_json(nlohmann::json& j, const std::shared_ptr<const Snapshot>& v);
void from_json(const nlohmann::json& j, std::shared_ptr<const Snapshot>& v);
}  // namespace sim

namespace app {
void to_json(nlohmann::json& j, const UmfLevel& v);
void from_json(const nlohmann::json& j, UmfLevel& v);
void to_json(nlohmann::json& j, const UmfAngle& v);
void from_json(const nlohmann::json& j, UmfAngle& v);
void to_json(nlohmann::json& j, const MixingSeries& v);
void from_json(const nlohmann::json& j, MixingSeries& v);
void to_json(nlohmann::json& j, const FluidizedAngle& v);
void from_json(const nlohmann::json& j, FluidizedAngle& v);
}  // namespace app
