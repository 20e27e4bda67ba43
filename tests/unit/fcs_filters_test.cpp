// FCS filters, integrators and pid against independent oracles: the bilinear (Tustin)
// substitution s = (2/dt)(z-1)/(z+1) worked out here from each transfer function's polynomials
// (not JSBSim's hand-written coefficients), the continuous step and ramp responses in closed form
// (within the discretisation error), and hand-computed pid sequences.
#include <gtest/gtest.h>

#include <cmath>

#include "support/fcs_builder.hpp"

namespace fdmkit {
namespace {

using test::FcsBuilder;

// The Tustin recurrence of (n2 s^2 + n1 s + n0) / (d2 s^2 + d1 s + d0) on input u (zero initial
// conditions): both polynomials times (z+1)^order after the substitution, read as a difference
// equation in z^-1.
std::vector<double> tustin(const std::array<double, 3>& n, const std::array<double, 3>& d, double dt,
                           const std::vector<double>& u) {
  const double K = 2.0 / dt;
  std::array<double, 3> N{}, D{};
  const bool second = n[0] != 0.0 || d[0] != 0.0;
  auto map = [&](const std::array<double, 3>& p, std::array<double, 3>& q) {
    if (second) {
      q = {p[0] * K * K + p[1] * K + p[2], -2.0 * p[0] * K * K + 2.0 * p[2], p[0] * K * K - p[1] * K + p[2]};
    } else {
      q = {p[1] * K + p[2], -p[1] * K + p[2], 0.0};
    }
  };
  map(n, N);
  map(d, D);
  std::vector<double> y(u.size(), 0.0);
  for (std::size_t k = 0; k < u.size(); ++k) {
    auto U = [&](std::size_t j) { return k >= j ? u[k - j] : 0.0; };
    auto Y = [&](std::size_t j) { return k >= j ? y[k - j] : 0.0; };
    y[k] = (N[0] * U(0) + N[1] * U(1) + N[2] * U(2) - D[1] * Y(1) - D[2] * Y(2)) / D[0];
  }
  return y;
}

struct FilterCase {
  FcsKind kind;
  std::array<double, 6> c;
  std::array<double, 3> num, den;  // s^2, s, 1
};

// Runs a filter on the input sequence u (u[0] is what the first frame sees) and returns its outputs.
std::vector<double> run_filter(const FilterCase& fc, double dt, const std::vector<double>& u) {
  FcsBuilder b;
  const int x = b.signal("x");
  const int f = b.add(fc.kind, "f", {{x, false}});
  for (std::size_t i = 0; i < 6; ++i)
    if (fc.c[i] != 0.0) b.at(f).c[i] = b.number(fc.c[i]);
  b.done(dt);
  std::vector<double> y;
  for (double v : u) {
    b[x] = v;
    b.run();
    y.push_back(b.out(f));
  }
  return y;
}

const FilterCase kLag{FcsKind::Lag, {2.0}, {0, 0, 2.0}, {0, 1, 2.0}};
const FilterCase kLeadLag{FcsKind::LeadLag, {0.5, 1.0, 0.25, 2.0}, {0, 0.5, 1.0}, {0, 0.25, 2.0}};
const FilterCase kWashout{FcsKind::Washout, {1.5}, {0, 1, 0}, {0, 1, 1.5}};
// w = 4 rad/s, zeta = 0.3, unit DC gain: 16 / (s^2 + 2.4 s + 16).
const FilterCase kSecond{FcsKind::SecondOrder, {0, 0, 16.0, 1.0, 2.4, 16.0}, {0, 0, 16.0}, {1.0, 2.4, 16.0}};

TEST(FcsFilters, EachFilterIsTheTustinDifferenceEquationOfItsTransferFunction) {
  const double dt = 0.02;
  std::vector<double> u;
  for (int k = 0; k < 300; ++k) u.push_back(k == 0 ? 0.0 : std::sin(0.05 * k) + (k > 100 ? 1.0 : 0.0));
  for (const FilterCase& fc : {kLag, kLeadLag, kWashout, kSecond}) {
    // JSBSim's first frame outputs zero and remembers a zero input (FGFilter::Run, Initialize).
    std::vector<double> seen = u;
    seen[0] = 0.0;
    const std::vector<double> want = tustin(fc.num, fc.den, dt, seen);
    const std::vector<double> got = run_filter(fc, dt, u);
    for (std::size_t k = 0; k < u.size(); ++k) ASSERT_NEAR(got[k], want[k], 1e-12) << "kind " << int(fc.kind) << " frame " << k;
  }
}

// The continuous responses to a unit step; the sampled step (0 at frame 0, 1 from frame 1, linear
// in between for Tustin's trapezoid) is the continuous step at t = dt/2.
TEST(FcsFilters, StepResponsesFollowTheContinuousSolutionWithinTheDiscretisationError) {
  const double dt = 0.01;
  const int n = 400;
  std::vector<double> u(n, 1.0);
  struct Expect {
    FilterCase fc;
    double (*y)(double);
  };
  const Expect cases[] = {
      {kLag, [](double t) { return 1.0 - std::exp(-2.0 * t); }},
      {kLeadLag, [](double t) { return 0.5 + (2.0 - 0.5) * std::exp(-8.0 * t); }},  // c2/c4 + (c1/c3 - c2/c4) e^{-c4 t/c3}
      {kWashout, [](double t) { return std::exp(-1.5 * t); }},
      {kSecond, [](double t) {
         const double w = 4.0, z = 0.3, wd = w * std::sqrt(1 - z * z);
         return 1.0 - std::exp(-z * w * t) * (std::cos(wd * t) + z / std::sqrt(1 - z * z) * std::sin(wd * t));
       }},
  };
  for (const Expect& e : cases) {
    const std::vector<double> y = run_filter(e.fc, dt, u);
    // Tustin's error on a mode of rate p is about (p dt)^2 / 12 relative; the fastest mode here
    // (the lead-lag's 8/s) gives 5e-4 of its 1.5 amplitude: 1e-3 bounds every case.
    for (int k = 2; k < n; ++k) EXPECT_NEAR(y[static_cast<std::size_t>(k)], e.y((k - 0.5) * dt), 1e-3) << int(e.fc.kind) << " frame " << k;
  }
}

TEST(FcsFilters, LagRampResponseLagsByItsTimeConstant) {
  // c1/(s+c1) on a ramp t: y = t - (1 - e^{-c1 t}) / c1; the sampled ramp seen from frame 1 is
  // the continuous one (zero at frame 0, which the filter ignores).
  const double dt = 0.005, c1 = 2.0;
  std::vector<double> u;
  for (int k = 0; k < 1000; ++k) u.push_back(k * dt);
  const std::vector<double> y = run_filter(kLag, dt, u);
  for (int k = 1; k < 1000; ++k) {
    const double t = k * dt;
    EXPECT_NEAR(y[static_cast<std::size_t>(k)], t - (1.0 - std::exp(-c1 * t)) / c1, 1e-5) << k;
  }
}

TEST(FcsFilters, CoefficientsFromASignalFollowItWhenItChanges) {
  FcsBuilder b;
  const int x = b.signal("x", 1.0);
  const int c1 = b.signal("c1", 2.0);  // not constant: recomputed each frame
  const int f = b.add(FcsKind::Lag, "f", {{x, false}});
  b.at(f).c[0] = c1;
  b.done(0.01);
  EXPECT_TRUE(b.at(f).coef_dynamic);
  b.run();
  b.run();
  const double y1 = b.out(f);
  b[c1] = 10.0;
  b.run();
  const auto k = fcs_filter_coefficients(FcsKind::Lag, std::array<double, 6>{10.0}.data(), 0.01);
  EXPECT_DOUBLE_EQ(b.out(f), (1.0 + 1.0) * k[0] + y1 * k[1]);
}

// --- pid and integrator ---

std::vector<double> run_pid(FcsIntegration integ, double kp, double ki, double kd, const std::vector<double>& e,
                            double dt, const std::vector<double>& trigger = {}) {
  FcsBuilder b;
  const int x = b.signal("e");
  const int tr = b.signal("trigger");
  const int p = b.add(FcsKind::Pid, "pid", {{x, false}});
  b.at(p).kp = b.number(kp);
  b.at(p).ki = b.number(ki);
  b.at(p).kd = b.number(kd);
  b.at(p).integration = integ;
  b.at(p).trigger = tr;
  b.done(dt);
  std::vector<double> y;
  for (std::size_t k = 0; k < e.size(); ++k) {
    b[x] = e[k];
    b[tr] = k < trigger.size() ? trigger[k] : 0.0;
    b.run();
    y.push_back(b.out(p));
  }
  return y;
}

TEST(FcsPid, EachIntegratorTypeMatchesAHandComputedSequence) {
  // Inputs 1, 2, 4 with ki = 1 and dt = 0.1 (kp = kd = 0), the integral after each frame:
  //  rect: 0.1 * (1, 2, 4) summed             = 0.1, 0.3, 0.7
  //  trap: 0.1 * (0.5, 1.5, 3) summed         = 0.05, 0.2, 0.5
  //  ab2:  0.1 * (1.5, 2.5, 5) summed         = 0.15, 0.4, 0.9
  //  ab3:  0.1 * (23, 30, 65) / 12 summed     = 0.191667, 0.441667, 0.983333
  const std::vector<double> e{1, 2, 4};
  struct Row {
    FcsIntegration t;
    std::array<double, 3> want;
  };
  const Row rows[] = {{FcsIntegration::Rect, {0.1, 0.3, 0.7}},
                      {FcsIntegration::Trap, {0.05, 0.2, 0.5}},
                      {FcsIntegration::AB2, {0.15, 0.4, 0.9}},
                      {FcsIntegration::AB3, {2.3 / 12, 5.3 / 12, 11.8 / 12}}};
  for (const Row& r : rows) {
    const auto y = run_pid(r.t, 0.0, 1.0, 0.0, e, 0.1);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(y[static_cast<std::size_t>(k)], r.want[static_cast<std::size_t>(k)], 1e-12) << int(r.t) << " " << k;
  }
}

TEST(FcsPid, ProportionalAndDerivativeTermsAndTheTrigger) {
  // kp 2, kd 0.5, rect ki 1, dt 0.1: out = 2 e + I + 0.5 (e - e_prev) / 0.1.
  const auto y = run_pid(FcsIntegration::Rect, 2.0, 1.0, 0.5, {1, 3, 3, 3, 3}, 0.1, {0, 0, 1, -1, 0});
  EXPECT_NEAR(y[0], 2 + 0.1 + 0.5 * 10, 1e-12);        // d from a zero previous input
  EXPECT_NEAR(y[1], 6 + 0.4 + 0.5 * 20, 1e-12);
  EXPECT_NEAR(y[2], 6 + 0.4, 1e-12);                   // trigger 1: the integral holds
  EXPECT_NEAR(y[3], 6 + 0.0, 1e-12);                   // trigger < 0: reset to zero
  EXPECT_NEAR(y[4], 6 + 0.3, 1e-12);                   // integrating again
}

TEST(FcsPid, IntegratorIsATrapezoidalPidOnC1) {
  FcsBuilder b;
  const int x = b.signal("x", 2.0);
  const int i = b.add(FcsKind::Integrator, "i", {{x, false}});
  b.at(i).ki = b.number(3.0);
  b.done(0.1);
  b.run();  // 3 * 0.1 * 0.5 * (2 + 0)
  EXPECT_NEAR(b.out(i), 0.3, 1e-12);
  b.run();  // + 3 * 0.1 * 2
  EXPECT_NEAR(b.out(i), 0.9, 1e-12);
}

TEST(FcsChannels, ARateTwoChannelRunsEverySecondFrameWithTwiceTheFrameTime) {
  FcsBuilder b;
  const int x = b.signal("x", 1.0);
  const int i = b.add(FcsKind::Pid, "i", {{x, false}});
  b.at(i).ki = b.number(1.0);
  b.at(i).integration = FcsIntegration::Rect;
  b.f.channels.push_back(FcsChannel{"slow", 0, 1, 2, -1, -1});
  b.done(0.01);
  b.run();
  EXPECT_EQ(b.out(i), 0.0);  // JSBSim's first frame of a rate-2 channel counts 1 of 2
  b.run();
  EXPECT_NEAR(b.out(i), 0.02, 1e-15);
  b.run();
  EXPECT_NEAR(b.out(i), 0.02, 1e-15);
  b.run();
  EXPECT_NEAR(b.out(i), 0.04, 1e-15);
}

}  // namespace
}  // namespace fdmkit
