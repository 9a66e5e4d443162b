#include "mocomp/calib/io/calibration_io.h"

#include <optional>

#include <yaml-cpp/yaml.h>

#include "mocomp/io/yaml_fields.h"

namespace mocomp::calib {
namespace {

// Writes the fields that describe(archive) visits as one YAML map to path.
template <class Describe>
void WriteResultYaml(const std::string& path, Describe describe) {
  YAML::Emitter e;
  e.SetDoublePrecision(10);
  e << YAML::BeginMap;
  io::YamlFieldWriter w(&e);
  describe(&w);
  e << YAML::EndMap;
  io::WriteYamlFile(path, e);
}

}  // namespace

void WriteCalibrationResult(const std::string& path, const RobotWorldHandEyeSummary& s) {
  RobotWorldHandEyeSummary r = s;
  WriteResultYaml(path, [&r](auto* a) { r.Serialize(a); });
}

void WriteTargetCalibrationResult(const std::string& path, const TargetCalibrationSummary& s) {
  TargetCalibrationSummary r = s;
  WriteResultYaml(path, [&r](auto* a) { r.Serialize(a); });
}

void WritePosePairResult(const std::string& path, const PosePairSummary& s,
                         const TimeOffsetSummary* t, const PoseStreamsRead* streams) {
  PosePairSummary r = s;
  std::optional<TimeOffsetSummary> offset;
  if (t) {
    offset = *t;
    offset->calibration = s;
  }
  std::optional<PoseStreamsRead> read;
  if (streams) read = *streams;
  WriteResultYaml(path, [&](auto* a) {
    if (offset) {
      offset->Serialize(a);
    } else {
      r.Serialize(a);
    }
    if (read) a->Visit("streams", &*read);
  });
}

}  // namespace mocomp::calib
