#ifndef MOCOMP_BINDINGS_DICT_FIELDS_H_
#define MOCOMP_BINDINGS_DICT_FIELDS_H_

// The Python dict archive of the structs that describe their fields (mocomp/core/fields.h): the
// dicts have the keys and units of evaluation.json because both walk the same Serialize.

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <Eigen/Core>

#include "bindings.h"
#include "mocomp/core/fields.h"
#include "mocomp/core/frames.h"

namespace mocomp::bindings {

// {key: value} of object's fields (NaN stays NaN).
template <class T>
pybind11::dict ToDict(T object);

class DictFieldWriter {
 public:
  explicit DictFieldWriter(pybind11::dict* d) : d_(*d) {}

  void Visit(const char* name, double* v, double factor = 1.0) { d_[name] = factor * *v; }
  void Visit(const char* name, Eigen::Vector3d* v, double factor = 1.0) {
    d_[name] = Eigen::Vector3d(factor * *v);
  }
  // Numbers and points as numpy arrays (N, N x 3), a pose as its 4 x 4 matrix.
  void Visit(const char* name, std::vector<double>* v, double factor = 1.0) {
    d_[name] = Eigen::VectorXd(factor * ToVector(*v));
  }
  void Visit(const char* name, std::vector<Eigen::Vector3d>* v, double factor = 1.0) {
    std::vector<Eigen::Vector3d> shown = *v;
    for (Eigen::Vector3d& p : shown) p *= factor;
    d_[name] = VectorsToArray(shown);
  }
  void Visit(const char* name, Pose* v) { d_[name] = Eigen::Matrix4d(v->matrix()); }
  template <class T>
  void Visit(const char* name, T* v) {
    d_[name] = Value(*v);
  }
  template <class T>
  void Visit(const char* name, std::vector<T>* v) {
    pybind11::list list;
    for (const T& x : *v) list.append(Value(x));
    d_[name] = list;
  }

 private:
  template <class T>
  static pybind11::object Value(const T& v) {
    if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string> ||
                  std::is_base_of_v<Eigen::MatrixBase<T>, T>) {
      return pybind11::cast(v);
    } else if constexpr (HasFieldNames<T>::value) {
      return pybind11::str(FieldNames<T>::Name(v));
    } else {
      return ToDict(v);
    }
  }
  pybind11::dict& d_;
};

template <class T>
pybind11::dict ToDict(T object) {
  pybind11::dict d;
  DictFieldWriter w(&d);
  object.Serialize(&w);
  return d;
}

}  // namespace mocomp::bindings

#endif  // MOCOMP_BINDINGS_DICT_FIELDS_H_
