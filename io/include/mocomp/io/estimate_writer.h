#ifndef MOCOMP_IO_ESTIMATE_WRITER_H_
#define MOCOMP_IO_ESTIMATE_WRITER_H_

#include <cstddef>
#include <future>
#include <optional>
#include <string>

#include "mocomp/core/tracking_estimate.h"
#include "mocomp/core/tracking_session.h"
#include "mocomp/io/csv_writer.h"
#include "mocomp/io/text_writer.h"

namespace mocomp::io {

// The estimate as CSV: time, pose of O, velocity and biases of U, position and orientation
// standard deviations (mm, deg); and beside it FILE_nis.csv (time, NIS, dof) and a line of
// counters in FILE_counters.csv (with_filter_files; a smoother has neither).
void WriteEstimateCsv(const std::string& path, const TrackingEstimate& est,
                      bool with_filter_files = true);

// Both: the trajectory W_T_O as TUM (WriteTum) and the CSV of WriteEstimateCsv, the TUM file on a
// second thread: an hour at 500 Hz is 0.6 GB of text. Throws what either writer throws.
void WriteEstimate(const std::string& tum_path, const std::string& csv_path,
                   const TrackingEstimate& est, bool with_filter_files);

// Writes the files of WriteEstimate (with the filter files), byte for byte, from the pieces of a
// ReplayTracking in `mode` as they come. Append() hands a piece to a second thread and returns, so
// the filter runs on while the previous piece is formatted; at most one piece waits there.
//
//   EstimateWriter w("est.tum", "est.csv", TrackingMode::kTight);
//   auto take = [&w](TrackingEstimate& piece) { w.Append(std::move(piece)); };
//   w.Close(ReplayTracking(session, TrackingMode::kTight, 1 << 14, take));
class EstimateWriter {
 public:
  // Opens the files with their header lines (the CSV's columns are those of `mode`'s estimate);
  // throws std::invalid_argument naming a file that cannot be opened.
  EstimateWriter(const std::string& tum_path, const std::string& csv_path, TrackingMode mode);
  // Waits for the piece being written; a failure then goes unreported (use Close()).
  ~EstimateWriter();
  EstimateWriter(const EstimateWriter&) = delete;
  EstimateWriter& operator=(const EstimateWriter&) = delete;

  // Rethrows what writing the previous piece threw. A piece's columns must be those of the mode.
  void Append(TrackingEstimate&& piece);
  // Writes the last piece and the counters; throws what writing threw, naming the file.
  void Close(const OtsImuEkfCounters& counters);

 private:
  void Write(const TrackingEstimate& piece);
  void Wait();

  std::string csv_path_;
  bool states_;
  TextWriter tum_;
  CsvWriter csv_, nis_;
  TrackingEstimate writing_;
  std::future<void> pending_;
};

struct EstimateFilesSummary {
  size_t rows = 0;  // poses written
  double t_first_s = 0.0, t_last_s = 0.0;
  OtsImuEkfCounters counters;
};

// `mocomp estimate`: runs a replay in `mode` (ReplayInPieces(session, mode)) and writes its
// estimate as it comes with an EstimateWriter, holding a few thousand rows instead of the whole
// trajectory. When the filter never starts, nothing is written and `rows` is 0.
EstimateFilesSummary WriteEstimateFiles(TrackingMode mode, const std::string& tum_path,
                                        const std::string& csv_path,
                                        const EstimatePieceSource& replay);

}  // namespace mocomp::io

#endif  // MOCOMP_IO_ESTIMATE_WRITER_H_
