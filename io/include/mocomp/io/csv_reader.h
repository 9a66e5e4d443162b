#ifndef MOCOMP_IO_CSV_READER_H_
#define MOCOMP_IO_CSV_READER_H_

// Fast CSV reading with "FILE:LINE: problem" errors, for the readers of mocomp::io and of the
// formats beside the modules (calib/io).

#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <fast_float/fast_float.h>

#include "mocomp/core/check.h"

namespace mocomp::io {

// Whether a path is a file or a folder; false (never an exception) for a path the system refuses
// (too long, not allowed), which the caller then reports as missing.
inline bool IsFile(const std::string& path) {
  std::error_code ignored;
  return std::filesystem::is_regular_file(path, ignored);
}
inline bool IsFolder(const std::string& path) {
  std::error_code ignored;
  return std::filesystem::is_directory(path, ignored);
}

inline std::string ReadWholeFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  MOCOMP_THROW_UNLESS(f.is_open(), path << ": cannot open (missing?)");
  f.seekg(0, std::ios::end);
  const std::streamoff size = f.tellg();  // -1 for a folder, which opens but cannot be read
  MOCOMP_THROW_UNLESS(size >= 0 && IsFile(path), path << ": not a file that can be read");
  std::string text(static_cast<size_t>(size), '\0');
  f.seekg(0, std::ios::beg);
  f.read(text.data(), static_cast<std::streamsize>(text.size()));
  MOCOMP_THROW_UNLESS(f.good(), path << ": reading failed");
  return text;
}

// Calls line_fn(fields, line_number) for every line of a CSV file, split at commas (empty
// lines after the first are skipped). The whole file is read at once and split in place: an
// hour of 500 Hz IMU data is 1.8 M rows.
template <typename LineFn>
void ForEachCsvLine(const std::string& path, LineFn line_fn) {
  const std::string text = ReadWholeFile(path);
  MOCOMP_THROW_UNLESS(!text.empty(), path << ": empty file (a header line is needed)");
  std::vector<std::string_view> fields;
  size_t pos = 0;
  int n = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++n;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() && n > 1) continue;
    fields.clear();
    size_t start = 0;
    while (true) {
      const size_t comma = line.find(',', start);
      fields.push_back(line.substr(
          start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    line_fn(fields, n);
  }
}

// Reads a CSV file with the given header line; calls row(fields, line) for every data row.
template <typename RowFn>
void ReadCsv(const std::string& path, const std::vector<std::string>& header, RowFn row) {
  ForEachCsvLine(path, [&](const std::vector<std::string_view>& fields, int n) {
    if (n == 1) {
      bool same = fields.size() == header.size();
      for (size_t k = 0; same && k < header.size(); ++k) {
        std::string_view h = fields[k];
        while (!h.empty() && (h.front() == ' ' || h.front() == '#')) h.remove_prefix(1);
        same = h == header[k];
      }
      MOCOMP_THROW_UNLESS(
          same, path << ":1: header must be " << [&] {
            std::string s;
            for (const auto& h : header) s += (s.empty() ? "" : ",") + h;
            return s;
          }());
      return;
    }
    MOCOMP_THROW_UNLESS(fields.size() == header.size(), path << ":" << n << ": " << header.size()
                                                             << " columns expected, "
                                                             << fields.size() << " found");
    row(fields, n);
  });
}

inline double ParseCsvNumber(std::string_view s, const std::string& path, int line,
                             const char* column) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  double v = 0.0;
  const auto [end, ec] = fast_float::from_chars(s.data(), s.data() + s.size(), v);
  // "nan" parses and is passed on; anything else must be a whole number field.
  MOCOMP_THROW_UNLESS(!s.empty() && ec == std::errc() && end == s.data() + s.size(),
                      path << ":" << line << ": " << column << ": '" << s << "' is not a number");
  return v;
}

// An index or an id: an integer in [0, 2^31).
inline int ParseCsvIndex(std::string_view s, const std::string& path, int line,
                         const char* column) {
  const double v = ParseCsvNumber(s, path, line, column);
  MOCOMP_THROW_UNLESS(
      v >= 0.0 && v < 2147483648.0 && v == std::floor(v),
      path << ":" << line << ": " << column << ": '" << s << "' is not an index (an integer >= 0)");
  return static_cast<int>(v);
}

inline int64_t ParseNs(std::string_view s, const std::string& path, int line) {
  int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  MOCOMP_THROW_UNLESS(
      !s.empty() && ec == std::errc() && end == s.data() + s.size(),
      path << ":" << line << ": t_ns: '" << s << "' is not an integer of nanoseconds");
  return v;
}

}  // namespace mocomp::io

#endif  // MOCOMP_IO_CSV_READER_H_
