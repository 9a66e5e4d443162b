#ifndef MOCOMP_IO_TEXT_WRITER_H_
#define MOCOMP_IO_TEXT_WRITER_H_

#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>

namespace mocomp::io {

// A text file written through a buffer, its numbers formatted by std::to_chars exactly as an
// ostream's defaultfloat / fixed would (printf's %.Ng / %.Nf), several times faster: an hour's
// estimate is 1.8 million rows.
class TextWriter {
 public:
  // Throws std::invalid_argument naming the file when it cannot be opened.
  explicit TextWriter(const std::string& path);
  // Writes what is still buffered (without Close(), a failure goes unreported).
  ~TextWriter();
  TextWriter(const TextWriter&) = delete;
  TextWriter& operator=(const TextWriter&) = delete;

  TextWriter& Text(std::string_view s);
  TextWriter& General(double x, int significant_digits);  // %.Ng
  TextWriter& Fixed(double x, int decimals);              // %.Nf
  TextWriter& Integer(int64_t x);

  // Writes what is buffered; throws std::runtime_error naming the file when writing failed.
  void Close();

 private:
  void Reserve(size_t n);

  std::string path_;
  std::ofstream out_;
  std::string buffer_;
  size_t size_ = 0;  // bytes of buffer_ in use
};

}  // namespace mocomp::io

#endif  // MOCOMP_IO_TEXT_WRITER_H_
