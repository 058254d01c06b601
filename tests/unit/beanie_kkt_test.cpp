// Beanie KKT solve: the public reference values, the reduced constants, no allocation per call.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>

#include "sim/beanie_momenta.h"
#include "sim/beanie_system.h"

using namespace ambient::sim;

namespace {

// global allocation counter, to check that the right-hand side never allocates
std::atomic<long> g_allocations{0};

BeanieSystemSpec unitySpec() {
  BeanieSystemSpec s;
  s.beanies.resize(1);
  s.starts.resize(1);
  return s;
}

}  // namespace

// Eigen allocates with std::malloc, not operator new, so count malloc itself (glibc lets an
// executable replace it; __libc_malloc is the real allocator). Under the sanitizers ASan owns
// malloc and a second replacement crashes at start, so the counting test is skipped there.
#ifndef AMBIENT_SANITIZE
extern "C" void* __libc_malloc(std::size_t n);
extern "C" void* malloc(std::size_t n) {
  ++g_allocations;
  return __libc_malloc(n);
}
#endif

TEST(BeanieKkt, PublicReferenceValues) {
  const BeanieSystem sys(unitySpec());
  Eigen::VectorXd y(12);
  y << 0, 0, 0.3, 0.8, 0, 0, 0.23437449231957264, 0.5958763272273389, 0.5, -0.7, 0.3, -0.2;
  const KktSolution s = sys.solve(0.0, y);
  const double qdd[6] = {-0.19701347110755973, 0.6368909927504041, 0.4666666666666668,
                         -1.2666666666666668, 0.09850673555377987, -0.31844549637520203};
  ASSERT_EQ(s.qdd.size(), 6);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(s.qdd[i], qdd[i], 1e-12) << "q̈[" << i << "]";
  ASSERT_EQ(s.lambda.size(), 1);
  EXPECT_NEAR(s.lambda[0], 1.0 / 3, 1e-12);
  EXPECT_EQ(s.mu.size(), 0);
  EXPECT_NEAR(sys.diagnostics(0.0, y).energy, 0.7511370822504041, 1e-12);
}

TEST(BeanieKkt, RhsMatchesSolveAndSatisfiesTheWheelAtAccelerationLevel) {
  // a generic two-beanie state on a tethered platform
  BeanieSystemSpec spec;
  spec.platform.drive = PlatformDrive::Tethered;
  spec.platform.K = 2;
  spec.platform.c = 0.3;
  spec.beanies = {{1.2, 0.7, 0.9, 0.8, 1.5}, {0.8, 1.1, 0.5, 1.3, 0.6}};
  spec.starts.resize(2);
  const BeanieSystem sys(spec);
  Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(20, -0.9, 1.1);
  Eigen::VectorXd dy(20);
  sys.rhs(0.4, y, dy);
  const KktSolution s = sys.solve(0.4, y);
  EXPECT_TRUE(dy.head(10).isApprox(y.tail(10)));
  EXPECT_TRUE(dy.tail(10).isApprox(s.qdd));
  // d/dt of each wheel constraint: A q̈ + Ȧ q̇ = 0
  for (int i = 0; i < 2; ++i) {
    const double th = y[4 * i + 2], thd = y[10 + 4 * i + 2];
    const double xd = y[10 + 4 * i], yd = y[10 + 4 * i + 1];
    const double acc = -s.qdd[4 * i] * std::sin(th) + s.qdd[4 * i + 1] * std::cos(th) -
                       spec.beanies[i].a * s.qdd[4 * i + 2] -
                       thd * (xd * std::cos(th) + yd * std::sin(th));
    EXPECT_NEAR(acc, 0.0, 1e-12);
  }
}

TEST(BeanieKkt, ReducedConstantsForUnity) {
  const ReducedConstants r = reducedConstants(BeanieParams{}, 1.0);
  EXPECT_DOUBLE_EQ(r.d, 5.0);
  EXPECT_DOUBLE_EQ(r.D, 3.0);
  const ReducedConstants h = reducedConstants(BeanieParams{2, 0.5, 3, 0.25, 1}, 4.0);
  EXPECT_DOUBLE_EQ(h.d, 2 * 3.5 + 4 * (2 * 0.0625 + 3.5));
  EXPECT_DOUBLE_EQ(h.D, 0.5 * (2 * 4 * 0.0625 + 3 * 6));
}

TEST(BeanieKkt, RhsDoesNotAllocate) {
#ifdef AMBIENT_SANITIZE
  GTEST_SKIP() << "counts allocations by replacing malloc, which AddressSanitizer owns";
#endif
  for (PlatformDrive drive : {PlatformDrive::Free, PlatformDrive::Servo, PlatformDrive::Holonomic,
                              PlatformDrive::Accel, PlatformDrive::Tethered}) {
    BeanieSystemSpec spec = unitySpec();
    spec.platform.drive = drive;
    spec.beanies.resize(2);
    spec.starts.resize(2);
    const BeanieSystem sys(spec);
    Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(sys.dim(), -0.5, 0.7);
    Eigen::VectorXd dy(sys.dim());
    sys.rhs(0.0, y, dy);
    const long before = g_allocations.load();
    for (int k = 0; k < 100; ++k) sys.rhs(0.01 * k, y, dy);
    EXPECT_EQ(g_allocations.load() - before, 0) << "drive " << static_cast<int>(drive);
    EXPECT_TRUE(dy.allFinite());
  }
  // the counter itself works: solve() returns fresh vectors
  const BeanieSystem sys(unitySpec());
  const long before = g_allocations.load();
  const KktSolution s = sys.solve(0.0, Eigen::VectorXd::Zero(sys.dim()));
  EXPECT_GT(g_allocations.load() - before, 0);
}
