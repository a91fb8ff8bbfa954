// The data files FluidBed reads at start (assets/palettes/palettes.toml, assets/ui/layout.toml):
// read whole, parsed as TOML, every problem an std::invalid_argument that names the file and the
// key or line.
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <string_view>

namespace render {

// The text of `file`; throws "FILE: cannot be read".
std::string read_data_file(const std::filesystem::path& file);

// `text` parsed; throws "SOURCE: line N: what the parser says".
toml::table parse_data_toml(std::string_view text, const std::string& source);

// Throws "SOURCE: KEY: WHAT".
[[noreturn]] void refuse_data(const std::string& source, const std::string& key,
                              const std::string& what);

}  // namespace render
