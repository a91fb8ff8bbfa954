#include "app/run/palette_file.h"

#include "render/data_file.h"
#include "render/palette.h"

#include "app/run/data_paths.h"

namespace app {

void use_palette_file() {
  const std::filesystem::path file = find_data("assets/palettes/palettes.toml");
  if (file.empty()) return;
  render::use_palette(render::parse_palette(render::read_data_file(file), file.string()));
}

}  // namespace app
