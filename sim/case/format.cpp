// Text for case files and their messages (see format.h).
#include "sim/case/format.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace sim::casefile {
namespace {

constexpr std::size_t kHintDistance = 3;   // largest edit distance for a "did you mean" hint
constexpr std::size_t kLongestEcho = 120;  // characters of a value quoted back in a message

}  // namespace

// Shortest text that reads back as the same double and is a TOML float: 0.9, 2e-4, 800.0.
std::string format_double(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  std::string text(buffer.data(), result.ptr);
  const auto e = text.find('e');
  if (e == std::string::npos) {
    if (text.find('.') == std::string::npos) text += ".0";
    return text;
  }
  // 1e-04 -> 1e-4, 1e+22 -> 1e22
  std::string exponent = text.substr(e + 1);
  const bool negative = exponent.front() == '-';
  std::size_t first = (exponent.front() == '-' || exponent.front() == '+') ? 1 : 0;
  while (first + 1 < exponent.size() && exponent[first] == '0') ++first;
  return text.substr(0, e) + "e" + (negative ? "-" : "") + exponent.substr(first);
}

// Rounded to `digits` significant digits for people: 4.6e-4, 0.372, 5915, 9.048e-5.
std::string format_sig(double value, int digits) {
  if (!std::isfinite(value)) return format_double(value);
  if (value == 0) return "0";
  const int exponent = static_cast<int>(std::floor(std::log10(std::fabs(value))));
  std::array<char, 64> buffer{};
  const bool scientific = exponent < -3 || exponent >= 6;
  if (scientific) {
    std::snprintf(buffer.data(), buffer.size(), "%.*e", digits - 1, value);
  } else {
    std::snprintf(buffer.data(), buffer.size(), "%.*f", std::max(0, digits - 1 - exponent), value);
  }
  std::string text(buffer.data());
  std::string mantissa = text;
  std::string suffix;
  if (const auto e = text.find('e'); e != std::string::npos) {
    mantissa = text.substr(0, e);
    const int power = std::stoi(text.substr(e + 1));
    suffix = 'e';
    suffix += std::to_string(power);
  }
  if (mantissa.find('.') != std::string::npos) {
    while (mantissa.back() == '0') mantissa.pop_back();
    if (mantissa.back() == '.') mantissa.pop_back();
  }
  return mantissa + suffix;
}

// The largest number with two significant digits that does not exceed value (a safe suggestion).
double floor_two_digits(double value) {
  if (!(value > 0) || !std::isfinite(value)) return value;
  const double unit = std::pow(10.0, std::floor(std::log10(value)) - 1);
  return std::floor(value / unit * (1 + 1e-12)) * unit;
}

// The smallest number with two significant digits that is not below value.
double ceil_two_digits(double value) {
  if (!(value > 0) || !std::isfinite(value)) return value;
  const double unit = std::pow(10.0, std::floor(std::log10(value)) - 1);
  return std::ceil(value / unit * (1 - 1e-12)) * unit;
}

// A length in m as millimetres for people: 3.0 mm, 10.0 mm, 0.75 mm.
std::string format_mm(double metres) {
  const double mm = metres * 1000;
  if (!(std::fabs(mm) >= 1) || !std::isfinite(mm)) return format_sig(mm, 2) + " mm";
  std::array<char, 64> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.1f", mm);
  return std::string(buffer.data()) + " mm";
}

std::string quote(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      std::array<char, 8> escaped{};
      std::snprintf(escaped.data(), escaped.size(), "\\u%04x", static_cast<unsigned>(c));
      out += escaped.data();
    } else {
      out += c;
    }
  }
  return out + "\"";
}

namespace {
std::string format_node_in_full(const toml::node& node) {
  if (const auto* text = node.as_string()) return quote(text->get());
  if (const auto* integer = node.as_integer()) return std::to_string(integer->get());
  if (const auto* number = node.as_floating_point()) return format_double(number->get());
  if (const auto* flag = node.as_boolean()) return flag->get() ? "true" : "false";
  if (node.is_table()) return "a table";
  if (const auto* array = node.as_array()) {
    std::string out = "[";
    for (const auto& element : *array) {
      out += out.size() > 1 ? ", " : "";
      out += format_node_in_full(element);
      if (out.size() > kLongestEcho) break;
    }
    return out + "]";
  }
  std::ostringstream out;
  node.visit([&out](const auto& concrete) { out << concrete; });
  return out.str();
}
}  // namespace

std::string format_node(const toml::node& node) {
  std::string text = format_node_in_full(node);
  if (text.size() <= kLongestEcho) return text;
  text.resize(kLongestEcho);
  return text + "... (cut at " + std::to_string(kLongestEcho) + " characters)";
}

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& line : lines) {
    if (!out.empty()) out += '\n';
    out += line;
  }
  return out;
}

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

namespace {
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> previous(b.size() + 1);
  std::vector<std::size_t> current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitute = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitute});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}
}  // namespace

// The candidate within kHintDistance of word, if any ("" otherwise).
std::string_view closest(std::string_view word, const std::vector<std::string_view>& candidates) {
  std::string_view best;
  std::size_t best_distance = kHintDistance + 1;
  for (const auto candidate : candidates) {
    const std::size_t distance = edit_distance(word, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

// "; did you mean 'x'?" for the closest candidate within kHintDistance, else the list of
// candidates.
std::string hint(std::string_view word, const std::vector<std::string_view>& candidates) {
  const std::string_view best = closest(word, candidates);
  if (!best.empty()) return "; did you mean '" + std::string(best) + "'?";
  std::string known;
  for (const auto candidate : candidates) {
    known += known.empty() ? "" : ", ";
    known += candidate;
  }
  return " (known: " + known + ")";
}

}  // namespace sim::casefile
