#ifndef MOCOMP_CORE_FIELDS_H_
#define MOCOMP_CORE_FIELDS_H_

// A config or summary struct describes its fields once, as name-value pairs, in a member
//
//   template <class Archive>
//   void Serialize(Archive* a) {
//     a->Visit("gate_chi2", &gate_chi2);
//     a->Visit("lag_ms", &lag_s, kMsPerS);  // kept in s, shown in ms
//   }
//
// (the pattern of Drake's Serialize(Archive*)). Every reader and writer of the struct is an
// archive that walks that one list: io's YAML reader (unknown keys and FILE:LINE errors) and
// writer, io's JSON writer and the bindings' Python dicts. A key is spelled in one place, so a
// config file, a summary.json and a Python dict cannot disagree on it.
//
// An archive's Visit(name, &field) takes a double (with an optional factor from the stored unit
// to the shown one: shown = factor * stored), an int, an int64_t, a bool, a std::string, an
// Eigen::Vector3d, a std::vector of doubles or of Eigen::Vector3d (both with a factor too), a
// struct with a Serialize of its own (a nested map), an enum or value with FieldNames<> (written
// as its name), or a std::vector of such values, of ints or of strings. The writers also take a
// Pose and an Eigen matrix (results: a calibration's poses and correlations).

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace mocomp {

// How a value that is written as a name reads and writes it. Specialise beside the type:
//   template <> struct FieldNames<Mode> {
//     static bool Parse(const std::string& name, Mode* out);  // false: not a name of Mode
//     static std::string Name(const Mode& m);
//     static const char* Expected() { return "paper or predictive"; }  // for errors
//   };
// The primary template is empty: a type without a specialisation has no names.
template <class T>
struct FieldNames {};

// Whether T is written as a name (has a FieldNames<T> specialisation), and whether it is a
// struct with a Serialize of its own: how the archives dispatch.
template <class T, class = void>
struct HasFieldNames : std::false_type {};
template <class T>
struct HasFieldNames<T, std::void_t<decltype(&FieldNames<T>::Parse)>> : std::true_type {};

struct FieldKeyList;
template <class T, class = void>
struct HasSerialize : std::false_type {};
template <class T>
struct HasSerialize<
    T, std::void_t<decltype(std::declval<T&>().Serialize(std::declval<FieldKeyList*>()))>>
    : std::true_type {};

// The archive that lists a struct's keys (for the YAML reader's unknown-key check).
struct FieldKeyList {
  std::vector<std::string> keys;
  template <class T>
  void Visit(const char* name, T*, double = 1.0) {
    keys.emplace_back(name);
  }
};

// A nested map of fields that are no struct of their own (a result's presentation), e.g.
//   auto bodies = FieldGroup{[&](auto* b) { b->Visit("target", &target); }};
//   a->Visit("bodies", &bodies);
template <class Describe>
struct FieldGroup {
  Describe describe;
  template <class Archive>
  void Serialize(Archive* a) {
    describe(a);
  }
};
template <class Describe>
FieldGroup(Describe) -> FieldGroup<Describe>;

// Unit factors for Visit(name, &field, factor).
inline constexpr double kMmPerM = 1e3;
inline constexpr double kMsPerS = 1e3;
inline constexpr double kDegPerRad = 57.295779513082320876798154814105;

}  // namespace mocomp

#endif  // MOCOMP_CORE_FIELDS_H_
