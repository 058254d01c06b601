// The group camera's track: the subject inside the rectangle at every sample however fast it
// moves or spreads, a smooth size, and a viewer's growing run solved piece by piece the same as
// all at once.
#include <gtest/gtest.h>

#include <cmath>

#include "viz/camera_track.h"

namespace ambient::viz {
namespace {

// a pair of points that run apart, turn and come together again, sampled every 0.05 s
Extent boxAt(double t) {
  Extent e;
  const double spread = 1 + 4 * std::pow(std::sin(0.4 * t), 2);
  e.add(3 * std::cos(0.7 * t) - spread, 2 * t + 0.5 * std::sin(3 * t), 0.3);
  e.add(3 * std::cos(0.7 * t) + spread, 2 * t + spread, 0.3);
  return e;
}

TEST(CameraTrack, KeepsTheSubjectInsideAtEverySample) {
  CameraTrack track;
  for (int k = 0; k <= 400; ++k) track.add(0.05 * k, boxAt(0.05 * k));
  track.solve(1.0);
  double last_span = 0;
  for (int k = 0; k <= 400; ++k) {
    const Extent b = boxAt(0.05 * k);
    const WorldRect r = track.rect(0.05 * k, 16.0 / 9, 0.1, 1);
    EXPECT_LE(r.xmin, b.xmin) << "sample " << k;
    EXPECT_GE(r.xmax, b.xmax) << "sample " << k;
    EXPECT_LE(r.ymin, b.ymin) << "sample " << k;
    EXPECT_GE(r.ymax, b.ymax) << "sample " << k;
    // smooth zoom: a sample changes the height by a small fraction
    const double span = r.ymax - r.ymin;
    if (k > 0) {
      EXPECT_LT(std::abs(span - last_span), 0.05 * span) << "sample " << k;
    }
    last_span = span;
  }
}

TEST(CameraTrack, AGrowingRunSolvesAsAWholeOne) {
  CameraTrack whole, grown;
  for (int k = 0; k <= 300; ++k) {
    whole.add(0.05 * k, boxAt(0.05 * k));
    grown.add(0.05 * k, boxAt(0.05 * k));
    if (k % 7 == 0) grown.solve(0.8);
  }
  whole.solve(0.8);
  grown.solve(0.8);
  for (int k = 0; k <= 300; ++k) {
    const WorldRect a = whole.rect(0.05 * k, 1.5, 0.1, 1), b = grown.rect(0.05 * k, 1.5, 0.1, 1);
    EXPECT_EQ(a.xmin, b.xmin) << "sample " << k;
    EXPECT_EQ(a.ymax, b.ymax) << "sample " << k;
  }
}

TEST(CameraTrack, IsAFunctionOfTimeBetweenSamples) {
  CameraTrack track;
  for (int k = 0; k <= 100; ++k) track.add(0.1 * k, boxAt(0.1 * k));
  track.solve(0.5);
  // the same t gives the same rectangle; a time between samples lies between their rectangles
  const WorldRect a = track.rect(2.0, 1, 0.1, 1), b = track.rect(2.1, 1, 0.1, 1);
  const WorldRect m = track.rect(2.05, 1, 0.1, 1);
  EXPECT_EQ(track.rect(2.05, 1, 0.1, 1).xmin, m.xmin);
  EXPECT_GE(m.ymin, std::min(a.ymin, b.ymin));
  EXPECT_LE(m.ymin, std::max(a.ymin, b.ymin));
}

}  // namespace
}  // namespace ambient::viz
