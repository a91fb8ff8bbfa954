// Text for case files and their messages: numbers that read back exactly (format_double) or are
// rounded for people (format_sig, format_mm), TOML values as typed, and "did you mean" hints.
// Internal to sim/case*.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <string_view>
#include <vector>

namespace sim::casefile {

// Shortest text that reads back as the same double and is a TOML float: 0.9, 2e-4, 800.0.
std::string format_double(double value);
// Rounded to `digits` significant digits for people: 4.6e-4, 0.372, 5915, 9.048e-5.
std::string format_sig(double value, int digits);
// A length in m as millimetres for people: 3.0 mm, 10.0 mm, 0.75 mm.
std::string format_mm(double metres);
// The largest number with two significant digits that does not exceed value (a safe suggestion).
double floor_two_digits(double value);
// The smallest number with two significant digits that is not below value.
double ceil_two_digits(double value);

// A TOML basic string with its quotes and escapes.
std::string quote(std::string_view text);
// A TOML value as a person would type it, for "(got ...)"; long values are cut with "...".
std::string format_node(const toml::node& node);

std::string join(const std::vector<std::string>& lines);
std::string_view trim(std::string_view text);

// The candidate within a small edit distance of word, if any ("" otherwise).
std::string_view closest(std::string_view word, const std::vector<std::string_view>& candidates);
// "; did you mean 'x'?" for the closest candidate, else " (known: a, b, ...)".
std::string hint(std::string_view word, const std::vector<std::string_view>& candidates);

}  // namespace sim::casefile
