// fluidbed model-study CASE --out DIR: the knobs the paper leaves unstated, judged against its
// 0-degree observations (app/studies/model_study.h).
#include "app/studies/model_study.h"

#include "app/cli/command.h"
#include "app/cli/study_options.h"
#include "app/run/data_paths.h"

#include <cstdio>
#include <filesystem>
#include <memory>

namespace app::cli {

namespace {

struct ModelStudyArgs {
  CaseArgs bed;
  ModelStudyOptions options;
  std::filesystem::path out = "out/model_study";
  std::string command;
  bool list = false;
  bool force = false;
};

int run_model_study(ModelStudyArgs& a) {
  if (a.list) {
    for (const ModelSetting& s : model_settings()) {
      std::printf("%-28s %s\n", s.name.c_str(), s.what.c_str());
      for (const std::string& o : s.overrides) std::printf("%-28s   --set %s\n", "", o.c_str());
    }
    return 0;
  }
  const std::optional<sim::Case> setup = load(a.bed);  // its problems and warnings, once
  if (!setup) return 2;
  const StudyFolder folder = open_study_folder(a.out, a.force, false);
  if (folder.exit_code != 0) return folder.exit_code;
  return model_study(a.bed.path, a.bed.overrides, a.options, a.out, a.command);
}

}  // namespace

void add_model_study(CLI::App& cli, Commands& out, const std::string& command_line) {
  const auto a = std::make_shared<ModelStudyArgs>();
  a->command = command_line;
  CLI::App* c = cli.add_subcommand(
      "model-study",
      "The paper's unstated bed (cross-section, walls, top, gas start, packing): each setting "
      "over several pourings against the 0-degree observations");
  add_case(*c, a->bed, false);
  c->add_option("--out", a->out, "Output folder")->capture_default_str();
  c->add_option("--settings", a->options.settings,
                "Settings to run (default all; --list names them)")
      ->delimiter(',');
  c->add_option("--seeds", a->options.seeds, "Pourings per setting")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  c->add_option("--jobs", a->options.jobs, "Units run at once (default: one per core)")
      ->check(CLI::Range(1, 64));
  c->add_option("--angle", a->options.angle_deg, "Inclination, degrees")
      ->check(CLI::Range(0.0, 90.0))
      ->capture_default_str();
  c->add_flag("--quick", a->options.quick, "The quick u_mf sweep and a short bubbling run (CI)");
  c->add_flag("!--no-progress", a->options.progress, "No line per finished unit");
  c->add_flag("--force", a->force,
              "Into a folder holding an earlier study: move it aside into DIR/previous_run_N/");
  c->add_flag("--list", a->list, "Print the settings and their overrides; run nothing");
  out.push_back({c, [a] { return run_model_study(*a); }});
}

}  // namespace app::cli
