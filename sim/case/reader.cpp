// Reading a parsed case file (see reader.h).
#include "sim/case/reader.h"

#include <algorithm>
#include <cmath>

namespace sim::casefile {

// --- Overrides ---

void apply_overrides(toml::table& root, const std::vector<std::string>& overrides,
                     const std::function<std::string_view(std::string_view)>& alternative_of,
                     std::vector<std::string>& problems) {
  for (const auto& text : overrides) {
    const auto equals = text.find('=');
    const std::string_view key = trim(std::string_view(text).substr(0, equals));
    if (equals == std::string::npos || key.empty()) {
      problems.push_back("override " + quote(text) +
                         ": expected key.path=value, e.g. contact.stiffness=1000");
      continue;
    }
    std::vector<std::string_view> path;
    bool empty_part = false;
    for (std::size_t begin = 0;;) {
      const auto dot = key.find('.', begin);
      const auto part =
          trim(key.substr(begin, dot == std::string_view::npos ? key.npos : dot - begin));
      empty_part = empty_part || part.empty();
      path.push_back(part);
      if (dot == std::string_view::npos) break;
      begin = dot + 1;
    }
    if (empty_part) {
      problems.push_back("override " + quote(text) +
                         ": the key has an empty part; expected section.key=value, e.g. "
                         "contact.stiffness=1000");
      continue;
    }

    const std::string value_text(trim(std::string_view(text).substr(equals + 1)));
    toml::table holder;
    try {
      toml::table parsed = toml::parse("v = " + value_text, std::string_view("<override>"));
      if (parsed.size() == 1 && parsed.contains("v")) holder = std::move(parsed);
    } catch (const toml::parse_error&) {
    }
    if (holder.empty()) holder.insert("v", value_text);
    if (holder.get("v")->is_table()) {
      problems.push_back("override " + quote(text) + ": a whole table would replace every key of " +
                         std::string(key) +
                         " (the others back to their defaults); set its keys one by one, e.g. " +
                         std::string(key) + ".KEY=VALUE");
      continue;
    }

    toml::table* table = &root;
    bool blocked = false;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      toml::node* node = table->get(path[i]);
      if (node == nullptr) {
        table->insert(path[i], toml::table{});
        node = table->get(path[i]);
      }
      if (!node->is_table()) {
        std::string prefix(path[0]);
        for (std::size_t j = 1; j <= i; ++j) prefix += "." + std::string(path[j]);
        problems.push_back("override " + quote(text) + ": " + prefix +
                           " is a value, not a section; expected section.key=value");
        blocked = true;
        break;
      }
      table = node->as_table();
    }
    if (blocked) continue;
    holder.get("v")->visit([&](const auto& value) { table->insert_or_assign(path.back(), value); });
    // Keys that are alternatives of each other: overriding one replaces the other from the file
    // (a sweep may put a schedule on a case that gives a constant velocity).
    if (path.size() == 2) {
      const std::string_view other =
          alternative_of(std::string(path[0]) + "." + std::string(path[1]));
      if (!other.empty()) table->erase(other);
    }
  }
}

std::optional<double> number_of(const toml::node& node) {
  double value = 0;
  if (const auto* integer = node.as_integer()) {
    value = static_cast<double>(integer->get());
  } else if (const auto* floating = node.as_floating_point()) {
    value = floating->get();
  } else {
    return std::nullopt;
  }
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

// --- CaseReader ---

void CaseReader::problem(std::string_view path, std::string_view message, std::string_view got) {
  problems.push_back(std::string(path) + ": " + std::string(message) + " (got " + std::string(got) +
                     ")");
  bad_.insert(std::string(path));
}

void CaseReader::problem(std::string_view path, std::string_view message) {
  problems.push_back(std::string(path) + ": " + std::string(message));
  bad_.insert(std::string(path));
}

bool CaseReader::good(std::initializer_list<std::string_view> paths) const {
  return std::none_of(paths.begin(), paths.end(), [this](std::string_view p) { return bad(p); });
}

std::string CaseReader::written(std::string_view path) const {
  const auto found = written_.find(std::string(path));
  return found != written_.end() ? found->second : std::string();
}

std::string CaseReader::got(std::string_view path, double value) const {
  const auto found = written_.find(std::string(path));
  return found != written_.end() ? found->second : format_double(value);
}

void CaseReader::check_names(
    const std::vector<std::pair<std::string_view, std::vector<std::string_view>>>& known_sections) {
  std::vector<std::string_view> section_names;
  for (const auto& section : known_sections) section_names.push_back(section.first);
  for (const auto& [section_key, section_node] : root_) {
    const std::string_view section = section_key.str();
    const auto known =
        std::find_if(known_sections.begin(), known_sections.end(),
                     [&](const auto& candidate) { return candidate.first == section; });
    if (known == known_sections.end()) {
      problem(section, "unknown section" + hint(section, section_names));
      continue;
    }
    if (!section_node.is_table()) {
      problem(section, "must be a table, written [" + std::string(section) + "]",
              format_node(section_node));
      continue;
    }
    const std::vector<std::string_view>& keys = known->second;
    for (const auto& [key, value] : *section_node.as_table()) {
      if (std::find(keys.begin(), keys.end(), key.str()) == keys.end()) {
        problem(std::string(section) + "." + std::string(key.str()),
                "unknown key" + hint(key.str(), keys));
      }
    }
  }
}

const toml::node* CaseReader::find(std::string_view path) {
  const auto dot = path.find('.');
  const toml::node* section_node = root_.get(path.substr(0, dot));
  if (section_node == nullptr || !section_node->is_table()) return nullptr;
  const toml::node* node = section_node->as_table()->get(path.substr(dot + 1));
  if (node != nullptr) written_.emplace(std::string(path), format_node(*node));
  return node;
}

std::optional<double> CaseReader::number(std::string_view path) {
  const toml::node* node = find(path);
  if (node == nullptr) return std::nullopt;
  if (!node->is_integer() && !node->is_floating_point()) {
    problem(path, "must be a number", format_node(*node));
    return std::nullopt;
  }
  const std::optional<double> value = number_of(*node);
  if (!value) problem(path, "must be a finite number", format_node(*node));
  return value;
}

std::optional<std::int64_t> CaseReader::integer(std::string_view path) {
  const toml::node* node = find(path);
  if (node == nullptr) return std::nullopt;
  if (const auto* value = node->as_integer()) return value->get();
  problem(path, "must be an integer", format_node(*node));
  return std::nullopt;
}

std::optional<bool> CaseReader::boolean(std::string_view path) {
  const toml::node* node = find(path);
  if (node == nullptr) return std::nullopt;
  if (const auto* flag = node->as_boolean()) return flag->get();
  problem(path, "must be true or false", format_node(*node));
  return std::nullopt;
}

std::optional<std::size_t> CaseReader::choice(std::string_view path,
                                              const std::vector<std::string_view>& names) {
  const toml::node* node = find(path);
  if (node == nullptr) return std::nullopt;
  const auto* text = node->as_string();
  if (text != nullptr) {
    const auto found = std::find(names.begin(), names.end(), text->get());
    if (found != names.end()) return static_cast<std::size_t>(found - names.begin());
  }
  std::string message = "must be one of ";
  for (std::size_t i = 0; i < names.size(); ++i) message += (i ? ", " : "") + quote(names[i]);
  problem(path, message, format_node(*node));
  if (text != nullptr) {
    const std::string_view best = closest(text->get(), names);
    if (!best.empty()) problems.back() += "; did you mean '" + std::string(best) + "'?";
  }
  return std::nullopt;
}

}  // namespace sim::casefile
