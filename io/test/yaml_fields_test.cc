#include "mocomp/io/yaml_fields.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mocomp/io/compensator_config.h"
#include "mocomp/io/session_io.h"
#include "mocomp_testing.h"

namespace mocomp::io {
namespace {

std::string TempFile(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "mocomp_yaml_fields_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// Moves every number, flag and vector of a description off its default (staying valid: numbers
// times 1.1, integers + 1, flags flipped), so that a key the writer or the reader missed shows.
struct Perturb {
  void Visit(const char*, double* v, double = 1.0) { *v = *v == 0.0 ? 0.07 : 1.1 * *v; }
  void Visit(const char*, int* v) { *v += 1; }
  void Visit(const char*, bool* v) { *v = !*v; }
  void Visit(const char*, Eigen::Vector3d* v) { *v = 1.1 * *v + Eigen::Vector3d(0.1, 0.2, 0.3); }
  void Visit(const char*, std::vector<Eigen::Vector3d>* v) { v->push_back({1.0, 2.0, 3.0}); }
  template <class T>
  void Visit(const char*, T*) {}  // names: set by hand below
};

// Every value of a description as text, key by key, to compare two objects.
struct Flatten {
  std::vector<std::string> items;
  void Add(const char* name, const std::string& v) { items.push_back(std::string(name) + "=" + v); }
  void Visit(const char* name, double* v, double = 1.0) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.10g", *v);
    Add(name, text);
  }
  void Visit(const char* name, int* v) { Add(name, std::to_string(*v)); }
  void Visit(const char* name, bool* v) { Add(name, *v ? "true" : "false"); }
  void Visit(const char* name, Eigen::Vector3d* v) {
    for (int k = 0; k < 3; ++k) Visit(name, &(*v)[k]);
  }
  void Visit(const char* name, std::vector<Eigen::Vector3d>* v) {
    for (Eigen::Vector3d& p : *v) Visit(name, &p);
  }
  template <class T>
  void Visit(const char* name, T* v) {
    Add(name, FieldNames<T>::Name(*v));
  }
  template <class T>
  void Visit(const char* name, std::vector<T>* v) {
    for (const T& x : *v) Add(name, FieldNames<T>::Name(x));
  }
};

std::vector<std::string> FilterValues(OtsImuEkfOptions o) {
  Flatten f;
  o.ots.Serialize(&f);
  o.imu.Serialize(&f);
  o.SerializeFilter(&f);
  return f.items;
}

TEST(YamlFields, EveryKeyOfASessionConfigIsWrittenAndReadBack) {
  OtsImuEkfOptions o = testing::AnalyticSession(0.2).filter;
  Perturb p;
  o.ots.Serialize(&p);
  o.imu.Serialize(&p);
  o.SerializeFilter(&p);
  o.acceleration_model = AccelerationModel::kStateWithJerkPrior;
  o.motion_bank = {{AccelerationModel::kImuInput, 0.0},
                   {AccelerationModel::kStateWithSnapPrior, 30}};
  CompensatorConfig c;
  c.compensator.Serialize(&p);
  c.compensator.supervisor.Serialize(&p);
  c.compensator.mode = CompensationMode::kPaper;
  const std::string path = TempFile("every_key.yaml");
  WriteSessionConfig(path, o, &c);

  const OtsImuEkfOptions back = ReadSessionConfig(path);
  EXPECT_EQ(FilterValues(back), FilterValues(o));
  const CompensatorConfig c_back = ReadCompensatorConfig(path);
  Flatten written, read;
  c.compensator.Serialize(&written);
  c.compensator.supervisor.Serialize(&written);
  MotionCompensatorOptions r = c_back.compensator;
  r.Serialize(&read);
  r.supervisor.Serialize(&read);
  EXPECT_EQ(read.items, written.items);
  EXPECT_GT(written.items.size(), 16u);
}

TEST(YamlFields, AnUnknownKeyListsEveryKeyOfTheDescription) {
  const std::string path = TempFile("unknown.yaml");
  WriteSessionConfig(path, testing::AnalyticSession(0.2).filter);
  {
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t at = text.find("  gate_chi2:");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 12, "  gate_chi:");
    std::ofstream(path) << text;
  }
  const std::string why = testing::InvalidArgumentMessage([&] { ReadSessionConfig(path); });
  EXPECT_NE(why.find("unknown key 'gate_chi' in filter (known: "), std::string::npos) << why;
  FieldKeyList keys;
  OtsImuEkfOptions o;
  o.SerializeFilter(&keys);
  for (const std::string& k : keys.keys) EXPECT_NE(why.find(k), std::string::npos) << k;
}

TEST(YamlFields, AScenarioRefusesACompensatorModeAndNamesTheLine) {
  const std::string path = TempFile("mode.yaml");
  std::ofstream(path) << "compensator:\n  command_cutoff_hz: 8\n  mode: paper\n";
  const std::string why = testing::InvalidArgumentMessage([&] {
    const YAML::Node root = LoadFile(path);
    MotionCompensatorOptions o;
    ReadCompensatorSections(Reader(path), root, /*with_mode=*/false, &o);
  });
  EXPECT_NE(why.find(path + ":3: compensator.mode"), std::string::npos) << why;
}

// A list of maps with texts and integer lists, as a scenario's occlusions have.
struct Phase {
  double start_s = 0.0;
  std::vector<int> visible;
  std::string label;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("start_s", &start_s);
    a->Visit("visible", &visible);
    a->Visit("label", &label);
  }
  bool IsValid(std::string* why) const {
    if (visible.size() <= 3) return true;
    *why = "at most 3 markers";
    return false;
  }
};
struct Plan {
  std::vector<Phase> phases;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("phases", &phases);
  }
};

TEST(YamlFields, AListOfMapsIsWrittenReadBackAndCheckedItemByItem) {
  Plan plan;
  plan.phases = {{1.5, {0, 2}, "two seen"}, {3.0, {}, "blackout"}};
  YAML::Emitter e;
  e << YAML::BeginMap;
  YamlFieldWriter w(&e);
  plan.Serialize(&w);
  e << YAML::EndMap;
  const std::string path = TempFile("plan.yaml");
  std::ofstream(path) << e.c_str() << "\n";
  Plan back;
  back.phases = {{9.0, {1}, "old"}};  // replaced, not appended to
  YamlFieldReader::ReadFields(Reader(path), LoadFile(path), "plan", &back);
  ASSERT_EQ(back.phases.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.phases[i].start_s, plan.phases[i].start_s);
    EXPECT_EQ(back.phases[i].visible, plan.phases[i].visible);
    EXPECT_EQ(back.phases[i].label, plan.phases[i].label);
  }
  std::ofstream(path) << "phases:\n  - {start_s: 1}\n  - {visible: [0, 1, 2, 3]}\n";
  const std::string why = testing::InvalidArgumentMessage(
      [&] { YamlFieldReader::ReadFields(Reader(path), LoadFile(path), "plan", &back); });
  EXPECT_NE(why.find(path + ":3: phases[]: at most 3 markers"), std::string::npos) << why;
  std::ofstream(path) << "phases:\n  - {visible: [0, 1.5]}\n";
  const std::string integer = testing::InvalidArgumentMessage(
      [&] { YamlFieldReader::ReadFields(Reader(path), LoadFile(path), "plan", &back); });
  EXPECT_NE(integer.find(path + ":2: visible: an integer"), std::string::npos) << integer;
}

}  // namespace
}  // namespace mocomp::io
