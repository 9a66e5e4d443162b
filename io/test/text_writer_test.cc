#include "mocomp/io/text_writer.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "mocomp_testing.h"

namespace mocomp::io {
namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string TempPath(const char* name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

// The files written before TextWriter came from ostreams: the same text, byte for byte.
TEST(TextWriter, FormatsNumbersAsAnOstreamDoes) {
  const double values[] = {0.0,         -0.0,          1.0,
                           -2.5,        1e-9,          123456789.123456789,
                           M_PI,        -M_E,          1e300,
                           -4.9e-324,   0.1,           1.0 / 3.0,
                           2.5e-5,      9.99999999995, std::numeric_limits<double>::infinity(),
                           std::nan("")};
  const std::string path = TempPath("mocomp_text_writer.txt");
  std::ostringstream expected;
  {
    TextWriter w(path);
    for (const double x : values) {
      for (const int digits : {10, 12}) {
        w.General(x, digits).Text(" ");
        expected << std::defaultfloat << std::setprecision(digits) << x << " ";
      }
      w.Fixed(x < 1e20 ? x : 1.0, 9).Text("\n");
      expected << std::fixed << std::setprecision(9) << (x < 1e20 ? x : 1.0) << "\n";
    }
    w.Integer(-1234567890123).Text("\n");
    expected << -1234567890123 << "\n";
    w.Close();
  }
  EXPECT_EQ(ReadAll(path), expected.str());
}

// Rows beyond its 64 kB buffer reach the file whole and in order, with or without Close().
TEST(TextWriter, WritesMoreThanItsBufferInOrder) {
  const std::string path = TempPath("mocomp_text_writer_long.txt");
  std::string expected;
  {
    TextWriter w(path);
    for (int i = 0; i < 100000; ++i) {
      w.Integer(i).Text(",").General(i * 0.5, 10).Text("\n");
      expected += std::to_string(i) + "," +
                  (i % 2 ? std::to_string(i / 2) + ".5" : std::to_string(i / 2)) + "\n";
    }
  }  // no Close(): the destructor writes the rest
  EXPECT_EQ(ReadAll(path), expected);
}

TEST(TextWriter, AFileThatCannotBeOpenedIsNamed) {
  const std::string path = TempPath("no_such_dir_mocomp/x.csv");
  EXPECT_NE(testing::InvalidArgumentMessage([&] {
              TextWriter w(path);
            }).find(path + ": cannot open for writing"),
            std::string::npos);
}

}  // namespace
}  // namespace mocomp::io
