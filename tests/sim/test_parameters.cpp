// The parameter table: every key declared once drives reading, writing and docs/case_files.md's
// table.
#include "sim/case.h"
#include "sim/parameters.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// The problems of loading `text`, empty when it loads.
std::vector<std::string> problems_of(const std::string& text) {
  try {
    sim::load_case_string(text);
  } catch (const sim::CaseError& error) {
    return error.problems();
  }
  return {};
}

// "[section]\nkey = value\n" for "section.key".
std::string one_key(const std::string& path, const std::string& value) {
  const auto dot = path.find('.');
  std::string text(1, '[');
  text += path.substr(0, dot);
  text += "]\n";
  text += path.substr(dot + 1);
  text += " = ";
  text += value;
  return text + "\n";
}

TEST(CaseParameters, ReadmeTableMatchesTheParameterTable) {
  // The case-file reference's table (docs/case_files.md) is `fluidbed check --keys`; a key added
  // to the table (or a doc line changed) without regenerating the page fails here.
  const std::string readme =
      read_text(std::filesystem::path(FLUIDBED_SOURCE_DIR) / "docs" / "case_files.md");
  const std::string table = sim::parameter_table_markdown();
  EXPECT_NE(readme.find(table), std::string::npos)
      << "docs/case_files.md's table is out of date; replace it by the output of "
         "`fluidbed check --keys`:\n"
      << table;
}

TEST(CaseParameters, KeysAreUniqueAndEachHasTypeUnitAndDoc) {
  std::set<std::string> seen;
  for (const sim::ParameterInfo& p : sim::parameter_list()) {
    EXPECT_TRUE(seen.insert(p.key).second) << p.key << " declared twice";
    EXPECT_NE(p.key.find('.'), std::string::npos) << p.key;
    EXPECT_FALSE(p.type.empty()) << p.key;
    EXPECT_FALSE(p.unit.empty()) << p.key;
    EXPECT_FALSE(p.allowed.empty()) << p.key;
    EXPECT_FALSE(p.doc.empty()) << p.key;
  }
  EXPECT_GE(seen.size(), 55u);
}

TEST(CaseParameters, EveryDefaultIsAllowedAndIsWrittenBack) {
  // Each key alone at its default loads (the default lies in its own range), and the resolved
  // TOML of the defaults names every key but the one optional path left out when unset.
  const std::string written = sim::to_toml(sim::load_case_string(""));
  for (const sim::ParameterInfo& p : sim::parameter_list()) {
    if (p.default_value == "-") continue;  // written as its alternative
    const std::vector<std::string> problems = problems_of(one_key(p.key, p.default_value));
    EXPECT_TRUE(problems.empty()) << p.key << " = " << p.default_value << ": " << problems.front();
    const std::string key = p.key.substr(p.key.find('.') + 1);
    if (p.key == "experiment.ladder_bed") {  // optional: left out unset (CaseToToml.LadderBed...)
      EXPECT_EQ(written.find(key), std::string::npos) << p.key << " written unset";
      continue;
    }
    EXPECT_NE(written.find("\n" + key + " = "), std::string::npos) << p.key << " not written";
  }
}

TEST(CaseParameters, EveryKeyRefusesAValueOfTheWrongKind) {
  // A table where a value belongs is refused for every key, with the key named: no key is read
  // without a type check.
  for (const sim::ParameterInfo& p : sim::parameter_list()) {
    const std::vector<std::string> problems = problems_of(one_key(p.key, "{ a = 1 }"));
    ASSERT_FALSE(problems.empty()) << p.key << " accepted a table";
    EXPECT_EQ(problems.front().rfind(p.key, 0), 0u) << problems.front();
  }
}

TEST(CaseParameters, NumberKeysRefuseAStringNamingTheKey) {
  for (const sim::ParameterInfo& p : sim::parameter_list()) {
    if (p.type != "number" && p.type != "integer") continue;
    const std::vector<std::string> problems = problems_of(one_key(p.key, "\"ten\""));
    ASSERT_EQ(problems.size(), 1u) << p.key;
    EXPECT_NE(problems[0].find(p.key + ": must be a"), std::string::npos) << problems[0];
  }
}

TEST(CaseParameters, TheAngleRangeIsTheCaseFilesRange) {
  // One range for the inclination: the case accepts its ends and refuses beyond them.
  EXPECT_TRUE(problems_of(one_key("column.angle_deg", "90")).empty());
  EXPECT_TRUE(problems_of(one_key("column.angle_deg", "0")).empty());
  EXPECT_FALSE(problems_of(one_key("column.angle_deg", "90.5")).empty());
  EXPECT_EQ(sim::kAngleRange.lo, 0.0);
  EXPECT_EQ(sim::kAngleRange.hi, 90.0);
  EXPECT_EQ(sim::kAngleRange.clamp(120), 90.0);
  EXPECT_EQ(sim::kInletVelocityRange.clamp(-1), 0.0);
  EXPECT_EQ(sim::kAngleRange.text(), "in [0, 90]");
  EXPECT_EQ((sim::Range{0, sim::kUnbounded, true}).text(), "> 0");
}

}  // namespace
