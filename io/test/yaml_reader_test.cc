#include "mocomp/io/yaml_reader.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace mocomp::io {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "mocomp_yaml_reader_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string ErrorOf(const std::string& path) {
  try {
    LoadFile(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// yaml-cpp keeps both and finds the first: the second setting would be ignored without a word
// (a scenario's `predictive_cutoff_hz` given twice ran with the first).
TEST(LoadFile, AKeyGivenTwiceIsAnErrorNamingBothLines) {
  const std::string nested = Write("nested.yaml", "a: 1\nb:\n  c: 2\n  c: 3\n");
  EXPECT_EQ(ErrorOf(nested), nested + ":4: key 'c' is given twice (first on line 3)");
  const std::string listed = Write("listed.yaml", "phases:\n  - {x: 1, y: 2}\n  - {x: 1, x: 2}\n");
  EXPECT_EQ(ErrorOf(listed), listed + ":3: key 'x' is given twice (first on line 3)");
  // The same key in two maps is no repetition.
  const std::string fine = Write("fine.yaml", "a: {x: 1}\nb: {x: 2}\n");
  EXPECT_EQ(ErrorOf(fine), "");
  EXPECT_EQ(LoadFile(fine)["b"]["x"].as<int>(), 2);
}

TEST(ParseYaml, ASyntaxErrorNamesTheDocumentAndLine) {
  try {
    ParseYaml("a: 1\nb: [1, 2\n", "text");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("text:", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace mocomp::io
