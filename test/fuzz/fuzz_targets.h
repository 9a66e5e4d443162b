#ifndef MOCOMP_TEST_FUZZ_FUZZ_TARGETS_H_
#define MOCOMP_TEST_FUZZ_FUZZ_TARGETS_H_

#include <string>

namespace mocomp::fuzz {

// One function per reader of a file format: it writes `bytes` as the file under test (the
// other files of a folder format are fixed and valid) and reads it. A reader may refuse the
// input only with std::invalid_argument (a message that names the file and line); any other
// exception, a crash, a hang or a sanitizer report is a bug that the fuzzer reports.
// The names are MOCOMP_FUZZ_NAMES of test/fuzz/CMakeLists.txt.
void Fuzz_session_config(const std::string& bytes);
void Fuzz_session_imu(const std::string& bytes);
void Fuzz_session_ots(const std::string& bytes);
void Fuzz_tum(const std::string& bytes);
void Fuzz_euroc_imu(const std::string& bytes);
void Fuzz_euroc_vicon(const std::string& bytes);
void Fuzz_diodem_omc(const std::string& bytes);
void Fuzz_diodem_imu(const std::string& bytes);
void Fuzz_calibration_config(const std::string& bytes);
void Fuzz_calibration_samples(const std::string& bytes);
void Fuzz_calibration_ots(const std::string& bytes);
void Fuzz_scenario_yaml(const std::string& bytes);
void Fuzz_task_space_yaml(const std::string& bytes);
void Fuzz_arm_model_yaml(const std::string& bytes);
void Fuzz_respiratory_trace(const std::string& bytes);
void Fuzz_compensator_config(const std::string& bytes);
void Fuzz_igtl_messages(const std::string& bytes);

}  // namespace mocomp::fuzz

#endif  // MOCOMP_TEST_FUZZ_FUZZ_TARGETS_H_
