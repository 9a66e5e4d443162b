#include "mocomp/io/csv_writer.h"

#include "mocomp/core/check.h"

namespace mocomp::io {

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> header)
    : path_(path), columns_(header.size()), out_(path) {
  for (size_t i = 0; i < header.size(); ++i) out_.Text(i ? "," : "").Text(header[i]);
  out_.Text("\n");
}

CsvWriter::~CsvWriter() = default;

void CsvWriter::Row(const std::vector<double>& values) {
  MOCOMP_THROW_UNLESS(values.size() == columns_, path_ << ": " << columns_ << " values expected, "
                                                       << values.size() << " given");
  for (size_t i = 0; i < values.size(); ++i) out_.Text(i ? "," : "").General(values[i], 10);
  out_.Text("\n");
}

void CsvWriter::Close() { out_.Close(); }

}  // namespace mocomp::io
