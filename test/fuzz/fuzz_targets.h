#ifndef MOCOMP_TEST_FUZZ_FUZZ_TARGETS_H_
#define MOCOMP_TEST_FUZZ_FUZZ_TARGETS_H_

#include <string>

namespace mocomp::fuzz {

// One function per reader of a file format: it writes `bytes` as the file under test (the
// other files of a folder format are fixed and valid) and reads it. A reader may refuse the
// input only with std::invalid_argument (a message that names the file and line); any other
// exception, a crash, a hang or a sanitizer report is a bug that the fuzzer reports.
#define MOCOMP_FUZZ_TARGETS(X)                                                                 \
  X(session_config)                                                                            \
  X(session_imu) X(session_ots) X(tum) X(euroc_imu) X(euroc_vicon) X(diodem_omc) X(diodem_imu) \
      X(calibration_config) X(calibration_samples) X(calibration_ots) X(scenario_yaml)         \
          X(task_space_yaml) X(arm_model_yaml) X(respiratory_trace)

#define MOCOMP_DECLARE_FUZZ_TARGET(name) void Fuzz_##name(const std::string& bytes);
MOCOMP_FUZZ_TARGETS(MOCOMP_DECLARE_FUZZ_TARGET)
#undef MOCOMP_DECLARE_FUZZ_TARGET

}  // namespace mocomp::fuzz

#endif  // MOCOMP_TEST_FUZZ_FUZZ_TARGETS_H_
