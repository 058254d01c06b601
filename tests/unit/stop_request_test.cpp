// The stop request (sim/stop.h): the integrator and the parallel loop end on it by throwing
// Stopped, between steps and between indices; without a request nothing changes.
#include <gtest/gtest.h>

#include <atomic>
#include <csignal>

#include "sim/integrator.h"
#include "sim/parallel.h"
#include "sim/stop.h"

using namespace ambient::sim;

namespace {

// each test starts and ends without a request (the flag is process-wide)
class StopRequestTest : public ::testing::Test {
 protected:
  void SetUp() override { clearStopRequest(); }
  void TearDown() override { clearStopRequest(); }
};

// y' = -y from y(0) = 1, counting right-hand-side calls
DormandPrince decay(std::atomic<long>& calls) {
  return DormandPrince([&calls](double, const Eigen::VectorXd& y, Eigen::VectorXd& dy) {
    ++calls;
    dy = -y;
  });
}

}  // namespace

TEST_F(StopRequestTest, FirstSignalIsKeptAndReported) {
  EXPECT_FALSE(stopRequested());
  EXPECT_EQ(requestStop(SIGTERM), 0);
  EXPECT_EQ(requestStop(SIGINT), SIGTERM);  // a second request says there was one
  EXPECT_TRUE(stopRequested());
  EXPECT_EQ(stopSignal(), SIGTERM);
  try {
    throwIfStopRequested();
    FAIL() << "expected Stopped";
  } catch (const Stopped& e) {
    EXPECT_EQ(e.signal(), SIGTERM);
  }
}

TEST_F(StopRequestTest, IntegratorStopsBetweenStepsMidRun) {
  std::atomic<long> calls{0};
  DormandPrince dp([&calls](double, const Eigen::VectorXd& y, Eigen::VectorXd& dy) {
    // the request arrives during the run, as from a signal handler on another thread
    if (++calls == 200) requestStop(SIGINT);
    dy = -y;
  }, IntegratorOptions{1e-12, 1e-14});
  dp.reset(0.0, Eigen::VectorXd::Ones(1));
  Eigen::VectorXd y(1);
  EXPECT_THROW(dp.advanceTo(1e6, y), Stopped);
  // it stopped within one step (7 evaluations) of the request, long before the end
  EXPECT_LT(calls.load(), 200 + 8);
  EXPECT_LT(dp.time(), 1e6);
  EXPECT_TRUE(dp.status().ok);  // a stop is not a failure
}

TEST_F(StopRequestTest, IntegratorRunsNormallyWithoutRequest) {
  std::atomic<long> calls{0};
  DormandPrince dp = decay(calls);
  dp.reset(0.0, Eigen::VectorXd::Ones(1));
  Eigen::VectorXd y(1);
  ASSERT_TRUE(dp.advanceTo(2.0, y));
  EXPECT_NEAR(y[0], std::exp(-2.0), 1e-7);
  requestStop(SIGINT);
  EXPECT_THROW(dp.advanceTo(2.0, y), Stopped);  // even a call with no step left to take
}

TEST_F(StopRequestTest, ParallelForStartsNoIndexAfterARequest) {
  constexpr int kN = 1000;
  std::atomic<int> started{0};
  EXPECT_THROW(parallelFor(kN, 2,
                           [&](int i) {
                             ++started;
                             if (i == 10) requestStop(SIGTERM);
                           }),
               Stopped);
  // index 10 and at most the one the other thread had already begun
  EXPECT_LE(started.load(), 12);
  EXPECT_GE(started.load(), 11);
}
