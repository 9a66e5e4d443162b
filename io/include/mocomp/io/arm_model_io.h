#ifndef MOCOMP_IO_ARM_MODEL_IO_H_
#define MOCOMP_IO_ARM_MODEL_IO_H_

#include <string>

#include <yaml-cpp/yaml.h>

#include "mocomp/core/arm_model.h"
#include "mocomp/io/yaml_reader.h"

namespace mocomp::io {

// An arm model in YAML (the `arm:` section of a configuration, or a file of its own that
// `robot: PATH` refers to): `dh` [{a_m, alpha_deg, d_m, theta_offset_deg, q_min_deg,
// q_max_deg}], `links` [{mass_kg, com_m, inertia_kgm2}], `stiffness_nm_per_rad`,
// `spring_damping_nms_per_rad`, `motor_inertia_kgm2`, `gravity_mps2`. A key the file leaves out
// keeps the value in *arm; unknown keys and an inconsistent model fail as "FILE:LINE: problem".
void ReadArmModel(const Reader& r, const YAML::Node& n, ArmModel* arm);

// Writes every key that ReadArmModel reads, as one map.
void EmitArmModel(YAML::Emitter* e, const ArmModel& arm);

// An arm model file: the section itself or {arm: ...}. Throws std::invalid_argument.
ArmModel LoadArmModel(const std::string& path);

}  // namespace mocomp::io

#endif  // MOCOMP_IO_ARM_MODEL_IO_H_
