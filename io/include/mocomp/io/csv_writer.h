#ifndef MOCOMP_IO_CSV_WRITER_H_
#define MOCOMP_IO_CSV_WRITER_H_

#include <string>
#include <vector>

#include "mocomp/io/text_writer.h"

namespace mocomp::io {

// A CSV file with a header line. Throws std::invalid_argument when the file cannot be opened,
// or when a row has the wrong number of values; std::runtime_error when writing fails.
class CsvWriter {
 public:
  CsvWriter(const std::string& path, std::vector<std::string> header);
  ~CsvWriter();

  void Row(const std::vector<double>& values);
  // Flushes and checks that everything reached the file.
  void Close();

 private:
  std::string path_;
  size_t columns_;
  TextWriter out_;
};

}  // namespace mocomp::io

#endif  // MOCOMP_IO_CSV_WRITER_H_
