#ifndef MOCOMP_CORE_ANALOG_FORECASTER_H_
#define MOCOMP_CORE_ANALOG_FORECASTER_H_

#include <string>

#include <Eigen/Core>

namespace mocomp {

struct AnalogForecasterOptions {
  // The forecast is the distance-weighted mean of the displacements that followed this many
  // past states nearest to the present one.
  int neighbours = 8;
  // How many past states are kept (the oldest is replaced first): 1024 is 100 s of a 10 Hz
  // respiratory trace. The search visits all of them, so the cost per forecast grows with it.
  int library_size = 1024;
  bool IsValid(std::string* why) const;
};

// The method of analogues (a nearest-neighbour forecast in a delay embedding): breathing
// repeats itself, so the displacement that followed the past states most like the present one
// (the same last steps of the motion, all three axes) is a forecast of the coming one. It is
// not linear in the past steps: at 200 ms on the 21 shared traces it forecasts better than an
// RLS of the same steps, and the two err differently enough that their mean beats both
// (docs/prediction.md). The state is a feature vector of fixed dimension (MotionPredictor's
// steps, mm) and the displacement is in mm. Real-time: the library is allocated at
// construction, nothing after (a state is read in place: Eigen::Ref); no throw after
// construction.
class AnalogForecaster {
 public:
  // Throws std::invalid_argument for invalid options or a dimension below 1.
  AnalogForecaster(const AnalogForecasterOptions& options, int dimension);

  // Adds a past state x and the displacement that followed it (its truth, once known).
  // Ignored for a non-finite one or one of another dimension.
  void Learn(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Vector3d& displacement_mm);
  // The displacement forecast to follow state x; false (and *displacement_mm untouched) before
  // `neighbours` states have been learnt, or for a state of another dimension.
  bool Forecast(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Vector3d* displacement_mm) const;
  int size() const { return size_; }

 private:
  AnalogForecasterOptions options_;
  Eigen::MatrixXd states_;         // dimension x library_size, one state per column
  Eigen::Matrix3Xd displacements_;  // 3 x library_size
  int size_ = 0;
  int next_ = 0;  // the column the next state goes to
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_ANALOG_FORECASTER_H_
