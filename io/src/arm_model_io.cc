#include "mocomp/io/arm_model_io.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace mocomp::io {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::vector<double> Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

void ReadArmModel(const Reader& r, const YAML::Node& n, ArmModel* arm) {
  r.OnlyKeys(n, "arm",
             {"dh", "links", "stiffness_nm_per_rad", "spring_damping_nms_per_rad",
              "motor_inertia_kgm2", "gravity_mps2"});
  if (const YAML::Node dh = n["dh"]) {
    if (!dh.IsSequence() || dh.size() == 0) r.Fail(dh, "arm.dh: a list of joints expected");
    arm->dh.clear();
    for (const auto& j : dh) {
      r.OnlyKeys(j, "arm.dh[]",
                 {"a_m", "alpha_deg", "d_m", "theta_offset_deg", "q_min_deg", "q_max_deg"});
      DhJoint joint;
      r.Get(j, "a_m", &joint.a_m);
      r.Get(j, "alpha_deg", &joint.alpha_rad, kDeg);
      r.Get(j, "d_m", &joint.d_m);
      r.Get(j, "theta_offset_deg", &joint.theta_offset_rad, kDeg);
      r.Get(j, "q_min_deg", &joint.q_min_rad, kDeg);
      r.Get(j, "q_max_deg", &joint.q_max_rad, kDeg);
      arm->dh.push_back(joint);
    }
  }
  if (const YAML::Node links = n["links"]) {
    if (!links.IsSequence()) r.Fail(links, "arm.links: a list expected");
    arm->links.clear();
    for (const auto& l : links) {
      r.OnlyKeys(l, "arm.links[]", {"mass_kg", "com_m", "inertia_kgm2"});
      LinkDynamics link;
      r.Get(l, "mass_kg", &link.mass_kg);
      if (l["com_m"]) link.L_p_com_m = r.Vector3(l["com_m"], "com_m");
      if (l["inertia_kgm2"]) link.inertia_kgm2 = r.Vector3(l["inertia_kgm2"], "inertia_kgm2");
      arm->links.push_back(link);
    }
  }
  if (n["stiffness_nm_per_rad"]) {
    arm->stiffness_nm_per_rad = r.Numbers(n["stiffness_nm_per_rad"], "stiffness_nm_per_rad");
  }
  if (n["spring_damping_nms_per_rad"]) {
    arm->spring_damping_nms_per_rad =
        r.Numbers(n["spring_damping_nms_per_rad"], "spring_damping_nms_per_rad");
  }
  if (n["motor_inertia_kgm2"]) {
    arm->motor_inertia_kgm2 = r.Numbers(n["motor_inertia_kgm2"], "motor_inertia_kgm2");
  }
  if (n["gravity_mps2"]) arm->B_g_mps2 = r.Vector3(n["gravity_mps2"], "gravity_mps2");
  try {
    arm->Validate();
  } catch (const std::invalid_argument& e) {
    r.Fail(n, e.what());
  }
}

void EmitArmModel(YAML::Emitter* out, const ArmModel& arm) {
  YAML::Emitter& e = *out;
  e << YAML::BeginMap;
  e << YAML::Key << "dh" << YAML::Value << YAML::BeginSeq;
  for (const DhJoint& j : arm.dh) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "a_m" << YAML::Value << j.a_m << YAML::Key
      << "alpha_deg" << YAML::Value << j.alpha_rad / kDeg << YAML::Key << "d_m" << YAML::Value
      << j.d_m << YAML::Key << "theta_offset_deg" << YAML::Value << j.theta_offset_rad / kDeg
      << YAML::Key << "q_min_deg" << YAML::Value << j.q_min_rad / kDeg << YAML::Key << "q_max_deg"
      << YAML::Value << j.q_max_rad / kDeg << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "links" << YAML::Value << YAML::BeginSeq;
  for (const LinkDynamics& l : arm.links) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "mass_kg" << YAML::Value << l.mass_kg
      << YAML::Key << "com_m" << YAML::Value << YAML::Flow << Vec(l.L_p_com_m) << YAML::Key
      << "inertia_kgm2" << YAML::Value << YAML::Flow << Vec(l.inertia_kgm2) << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "stiffness_nm_per_rad" << YAML::Value << YAML::Flow << arm.stiffness_nm_per_rad;
  e << YAML::Key << "spring_damping_nms_per_rad" << YAML::Value << YAML::Flow
    << arm.spring_damping_nms_per_rad;
  e << YAML::Key << "motor_inertia_kgm2" << YAML::Value << YAML::Flow << arm.motor_inertia_kgm2;
  e << YAML::Key << "gravity_mps2" << YAML::Value << YAML::Flow << Vec(arm.B_g_mps2);
  e << YAML::EndMap;
}

ArmModel LoadArmModel(const std::string& path) {
  return WithYamlErrors(path, [&] {
    const YAML::Node root = LoadFile(path);
    const Reader r(path);
    ArmModel arm;
    // An arm file may hold the section itself or {arm: ...}.
    ReadArmModel(r, root.IsMap() && root["arm"] ? root["arm"] : root, &arm);
    return arm;
  });
}

}  // namespace mocomp::io
