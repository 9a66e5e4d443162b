#include "mocomp/core/repeated_stamps.h"

#include "mocomp/core/se3.h"

namespace mocomp {

int MergeRepeatedStamps(std::vector<StampedPose>* poses) {
  std::vector<StampedPose>& p = *poses;
  size_t out = 0;
  int merged = 0;
  for (size_t i = 0; i < p.size();) {
    size_t j = i + 1;
    while (j < p.size() && p[j].t_s == p[i].t_s) ++j;
    StampedPose m = p[i];
    if (j - i > 1) {
      const double n = static_cast<double>(j - i);
      Eigen::Vector3d t = Eigen::Vector3d::Zero(), phi = Eigen::Vector3d::Zero();
      for (size_t k = i; k < j; ++k) {
        t += p[k].T.translation() / n;
        phi += LogSo3(p[i].T.linear().transpose() * p[k].T.linear()) / n;
      }
      m.T.translation() = t;
      m.T.linear() = p[i].T.linear() * ExpSo3(phi);
      merged += static_cast<int>(j - i - 1);
    }
    p[out++] = m;
    i = j;
  }
  p.resize(out);
  return merged;
}

}  // namespace mocomp
