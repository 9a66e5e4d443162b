// mocomp.io: session folders, calibration sessions, TUM trajectories and the converters of
// other groups' recordings. Malformed files raise ValueError naming the file and the line.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "dict_fields.h"
#include "mocomp/calib/io/calibration_io.h"
#include "mocomp/calib/io/tabb.h"
#include "mocomp/core/check.h"
#include "mocomp/io/calibration_session_io.h"
#include "mocomp/io/diodem.h"
#include "mocomp/io/estimate_writer.h"
#include "mocomp/io/euroc.h"
#include "mocomp/io/respiratory_trace.h"
#include "mocomp/io/session_io.h"
#include "mocomp/offline/tracking_replay.h"

namespace py = pybind11;

namespace mocomp::bindings {

void BindIo(py::module_& m) {
  m.def("ReadSession", &io::ReadSession, py::arg("dir"), py::arg("read_truth") = true,
        "A session folder (config.yaml, imu.csv, ots.csv, truth/target.tum) as a TrackingSession.");
  m.def("WriteSession", &io::WriteSession, py::arg("dir"), py::arg("session"),
        "Writes a session folder (DESIGN.md section 5).");
  m.def("RecordingFilterOptions", &io::RecordingFilterOptions,
        "The filter of a recording whose config does not choose one: the EKF's defaults with the "
        "process and marker noise matched to the innovations (process_noise_time_constant_s "
        "0.05).");
  m.def(
      "ReadSessionConfig", [](const std::string& path) { return io::ReadSessionConfig(path); },
      py::arg("path"), "The filter setup (OtsImuEkfOptions) of a session's config.yaml.");
  m.def(
      "ReadTum",
      [](const std::string& path) {
        const std::vector<StampedPose> p = io::ReadTum(path);
        Eigen::VectorXd t(p.size());
        std::vector<Pose> T;
        for (size_t i = 0; i < p.size(); ++i) {
          t[i] = p[i].t_s;
          T.push_back(p[i].T);
        }
        return py::make_tuple(t, PosesToArray(T));
      },
      py::arg("path"), "A TUM trajectory as (t_s (N), poses (N x 4 x 4)).");
  m.def(
      "ReadRespiratoryTrace",
      [](const std::string& path) {
        const io::Trace trace = io::ReadRespiratoryTrace(path);
        Eigen::VectorXd t = Eigen::Map<const Eigen::VectorXd>(trace.t_s.data(), trace.t_s.size());
        Eigen::MatrixXd p(trace.p_m.size(), 3);
        for (size_t i = 0; i < trace.p_m.size(); ++i) p.row(i) = trace.p_m[i].transpose();
        return py::make_tuple(t, p);
      },
      py::arg("path"),
      "A respiratory trace of the shared collection as (t_s (N), p_m (N x 3)): time from the "
      "frame counter (Frame / 60 s), positions in m; the samples `mocomp predict` sees.");
  m.def(
      "WriteTum",
      [](const std::string& path, const std::vector<double>& t_s, const py::array_t<double>& T) {
        const std::vector<Pose> poses = PosesFromArray(T);
        MOCOMP_THROW_UNLESS(poses.size() == t_s.size(), "t_s and poses differ in length");
        io::WriteTum(path, t_s, poses);
      },
      py::arg("path"), py::arg("t_s"), py::arg("poses"), "Writes a TUM trajectory.");
  m.def("WriteEstimateCsv", &io::WriteEstimateCsv, py::arg("path"), py::arg("estimate"),
        py::arg("with_filter_files") = true,
        "The estimate as CSV (states, standard deviations) and, for a filter, FILE_nis.csv and "
        "FILE_counters.csv.");
  m.def(
      "WriteEstimate",
      [](const std::string& tum_path, const std::string& csv_path, const TrackingEstimate& est,
         bool with_filter_files) {
        py::gil_scoped_release release;
        io::WriteEstimate(tum_path, csv_path, est, with_filter_files);
      },
      py::arg("tum_path"), py::arg("csv_path"), py::arg("estimate"),
      py::arg("with_filter_files") = true,
      "WriteTum of the trajectory and WriteEstimateCsv, the two files on two threads.");
  m.def(
      "ReplayTrackingToFiles",
      [](const TrackingSession& session, const std::string& mode, const std::string& tum_path,
         const std::string& csv_path) {
        io::EstimateFilesSummary s;
        {
          py::gil_scoped_release release;
          const TrackingMode tracking_mode = ParseTrackingMode(mode);
          s = io::WriteEstimateFiles(tracking_mode, tum_path, csv_path,
                                     ReplayInPieces(session, tracking_mode));
        }
        py::dict d;
        d["rows"] = s.rows;
        d["t_first_s"] = s.t_first_s;
        d["t_last_s"] = s.t_last_s;
        d["counters"] = ToDict(s.counters);
        return d;
      },
      py::arg("session"), py::arg("mode"), py::arg("tum_path"), py::arg("csv_path"),
      "What `mocomp estimate` does: ReplayTracking in 'tight', 'loose' or 'ots-only' mode, the "
      "estimate written as it is produced (the files of WriteEstimate with the filter files), "
      "without holding it; for sessions of hours. Returns rows, t_first_s, t_last_s, counters; "
      "rows is 0 (and nothing is written) when the filter never starts.");
  m.def(
      "ReadEuroc",
      [](const std::string& dir, double marker_noise_m) {
        io::EurocConversionOptions o;
        o.marker_noise_m = marker_noise_m;
        return io::ReadEuroc(dir, o);
      },
      py::arg("dir"), py::arg("marker_noise_m") = 1e-3,
      "An EuRoC sequence as a session: the Vicon pose as three virtual markers, the IMU, the "
      "ground truth as truth (aligned in time and extrinsic to it; see the README).");
  m.def(
      "ReadDiodem",
      [](const std::string& omc, const std::string& imu, int segment) {
        io::DiodemConversionOptions o;
        o.segment = segment;
        return io::ReadDiodem(omc, imu, o);
      },
      py::arg("omc_csv"), py::arg("imu_csv"), py::arg("segment") = 1,
      "One DIODEM segment (4 markers and its IMU) as a session; the tracker's straight-line fills "
      "left out; O_T_U, gravity and the offset still to calibrate (mocomp.calib.CalibrateTarget).");
  m.def("ReadCalibrationSession", &io::ReadCalibrationSession, py::arg("dir"),
        "A calibration session folder (config.yaml, samples.csv, ots.csv).");
  m.def("WriteCalibrationSession", &io::WriteCalibrationSession, py::arg("dir"), py::arg("session"),
        "Writes a calibration session folder (config.yaml, samples.csv, ots.csv).");
  m.def(
      "ReadTabb",
      [](const std::string& dir) {
        const calib::TabbData d = calib::ReadTabb(dir);
        py::dict r;
        r["A"] = PosesToArray(d.pairs.A);
        r["B"] = PosesToArray(d.pairs.B);
        r["X_reference"] = Eigen::Matrix4d(d.X_reference.matrix());
        r["Z_reference"] = Eigen::Matrix4d(d.Z_reference.matrix());
        return r;
      },
      py::arg("dir"), "The Tabb data set 1 (A_i X = Z B_i, metres) with its reference X and Z.");
}

}  // namespace mocomp::bindings
