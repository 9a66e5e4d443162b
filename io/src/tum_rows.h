#ifndef MOCOMP_IO_SRC_TUM_ROWS_H_
#define MOCOMP_IO_SRC_TUM_ROWS_H_

// Private to mocomp::io: the TUM text of WriteTum, shared with the estimate writer.

#include <vector>

#include "mocomp/core/se3.h"
#include "mocomp/io/text_writer.h"

namespace mocomp::io {

constexpr char kTumHeader[] = "# t x y z qx qy qz qw\n";

// t and T of the same length (checked by the callers before they open a file).
inline void WriteTumRows(TextWriter& f, const std::vector<double>& t, const std::vector<Pose>& T) {
  for (size_t i = 0; i < t.size(); ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(T[i].linear()).normalized();
    f.Fixed(t[i], 9);
    for (int k = 0; k < 3; ++k) f.Text(" ").General(T[i].translation()[k], 12);
    for (const double c : {q.x(), q.y(), q.z(), q.w()}) f.Text(" ").General(c, 12);
    f.Text("\n");
  }
}

}  // namespace mocomp::io

#endif  // MOCOMP_IO_SRC_TUM_ROWS_H_
