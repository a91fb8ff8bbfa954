// A case refused: the text (and --set overrides), the substrings its problems must hold, and the
// check that they do (test_case_refusals.cpp, test_output_refusals.cpp).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

#include "tests/sim/case_test_support.h"

namespace case_test {

struct BadCase {
  const char* name;
  std::string text;
  std::vector<std::string> overrides;
  std::vector<std::string> expected;  // substrings, each in some problem
  int problem_count = -1;             // checked when >= 0 (catches cascades)
};

inline void PrintTo(const BadCase& bad, std::ostream* out) { *out << bad.name; }

inline void expect_refused(const BadCase& bad) {
  const std::vector<std::string> problems = problems_of(bad.text, bad.overrides);
  std::string all;
  for (const auto& problem : problems) all += "\n  " + problem;
  ASSERT_FALSE(problems.empty()) << bad.name << " loaded without a problem";
  for (const auto& expected : bad.expected) {
    const bool found = std::any_of(problems.begin(), problems.end(), [&](const std::string& p) {
      return p.find(expected) != std::string::npos;
    });
    EXPECT_TRUE(found) << "no problem contains: " << expected << "\nproblems:" << all;
  }
  if (bad.problem_count >= 0) {
    EXPECT_EQ(static_cast<int>(problems.size()), bad.problem_count) << "problems:" << all;
  }
  // Every problem reads "key.path: message" (or names the case file / override).
  for (const auto& problem : problems) EXPECT_NE(problem.find(": "), std::string::npos) << problem;
}

// A refused case's test name: its own.
inline std::string bad_case_name(const testing::TestParamInfo<BadCase>& param_info) {
  return param_info.param.name;
}

std::vector<BadCase> bad_cases();         // test_case_refusals.cpp
std::vector<BadCase> bad_output_cases();  // test_output_refusals.cpp

}  // namespace case_test
