// Integrator orders: halving dt divides the global error by 2^p (Euler 1, AB2 2, AB3 3, RK4 4),
// on a harmonic oscillator y'' = -y carried in two states after the rigid body (exact: cos t, -sin t).
#include <gtest/gtest.h>

#include <cmath>

#include "fdmkit/dynamics/integrator.hpp"

namespace fdmkit {
namespace {

// A state of the rigid body and the two oscillator states y, y'.
constexpr int kY = State::kRigid;
State oscillator_state() {
  State x;
  x.x.resize(kY + 2, 0.0);
  return x;
}

double global_error(IntegratorKind kind, double dt, double T = 2.0) {
  Integrator integ(kind);
  State x = oscillator_state();
  x.x[kY] = 1.0;
  x.x[kY + 1] = 0.0;
  auto f = [](const State& s, double, State& d) {
    d.x.assign(s.x.size(), 0.0);
    d.x[kY] = s.x[kY + 1];
    d.x[kY + 1] = -s.x[kY];
  };
  const int n = static_cast<int>(std::llround(T / dt));
  for (int i = 0; i < n; ++i) integ.step(f, x, i * dt, dt);
  return std::hypot(x.x[kY] - std::cos(T), x.x[kY + 1] + std::sin(T));
}

void expect_order(IntegratorKind kind, double p, double dt0) {
  const double e1 = global_error(kind, dt0), e2 = global_error(kind, dt0 / 2), e3 = global_error(kind, dt0 / 4);
  const double r1 = e1 / e2, r2 = e2 / e3;
  EXPECT_NEAR(std::log2(r2), p, 0.1) << integrator_name(kind) << " ratios " << r1 << " " << r2;
}

TEST(IntegratorOrder, Euler) { expect_order(IntegratorKind::Euler, 1.0, 0.01); }
TEST(IntegratorOrder, AdamsBashforth2) { expect_order(IntegratorKind::AB2, 2.0, 0.01); }
TEST(IntegratorOrder, AdamsBashforth3) { expect_order(IntegratorKind::AB3, 3.0, 0.01); }
TEST(IntegratorOrder, RungeKutta4) { expect_order(IntegratorKind::RK4, 4.0, 0.05); }

TEST(IntegratorOrder, DormandPrinceMeetsItsTolerance) {
  for (double tol : {1e-6, 1e-9, 1e-12}) {
    Integrator integ(IntegratorKind::RK45, {tol, tol, 1e-12});
    State x = oscillator_state();
    x.x[kY] = 1.0;
    auto f = [](const State& s, double, State& d) {
      d.x.assign(s.x.size(), 0.0);
      d.x[kY] = s.x[kY + 1];
      d.x[kY + 1] = -s.x[kY];
    };
    for (int i = 0; i < 10; ++i) integ.step(f, x, i * 0.5, 0.5);  // output interval 0.5 s
    const double err = std::hypot(x.x[kY] - std::cos(5.0), x.x[kY + 1] + std::sin(5.0));
    EXPECT_LT(err, 100 * tol) << tol;
    EXPECT_GT(integ.stats().accepted, 10);  // it did subdivide the interval
  }
}

}  // namespace
}  // namespace fdmkit
