#include "mocomp/io/text_writer.h"

#include <charconv>
#include <stdexcept>

#include "mocomp/core/check.h"

namespace mocomp::io {
namespace {

constexpr size_t kFlushBytes = 1 << 16;
constexpr size_t kMaxNumberChars = 400;  // %.17f of 1e308 and then some

}  // namespace

TextWriter::TextWriter(const std::string& path) : path_(path), out_(path) {
  MOCOMP_THROW_UNLESS(out_.is_open(), path << ": cannot open for writing");
  buffer_.resize(kFlushBytes + kMaxNumberChars);
}

TextWriter::~TextWriter() {
  if (out_.is_open()) out_.write(buffer_.data(), static_cast<std::streamsize>(size_));
}

void TextWriter::Reserve(size_t n) {
  if (size_ + n <= buffer_.size()) return;
  out_.write(buffer_.data(), static_cast<std::streamsize>(size_));
  size_ = 0;
  if (n > buffer_.size()) buffer_.resize(n);
}

TextWriter& TextWriter::Text(std::string_view s) {
  Reserve(s.size());
  s.copy(buffer_.data() + size_, s.size());
  size_ += s.size();
  return *this;
}

TextWriter& TextWriter::General(double x, int significant_digits) {
  Reserve(kMaxNumberChars);
  char* begin = buffer_.data() + size_;
  const auto r = std::to_chars(begin, begin + kMaxNumberChars, x, std::chars_format::general,
                               significant_digits);
  size_ += r.ptr - begin;
  return *this;
}

TextWriter& TextWriter::Fixed(double x, int decimals) {
  Reserve(kMaxNumberChars);
  char* begin = buffer_.data() + size_;
  const auto r =
      std::to_chars(begin, begin + kMaxNumberChars, x, std::chars_format::fixed, decimals);
  size_ += r.ptr - begin;
  return *this;
}

TextWriter& TextWriter::Integer(int64_t x) {
  Reserve(24);
  char* begin = buffer_.data() + size_;
  size_ += std::to_chars(begin, begin + 24, x).ptr - begin;
  return *this;
}

void TextWriter::Close() {
  out_.write(buffer_.data(), static_cast<std::streamsize>(size_));
  size_ = 0;
  out_.flush();
  if (!out_) throw std::runtime_error(path_ + ": writing failed");
  out_.close();
}

}  // namespace mocomp::io
