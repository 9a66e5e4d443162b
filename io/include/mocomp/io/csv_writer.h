#ifndef MOCOMP_IO_CSV_WRITER_H_
#define MOCOMP_IO_CSV_WRITER_H_

#include <string>
#include <vector>

#include "mocomp/io/text_writer.h"
#include "mocomp/sim/task_space_experiment.h"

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

// One task-space run as CSV: time, desired and true marker positions (m), position error (mm),
// orientation error (deg, rotation vector), the correction in use (mm, deg) and the observer's
// hold flag.
void WriteTaskSpaceRunCsv(const std::string& path, const sim::TaskSpaceRun& run);

}  // namespace mocomp::io

#endif  // MOCOMP_IO_CSV_WRITER_H_
