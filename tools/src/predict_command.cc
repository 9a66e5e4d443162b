#include "predict_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "mocomp/core/check.h"
#include "mocomp/core/motion_predictor.h"
#include "mocomp/io/csv_writer.h"
#include "mocomp/io/respiratory_trace.h"

namespace mocomp::tools {

void AddPredictCommand(CLI::App& app) {
  struct Args {
    std::string trace, out, method = "blend";
    double horizon_s = 0.1;
    int order = MotionPredictorOptions().order;
    bool per_axis = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "predict",
      "Predict a respiratory trace a horizon ahead, from the samples up to each instant only");
  cmd->add_option("--trace", a->trace,
                  "A respiratory trace (Frame;Timestamp;x;y;z, mm; time = Frame / 60 s)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--horizon", a->horizon_s, "How far ahead, s")
      ->check(CLI::Range(0.0, 9.99))
      ->capture_default_str();
  cmd->add_option("--out", a->out, "The predictions as CSV: t_s,x_mm,y_mm,z_mm")->required();
  cmd->add_option("--method", a->method, PredictionMethodNames())
      ->check(CLI::Validator(
          [](std::string& name) {
            PredictionMethod m;
            return ParsePredictionMethod(name, &m)
                       ? std::string()
                       : name + " is not one of " + PredictionMethodNames();
          },
          "METHOD"))
      ->capture_default_str();
  cmd->add_option("--order", a->order, "Past steps the linear predictors see")
      ->check(CLI::Range(1, MotionPredictorOptions::kMaxOrder))
      ->capture_default_str();
  cmd->add_flag("--rls-per-axis", a->per_axis,
                "RLS (and the blend's) regress each axis on its own steps only, not on those of "
                "all three axes");
  cmd->callback([a]() {
    const io::Trace trace = io::ReadRespiratoryTrace(a->trace);
    MotionPredictorOptions o;
    ParsePredictionMethod(a->method, &o.method);
    o.horizon_s = a->horizon_s;
    o.order = a->order;
    o.rls_cross_axis = !a->per_axis;
    MotionPredictor predictor(o);
    const std::filesystem::path out(a->out);
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
    io::CsvWriter csv(a->out, {"t_s", "x_mm", "y_mm", "z_mm"});
    int64_t skipped = 0;
    for (size_t k = 0; k < trace.t_s.size(); ++k) {
      if (!predictor.Add(trace.t_s[k], trace.p_m[k])) {
        ++skipped;  // not after the last sample, or not finite: no prediction from it
        continue;
      }
      const Eigen::Vector3d p_mm = 1e3 * predictor.Predict();
      csv.Row({trace.t_s[k] + o.horizon_s, p_mm.x(), p_mm.y(), p_mm.z()});
    }
    csv.Close();
    std::cout << "mocomp predict: " << trace.t_s.size() - static_cast<size_t>(skipped)
              << " predictions " << o.horizon_s * 1e3 << " ms ahead (" << a->method << ") in "
              << a->out;
    if (skipped > 0) std::cout << "; " << skipped << " samples skipped (time not increasing)";
    std::cout << "\n";
  });
}

}  // namespace mocomp::tools
