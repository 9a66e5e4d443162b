#include "mocomp/core/analog_forecaster.h"

#include <cmath>

#include <gtest/gtest.h>

namespace mocomp {
namespace {

AnalogForecasterOptions With(int neighbours, int library_size) {
  AnalogForecasterOptions o;
  o.neighbours = neighbours;
  o.library_size = library_size;
  return o;
}

Eigen::VectorXd State(double a, double b) { return Eigen::Vector2d(a, b); }

TEST(AnalogForecaster, ForecastsWhatFollowedTheNearestPastState) {
  AnalogForecaster f(With(1, 16), 2);
  f.Learn(State(0.0, 0.0), Eigen::Vector3d(1.0, 0.0, 0.0));
  f.Learn(State(1.0, 0.0), Eigen::Vector3d(0.0, 2.0, 0.0));
  f.Learn(State(0.0, 1.0), Eigen::Vector3d(0.0, 0.0, 3.0));
  Eigen::Vector3d d;
  ASSERT_TRUE(f.Forecast(State(0.9, 0.1), &d));
  EXPECT_EQ(d, Eigen::Vector3d(0.0, 2.0, 0.0));
}

TEST(AnalogForecaster, WeighsTheNeighboursByTheirInverseSquaredDistance) {
  AnalogForecaster f(With(2, 16), 2);
  f.Learn(State(0.0, 0.0), Eigen::Vector3d(1.0, 0.0, 0.0));
  f.Learn(State(1.0, 0.0), Eigen::Vector3d(0.0, 1.0, 0.0));
  f.Learn(State(10.0, 0.0), Eigen::Vector3d(0.0, 0.0, 100.0));  // too far to be a neighbour
  Eigen::Vector3d d;
  // 0.25 from the first state, 0.75 from the second: squared distances 1/16 and 9/16, weights
  // 9 : 1 (the floor of 1e-4 mm^2 aside).
  ASSERT_TRUE(f.Forecast(State(0.25, 0.0), &d));
  EXPECT_NEAR(d.x(), 0.9, 1e-3);
  EXPECT_NEAR(d.y(), 0.1, 1e-3);
  EXPECT_EQ(d.z(), 0.0);
}

TEST(AnalogForecaster, ReplacesTheOldestStateWhenTheLibraryIsFull) {
  AnalogForecaster f(With(1, 2), 2);
  f.Learn(State(0.0, 0.0), Eigen::Vector3d(1.0, 0.0, 0.0));
  f.Learn(State(5.0, 0.0), Eigen::Vector3d(2.0, 0.0, 0.0));
  f.Learn(State(9.0, 0.0), Eigen::Vector3d(3.0, 0.0, 0.0));  // replaces the first
  EXPECT_EQ(f.size(), 2);
  Eigen::Vector3d d;
  ASSERT_TRUE(f.Forecast(State(0.0, 0.0), &d));
  EXPECT_EQ(d.x(), 2.0);
}

TEST(AnalogForecaster, ForecastsNothingBeforeItHasItsNeighboursOrFromABadState) {
  AnalogForecaster f(With(2, 16), 2);
  f.Learn(State(0.0, 0.0), Eigen::Vector3d(1.0, 0.0, 0.0));
  Eigen::Vector3d d(7.0, 7.0, 7.0);
  EXPECT_FALSE(f.Forecast(State(0.0, 0.0), &d));
  f.Learn(State(std::nan(""), 0.0), Eigen::Vector3d(1.0, 0.0, 0.0));  // ignored
  f.Learn(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(1.0, 0.0, 0.0));  // another dimension
  EXPECT_EQ(f.size(), 1);
  f.Learn(State(1.0, 0.0), Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_FALSE(f.Forecast(Eigen::Vector3d(0.0, 0.0, 0.0), &d));
  EXPECT_FALSE(f.Forecast(State(std::nan(""), 0.0), &d));
  EXPECT_EQ(d, Eigen::Vector3d(7.0, 7.0, 7.0));
  EXPECT_TRUE(f.Forecast(State(0.0, 0.0), &d));
}

TEST(AnalogForecasterOptions, RejectsWhatCannotWork) {
  EXPECT_FALSE(With(0, 16).IsValid(nullptr));
  EXPECT_FALSE(With(65, 1024).IsValid(nullptr));
  EXPECT_FALSE(With(8, 4).IsValid(nullptr));
  EXPECT_THROW(AnalogForecaster(With(8, 4), 2), std::invalid_argument);
  EXPECT_THROW(AnalogForecaster(With(1, 4), 0), std::invalid_argument);
}

}  // namespace
}  // namespace mocomp
