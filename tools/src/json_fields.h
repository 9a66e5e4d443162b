#ifndef MOCOMP_TOOLS_JSON_FIELDS_H_
#define MOCOMP_TOOLS_JSON_FIELDS_H_

// The JSON archive of the structs that describe their fields (mocomp/core/fields.h): the
// summaries of evaluation.json have the keys and units of the Python dicts because both walk
// the same Serialize.

#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "mocomp/core/fields.h"

namespace mocomp::tools {

// {key: value} of object's fields; NaN and infinities as null.
template <class T>
nlohmann::json ToJson(T object);

class JsonFieldWriter {
 public:
  explicit JsonFieldWriter(nlohmann::json* j) : j_(*j) {}

  void Visit(const char* name, double* v, double factor = 1.0) {
    const double x = factor * *v;
    j_[name] = std::isfinite(x) ? nlohmann::json(x) : nlohmann::json();
  }
  void Visit(const char* name, int* v) { j_[name] = *v; }
  void Visit(const char* name, int64_t* v) { j_[name] = *v; }
  void Visit(const char* name, bool* v) { j_[name] = *v; }
  template <class T>
  void Visit(const char* name, T* v) {
    j_[name] = Value(*v);
  }
  template <class T>
  void Visit(const char* name, std::vector<T>* v) {
    nlohmann::json list = nlohmann::json::array();
    for (const T& x : *v) list.push_back(Value(x));
    j_[name] = std::move(list);
  }

 private:
  template <class T>
  static nlohmann::json Value(const T& v) {
    if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) {
      return v;
    } else if constexpr (HasFieldNames<T>::value) {
      return FieldNames<T>::Name(v);
    } else {
      return ToJson(v);
    }
  }
  nlohmann::json& j_;
};

template <class T>
nlohmann::json ToJson(T object) {
  nlohmann::json j = nlohmann::json::object();
  JsonFieldWriter w(&j);
  object.Serialize(&w);
  return j;
}

// The numbers of object's fields by dotted key ("tool_error_mm.rms"), flags as 0 / 1, for the
// per-seed statistics; lists are left out.
class FigureList {
 public:
  std::vector<std::pair<std::string, double>> figures;

  void Visit(const char* name, double* v, double factor = 1.0) { Add(name, factor * *v); }
  void Visit(const char* name, int* v) { Add(name, *v); }
  void Visit(const char* name, int64_t* v) { Add(name, static_cast<double>(*v)); }
  void Visit(const char* name, bool* v) { Add(name, *v ? 1.0 : 0.0); }
  template <class T>
  void Visit(const char*, std::vector<T>*) {}
  template <class T>
  void Visit(const char* name, T* v) {
    if constexpr (!HasFieldNames<T>::value) {
      const std::string outer = prefix_;
      prefix_ += std::string(name) + ".";
      v->Serialize(this);
      prefix_ = outer;
    }
  }

 private:
  void Add(const char* name, double v) { figures.emplace_back(prefix_ + name, v); }
  std::string prefix_;
};

template <class T>
std::vector<std::pair<std::string, double>> FlatFigures(T object) {
  FigureList list;
  object.Serialize(&list);
  return list.figures;
}

}  // namespace mocomp::tools

#endif  // MOCOMP_TOOLS_JSON_FIELDS_H_
