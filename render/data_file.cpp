#include "render/data_file.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace render {

std::string read_data_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw std::invalid_argument(file.string() + ": cannot be read");
  return text.str();
}

toml::table parse_data_toml(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, std::string_view(source));
  } catch (const toml::parse_error& e) {
    refuse_data(source, "line " + std::to_string(e.source().begin.line),
                std::string(e.description()));
  }
}

void refuse_data(const std::string& source, const std::string& key, const std::string& what) {
  throw std::invalid_argument(source + ": " + key + ": " + what);
}

}  // namespace render
