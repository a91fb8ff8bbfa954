// The palette as a data file: assets/palettes/palettes.toml below the installed data directory or
// the source tree (app::find_data) replaces the built-in copy for every picture of this process.
#pragma once

namespace app {

// Reads and installs the palette file where one is found (before any thread draws); nothing to
// do where none is. Throws std::invalid_argument naming the file, the key and what is wrong.
void use_palette_file();

}  // namespace app
