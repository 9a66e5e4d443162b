#include "mocomp/io/estimate_writer.h"
#include "mocomp/offline/tracking_replay.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "mocomp_testing.h"

namespace mocomp::io {
namespace {

std::string TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("mocomp_estimate_writer_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string ReadAll(const std::string& path) {
  std::ifstream f(path);
  EXPECT_TRUE(f.is_open()) << path;
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Two seconds with an occlusion phase, so that the NIS rows are not uniform.
const TrackingSession& ShortSession() {
  static const TrackingSession session = testing::AnalyticSession(2.0, 0.8, 1.2);
  return session;
}

constexpr const char* kFiles[] = {".tum", ".csv", "_nis.csv", "_counters.csv"};

class EstimateWriterInMode : public ::testing::TestWithParam<TrackingMode> {};

// The pieces, written on the second thread as they come, must give the bytes of the whole
// estimate written at once: the command and the simulator's reports write the same format.
TEST_P(EstimateWriterInMode, WritesTheBytesOfTheWholeEstimateFromPieces) {
  const TrackingMode mode = GetParam();
  const std::string dir = TempDir(TrackingModeName(mode));
  const TrackingEstimate whole = ReplayTracking(ShortSession(), mode);
  ASSERT_GT(whole.t_s.size(), 500u);
  WriteEstimate(dir + "/whole.tum", dir + "/whole.csv", whole, /*with_filter_files=*/true);

  size_t rows = 0, pieces = 0;
  OtsImuEkfCounters counters;
  {
    EstimateWriter writer(dir + "/pieces.tum", dir + "/pieces.csv", mode);
    // 97 rows: many pieces, none aligned with the 60 Hz frames.
    counters = ReplayTracking(ShortSession(), mode, 97, [&](TrackingEstimate& piece) {
      EXPECT_LE(piece.t_s.size(), 97u);
      EXPECT_EQ(piece.mode, mode);
      rows += piece.t_s.size();
      ++pieces;
      writer.Append(std::move(piece));
    });
    writer.Close(counters);
  }
  EXPECT_EQ(rows, whole.t_s.size());
  EXPECT_EQ(pieces, (rows + 96) / 97);
  EXPECT_EQ(counters.frames_fused, whole.counters.frames_fused);
  for (const char* suffix : kFiles) {
    EXPECT_EQ(ReadAll(dir + "/pieces" + suffix), ReadAll(dir + "/whole" + suffix)) << suffix;
  }
}

INSTANTIATE_TEST_SUITE_P(AllModes, EstimateWriterInMode,
                         ::testing::Values(TrackingMode::kTight, TrackingMode::kLoose,
                                           TrackingMode::kOtsOnly),
                         [](const ::testing::TestParamInfo<TrackingMode>& param) {
                           const std::string name = TrackingModeName(param.param);
                           return name == "ots-only" ? std::string("OtsOnly") : name;
                         });

TEST(EstimateWriter, ReplayToFilesWritesWhatTheCommandPrints) {
  const std::string dir = TempDir("to_files");
  const TrackingSession session = ShortSession();
  const TrackingEstimate whole = ReplayTracking(session, TrackingMode::kTight);
  const EstimateFilesSummary s =
      WriteEstimateFiles(TrackingMode::kTight, dir + "/e.tum", dir + "/e.csv",
                         ReplayInPieces(session, TrackingMode::kTight));
  EXPECT_EQ(s.rows, whole.t_s.size());
  EXPECT_EQ(s.t_first_s, whole.t_s.front());
  EXPECT_EQ(s.t_last_s, whole.t_s.back());
  EXPECT_EQ(s.counters.markers_used, whole.counters.markers_used);
  WriteEstimate(dir + "/w.tum", dir + "/w.csv", whole, /*with_filter_files=*/true);
  for (const char* suffix : kFiles) {
    EXPECT_EQ(ReadAll(dir + "/e" + suffix), ReadAll(dir + "/w" + suffix)) << suffix;
  }
}

TEST(EstimateWriter, WritesNothingWhenTheFilterNeverStarts) {
  const std::string dir = TempDir("never");
  TrackingSession blind = ShortSession();
  for (OtsFrame& f : blind.ots) f.num_markers = 0;
  const EstimateFilesSummary s =
      WriteEstimateFiles(TrackingMode::kTight, dir + "/e.tum", dir + "/e.csv",
                         ReplayInPieces(blind, TrackingMode::kTight));
  EXPECT_EQ(s.rows, 0u);
  EXPECT_EQ(s.counters.frames_fused, 0);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(EstimateWriter, AFileThatCannotBeOpenedIsNamed) {
  const std::string dir = TempDir("unopenable") + "/missing/folder";
  const std::string message = testing::InvalidArgumentMessage(
      [&] { EstimateWriter w(dir + "/e.tum", dir + "/e.csv", TrackingMode::kTight); });
  EXPECT_NE(message.find(dir + "/e.tum: cannot open for writing"), std::string::npos) << message;
}

}  // namespace
}  // namespace mocomp::io
