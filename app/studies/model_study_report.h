// The model study's report (app/studies/model_study.h): results.json, report.md and the dP-U
// figure, one row per setting over its pourings.
#pragma once

#include "app/studies/model_study.h"

#include <filesystem>
#include <string>
#include <vector>

namespace app {

void write_model_study(const sim::Case& bed, const std::vector<ModelSetting>& settings,
                       const std::vector<ModelUnit>& units, const ModelStudyOptions& options,
                       const std::filesystem::path& out_dir, const std::string& command,
                       double wall_seconds, int jobs);

}  // namespace app
