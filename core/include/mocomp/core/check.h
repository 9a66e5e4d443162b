#ifndef MOCOMP_CORE_CHECK_H_
#define MOCOMP_CORE_CHECK_H_

#include <sstream>
#include <stdexcept>
#include <string>

// Checks of user input (files, options, Python arguments). They throw std::invalid_argument,
// which Python sees as ValueError. Real-time step functions never use them: they return a
// status instead.
#define MOCOMP_THROW_UNLESS(cond, message)                   \
  do {                                                       \
    if (!(cond)) {                                           \
      std::ostringstream mocomp_msg_stream_;                 \
      mocomp_msg_stream_ << message; /* NOLINT */            \
      throw std::invalid_argument(mocomp_msg_stream_.str()); \
    }                                                        \
  } while (false)

namespace mocomp {

// Validates an options struct that has `bool IsValid(std::string* why) const` and throws
// std::invalid_argument naming the struct and the reason when it is not valid.
template <typename Options>
void ThrowUnlessValid(const Options& options, const char* name) {
  std::string why;
  MOCOMP_THROW_UNLESS(options.IsValid(&why), name << ": " << why);
}

// For an options struct that holds others: true when `inner` is valid, else false with *why set
// to "name: <its reason>", so that a message names the path to the bad field ("ots: rate_hz must
// be positive") as a config's sections do.
template <typename Options>
bool NestedIsValid(const Options& inner, const char* name, std::string* why) {
  std::string inner_why;
  if (inner.IsValid(&inner_why)) return true;
  if (why) *why = std::string(name) + ": " + inner_why;
  return false;
}

}  // namespace mocomp

#endif  // MOCOMP_CORE_CHECK_H_
