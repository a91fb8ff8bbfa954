#include "app/palette_file.h"

#include "render/palette.h"

#include "app/data_paths.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace app {

void use_palette_file() {
  const std::filesystem::path file = find_data("assets/palettes/palettes.toml");
  if (file.empty()) return;
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw std::invalid_argument(file.string() + ": cannot be read");
  render::use_palette(render::parse_palette(text.str(), file.string()));
}

}  // namespace app
