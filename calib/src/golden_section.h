#ifndef MOCOMP_CALIB_SRC_GOLDEN_SECTION_H_
#define MOCOMP_CALIB_SRC_GOLDEN_SECTION_H_

// Private to mocomp::calib: a one-dimensional minimisation for the offsets found by searching a
// problem's cost (the time offset of two pose streams, the OTS latency).

#include <cmath>

namespace mocomp::calib {

// The minimum of f on [lo, hi] by golden-section search, to `tolerance`; f is taken to have one
// minimum there.
template <typename F>
double GoldenSectionMinimum(F f, double lo, double hi, double tolerance) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  while (hi - lo > tolerance) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(x2);
    }
  }
  return 0.5 * (lo + hi);
}

// The parabola through a cost at x - h, x and x + h (c_minus, c0, c_plus): its curvature
// (d2c/dx2; its inverse square root is the sigma of x when the cost is chi^2 / 2) and the step
// from x to its vertex, held within +-h. The step is 0 where the curvature is not positive.
struct Parabola {
  double curvature = 0.0;
  double vertex_step = 0.0;
};
inline Parabola ParabolaThroughThree(double c_minus, double c0, double c_plus, double h) {
  Parabola p;
  p.curvature = (c_plus - 2.0 * c0 + c_minus) / (h * h);
  if (p.curvature > 0.0) {
    const double step = -(c_plus - c_minus) / (2.0 * h * p.curvature);
    p.vertex_step = step < -h ? -h : (step > h ? h : step);
  }
  return p;
}

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_SRC_GOLDEN_SECTION_H_
