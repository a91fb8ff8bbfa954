// Where FluidBed finds its data (cases/, assets/) wherever it is started from: a path as given,
// else below the installed data directory (PREFIX/share/fluidbed beside PREFIX/bin/fluidbed), else
// below the source tree the binary was built from.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace app {

// The folders searched, in order, for a relative data path that does not exist as given.
std::vector<std::filesystem::path> data_dirs();

// A case given as a file or as a folder holding case.toml ("cases/default"), found as given or
// below data_dirs(). Returns the path unchanged when nothing matches (the loader then names it).
std::string resolve_case_path(const std::string& path);

// A data file or folder (e.g. "assets/fonts/DejaVuSans.ttf"): as given, else below data_dirs();
// empty when none exists.
std::filesystem::path find_data(const std::filesystem::path& relative);

// The typeface of FluidBed's text (frames, charts, the UI): `configured` where given (the UI
// layout's font.file), else assets/fonts/ui.ttf below data_dirs(), else Debian's DejaVu Sans
// (fonts-dejavu-core); empty when none exists (VTK's Arial and ImGui's own font then).
std::filesystem::path text_font(const std::string& configured = "");

}  // namespace app
