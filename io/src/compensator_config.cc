#include "mocomp/io/compensator_config.h"

#include "mocomp/io/yaml_fields.h"

namespace mocomp::io {

void ReadCompensatorSections(const Reader& r, const YAML::Node& root, bool with_mode,
                             MotionCompensatorOptions* o) {
  if (const YAML::Node c = root["compensator"]) {
    if (!with_mode && c.IsMap() && c["mode"]) {
      r.Fail(c["mode"], "compensator.mode: a scenario runs the mode of the command line");
    }
    YamlFieldReader::ReadFields(r, c, "compensator", o);
  }
  if (const YAML::Node s = root["supervisor"]) {
    YamlFieldReader::ReadFields(r, s, "supervisor", &o->supervisor);
  }
}

void EmitCompensatorSections(YAML::Emitter& e, const MotionCompensatorOptions& o) {
  YamlFieldWriter::WriteFields(&e, "compensator", o);
  YamlFieldWriter::WriteFields(&e, "supervisor", o.supervisor);
}

namespace {

CompensatorConfig ReadCompensatorConfigYaml(const std::string& path) {
  const YAML::Node root = LoadFile(path);
  const Reader r(path);
  if (!root.IsMap()) r.Fail(root, "a map expected");
  CompensatorConfig c;
  ReadCompensatorSections(r, root, /*with_mode=*/true, &c.compensator);
  c.has_workspace_center = root["supervisor"] && root["supervisor"]["workspace_center_m"];
  const YAML::Node des = root["O_T_M_des"];
  if (!des) r.Fail(root, "O_T_M_des is needed: the robot marker body's pose on the target");
  c.O_T_M_des = r.ReadPose(des, "O_T_M_des");
  std::string why;
  if (!c.compensator.IsValid(&why)) r.Fail(root, why);
  return c;
}

}  // namespace

CompensatorConfig ReadCompensatorConfig(const std::string& path) {
  return WithYamlErrors(path, [&] { return ReadCompensatorConfigYaml(path); });
}

}  // namespace mocomp::io
