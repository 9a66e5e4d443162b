// The libFuzzer entry point of one target, chosen by MOCOMP_FUZZ_TARGET (test/CMakeLists.txt
// builds one executable per target from this file).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_targets.h"

#ifndef MOCOMP_FUZZ_TARGET
#error "MOCOMP_FUZZ_TARGET names the target, e.g. session_imu"
#endif
#define MOCOMP_FUZZ_CALL_(name) mocomp::fuzz::Fuzz_##name
#define MOCOMP_FUZZ_CALL(name) MOCOMP_FUZZ_CALL_(name)

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  MOCOMP_FUZZ_CALL(MOCOMP_FUZZ_TARGET)(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
