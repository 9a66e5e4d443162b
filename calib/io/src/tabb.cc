#include "mocomp/calib/io/tabb.h"

#include <fstream>
#include <sstream>
#include <vector>

#include "mocomp/core/check.h"

namespace mocomp::calib {
namespace {

// All whitespace-separated numbers of a file, with the line of each; words are skipped.
struct Tokens {
  std::vector<double> v;
  std::vector<int> line;
};

Tokens Numbers(const std::string& path) {
  std::ifstream f(path);
  MOCOMP_THROW_UNLESS(f.is_open(), path << ": cannot open (the Tabb data are in "
                                           "shared/data/real/rwhe_tabb_opencv)");
  Tokens t;
  std::string line, word;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    std::stringstream ss(line);
    while (ss >> word) {
      try {
        size_t used = 0;
        const double x = std::stod(word, &used);
        if (used == word.size()) {
          t.v.push_back(x);
          t.line.push_back(n);
        }
      } catch (const std::exception&) {
        // a word such as "image3.png" or "X"
      }
    }
  }
  return t;
}

Pose FromRowMajor(const double* R, const double* tr, double scale) {
  Pose T = Pose::Identity();
  Eigen::Matrix3d M;
  M << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
  T.linear() = Eigen::Quaterniond(M).normalized().toRotationMatrix();
  T.translation() << scale * tr[0], scale * tr[1], scale * tr[2];
  return T;
}

Pose From4x4(const std::vector<double>& v, size_t at, double scale) {
  const double R[9] = {v[at],     v[at + 1], v[at + 2], v[at + 4], v[at + 5],
                       v[at + 6], v[at + 8], v[at + 9], v[at + 10]};
  const double t[3] = {v[at + 3], v[at + 7], v[at + 11]};
  return FromRowMajor(R, t, scale);
}

}  // namespace

TabbData ReadTabb(const std::string& dir) {
  TabbData d;
  const std::string robot = dir + "/robot_cali.txt";
  const Tokens r = Numbers(robot);
  MOCOMP_THROW_UNLESS(!r.v.empty(), robot << ": empty");
  const size_t n = static_cast<size_t>(r.v[0]);
  MOCOMP_THROW_UNLESS(r.v.size() == 1 + 16 * n, robot << ": " << n << " 4x4 matrices announced, "
                                                      << (r.v.size() - 1) / 16.0 << " found");
  for (size_t i = 0; i < n; ++i) d.pairs.B.push_back(From4x4(r.v, 1 + 16 * i, 1e-3));
  const std::string cam = dir + "/cali.txt";
  std::ifstream f(cam);
  MOCOMP_THROW_UNLESS(f.is_open(), cam << ": cannot open");
  std::string line;
  int ln = 0;
  size_t count = 0;
  while (std::getline(f, line)) {
    ++ln;
    std::stringstream ss(line);
    std::string name;
    if (!(ss >> name)) continue;
    if (ln == 1) {
      count = static_cast<size_t>(std::stoul(name));
      continue;
    }
    std::vector<double> v;
    double x;
    while (ss >> x) v.push_back(x);
    MOCOMP_THROW_UNLESS(v.size() >= 21,
                        cam << ":" << ln << ": intrinsics (9), R (9), t (3) expected");
    d.pairs.A.push_back(FromRowMajor(&v[9], &v[18], 1e-3));
  }
  MOCOMP_THROW_UNLESS(d.pairs.A.size() == count && count == n, cam << ": " << d.pairs.A.size()
                                                                   << " camera poses for " << n
                                                                   << " robot poses");
  const std::string ref = dir + "/transformations_reference_XZ.txt";
  const Tokens x = Numbers(ref);
  // "X" then 16 numbers, "Z 0" then 16 numbers.
  MOCOMP_THROW_UNLESS(x.v.size() == 33, ref << ": X (16 numbers), Z 0 (17) expected");
  d.X_reference = From4x4(x.v, 0, 1e-3);
  d.Z_reference = From4x4(x.v, 17, 1e-3);
  return d;
}

}  // namespace mocomp::calib
