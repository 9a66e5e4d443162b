#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "mocomp/sim/task_space_experiment.h"

namespace py = pybind11;

namespace mocomp::bindings {
namespace {

py::dict Summary(const sim::TaskSpaceRunSummary& s) {
  py::dict d;
  d["steady_error_mm"] = 1e3 * s.steady_error_m;
  d["steady_error_deg"] = s.steady_error_rad * 180.0 / M_PI;
  d["settle_time_s"] = s.settle_time_s;
  d["max_error_mm"] = 1e3 * s.max_error_m;
  d["motion_end_s"] = s.motion_end_s;
  d["stable"] = s.stable;
  return d;
}

}  // namespace

void BindSim(py::module_& m) {
  m.def(
      "RunTaskSpaceMove",
      [](double speed_mps, bool use_observer, uint64_t seed, bool perfect_model) {
        sim::TaskSpaceExperimentOptions o;
        o.seed = seed;
        o.scenario.perfect_model = perfect_model;
        const sim::TaskSpaceRun run = sim::RunTaskSpaceMove(o, speed_mps, use_observer);
        const size_t n = run.samples.size();
        Eigen::VectorXd t(n);
        Eigen::MatrixXd e_p(n, 3), e_r(n, 3);
        for (size_t i = 0; i < n; ++i) {
          t[i] = run.samples[i].t_s;
          e_p.row(i) = run.samples[i].W_e_p.transpose();
          e_r.row(i) = run.samples[i].W_e_r.transpose();
        }
        py::dict d = Summary(run.summary);
        d["t_s"] = t;
        d["error_m"] = e_p;
        d["error_rad"] = e_r;
        return d;
      },
      py::arg("speed_mps") = 0.1, py::arg("use_observer") = true, py::arg("seed") = 1,
      py::arg("perfect_model") = false,
      "One 100 mm move of the task-space experiment (paper V.A) on the default scenario.\n"
      "Returns a dict with the summary (mm, deg, s) and the time series t_s (N), error_m (N x 3,\n"
      "true minus desired marker position in W) and error_rad (N x 3, rotation vector).");
}

}  // namespace mocomp::bindings
