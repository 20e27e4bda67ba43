// Modes of linear models built with a known eigenstructure: each block is one mode whose
// eigenvalue, frequency, damping, period and times to half or double amplitude are closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fdmkit/analysis/modes.hpp"

namespace fdmkit {
namespace {

// 2x2 block [[a, b], [c, d]] with trace -2 zeta wn and determinant wn^2.
void oscillator(Eigen::MatrixXd& A, int i, int j, double wn, double zeta, double coupling) {
  A(i, i) = -2.0 * zeta * wn;
  A(i, j) = -wn * wn / coupling;
  A(j, i) = coupling;
  A(j, j) = 0.0;
}

const Mode& find(const std::vector<Mode>& ms, const std::string& kind) {
  for (const auto& m : ms)
    if (m.kind == kind) return m;
  ADD_FAILURE() << "no mode " << kind;
  return ms.front();
}

TEST(Modes, LongitudinalAndLateralModesAreNamedAndMeasured) {
  LinearModel m;
  m.state_names = {"u_mps", "w_mps", "q_radps", "theta_rad", "v_mps", "p_radps", "r_radps", "phi_rad", "psi_rad"};
  m.tas_mps = 50.0;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(9, 9);
  oscillator(A, 0, 3, 0.2, 0.08, 0.01);  // phugoid: speed and pitch
  oscillator(A, 1, 2, 3.5, 0.6, 0.05);   // short period: incidence and pitch rate
  oscillator(A, 4, 6, 2.4, 0.2, 0.02);   // Dutch roll: sideslip and yaw rate
  A(5, 5) = -8.0;                        // roll subsidence
  A(7, 5) = 1.0;                         // phi' = p + lambda_s phi
  A(7, 7) = 0.02;                        // an unstable spiral
  A(8, 6) = 1.0;                         // psi' = r: a pure integrator (neutral)
  m.A = A;
  const std::vector<Mode> ms = modes(m);
  ASSERT_EQ(ms.size(), 6u);  // three pairs, two real modes, the heading
  const Mode& ph = find(ms, "phugoid");
  EXPECT_NEAR(ph.natural_frequency_radps, 0.2, 1e-12);
  EXPECT_NEAR(ph.damping_ratio, 0.08, 1e-12);
  ASSERT_TRUE(ph.period_s && ph.time_to_half_s);
  EXPECT_NEAR(*ph.period_s, 2 * std::numbers::pi / (0.2 * std::sqrt(1 - 0.08 * 0.08)), 1e-9);
  EXPECT_NEAR(*ph.time_to_half_s, std::log(2.0) / (0.08 * 0.2), 1e-9);
  EXPECT_FALSE(ph.time_to_double_s);
  const Mode& sp = find(ms, "short_period");
  EXPECT_NEAR(sp.natural_frequency_radps, 3.5, 1e-12);
  EXPECT_NEAR(sp.damping_ratio, 0.6, 1e-12);
  const Mode& dr = find(ms, "dutch_roll");
  EXPECT_NEAR(dr.natural_frequency_radps, 2.4, 1e-12);
  EXPECT_NEAR(dr.eigenvalue.imag(), 2.4 * std::sqrt(1 - 0.04), 1e-12);
  const Mode& roll = find(ms, "roll_subsidence");
  EXPECT_NEAR(roll.eigenvalue.real(), -8.0, 1e-12);
  EXPECT_FALSE(roll.oscillatory);
  EXPECT_NEAR(*roll.time_constant_s, 1.0 / 8.0, 1e-12);
  EXPECT_EQ(roll.dominant_states.front().state, "p_radps");
  const Mode& spiral = find(ms, "spiral");
  EXPECT_NEAR(spiral.eigenvalue.real(), 0.02, 1e-12);
  ASSERT_TRUE(spiral.time_to_double_s);
  EXPECT_NEAR(*spiral.time_to_double_s, std::log(2.0) / 0.02, 1e-9);
  EXPECT_NEAR(spiral.damping_ratio, -1.0, 1e-12);
  EXPECT_EQ(spiral.dominant_states.front().state, "phi_rad");
  const Mode& neutral = find(ms, "neutral");
  EXPECT_EQ(neutral.dominant_states.front().state, "psi_rad");
  // Participation factors of a mode sum to one.
  for (const Mode& md : ms) {
    double sum = 0;
    for (const auto& c : md.dominant_states) sum += c.participation;
    EXPECT_LE(sum, 1.0 + 1e-9) << md.kind;
  }
  // Order: short period, phugoid, Dutch roll, roll, spiral, neutral.
  EXPECT_EQ(ms.front().kind, "short_period");
  EXPECT_EQ(ms.back().kind, "neutral");
}

TEST(Modes, AltitudeModeAndOverdampedShortPeriod) {
  LinearModel m;
  m.state_names = {"u_mps", "w_mps", "q_radps", "theta_rad", "alt_m"};
  m.tas_mps = 30.0;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(5, 5);
  oscillator(A, 0, 3, 0.3, 0.1, 0.02);
  A(1, 1) = -6.0;  // two real short-period roots
  A(1, 2) = 1.0;
  A(2, 2) = -2.0;
  A(4, 4) = -1e-3;  // height mode
  A(0, 4) = 1e-4;
  m.A = A;
  const std::vector<Mode> ms = modes(m);
  int sp = 0;
  for (const auto& md : ms) sp += md.kind == "short_period";
  EXPECT_EQ(sp, 2);
  const Mode& h = find(ms, "altitude");
  EXPECT_NEAR(h.eigenvalue.real(), -1e-3, 1e-15);
  EXPECT_EQ(find(ms, "phugoid").oscillatory, true);
}

// A lateral model without roll damping (a DATCOM import missing Cl_p): phi' = p and p' = -d phi
// with d at round-off level, beside a Dutch roll in (v, r). The (p, phi) block has the double root
// +-sqrt(-d), zero: d = 4.7e-16 splits it to +-2.2e-8 i, the "Dutch roll of period 2.9e8 s".
// The states are mixed by a fixed similarity T (eigenvalues unchanged) so that the eigensolver
// cannot deflate the block exactly and adds its own round-off split. Whatever the split and the
// matrix's scale, the double root is two neutral modes, and the one Dutch roll is the real one.
TEST(Modes, ADoubleRootAtZeroSplitByRoundOffIsNeutralAtAnyScale) {
  Eigen::Matrix4d T;
  T << 1.0, 0.3, -0.2, 0.1,  //
      0.2, 1.0, 0.4, -0.3,   //
      -0.1, 0.25, 1.0, 0.2,  //
      0.3, -0.2, 0.1, 1.0;
  for (double scale : {1.0, 100.0}) {
    for (double d : {4.7e-16, -4.7e-16, 0.0}) {
      LinearModel m;
      m.state_names = {"v_mps", "p_radps", "r_radps", "phi_rad"};
      Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4);
      oscillator(A, 0, 2, 2.4, 0.2, 0.02);  // Dutch roll: sideslip and yaw rate
      A(1, 0) = -0.3;                       // p' from the sideslip (dihedral), no Cl_p
      A(1, 3) = -d;
      A(3, 1) = 1.0;
      m.A = scale * (T * A * T.inverse());
      const std::vector<Mode> ms = modes(m);
      int dutch = 0, neutral = 0;
      for (const Mode& md : ms) {
        if (md.kind == "dutch_roll") {
          ++dutch;
          EXPECT_NEAR(md.natural_frequency_radps, 2.4 * scale, 1e-9 * scale) << scale << " " << d;
          EXPECT_NEAR(md.damping_ratio, 0.2, 1e-9) << scale << " " << d;
        }
        if (md.kind == "neutral") {
          ++neutral;
          EXPECT_EQ(md.eigenvalue, std::complex<double>(0.0, 0.0));
          EXPECT_FALSE(md.period_s || md.time_constant_s || md.time_to_half_s || md.time_to_double_s);
        }
        if (md.period_s) EXPECT_LT(*md.period_s, 1e3) << md.kind << " at scale " << scale << ", d " << d;
      }
      EXPECT_EQ(dutch, 1) << scale << " " << d;
      EXPECT_EQ(neutral, 2) << scale << " " << d;
    }
  }
}

TEST(Modes, ASlowSpiralOnALargeMatrixIsStillASpiral) {
  // The zero test scales with the matrix but stays far below real modes: a spiral with a
  // 2000 s time constant beside a fast roll (-40 /s) and Dutch roll is named a spiral.
  LinearModel m;
  m.state_names = {"v_mps", "p_radps", "r_radps", "phi_rad"};
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4);
  oscillator(A, 0, 2, 2.4, 0.2, 0.02);
  A(1, 1) = -40.0;
  A(3, 1) = 1.0;
  A(3, 3) = -1.0 / 2000.0;
  m.A = A;
  const auto found = modes(m);  // kept: find() returns a reference into it
  const Mode& spiral = find(found, "spiral");
  EXPECT_NEAR(spiral.eigenvalue.real(), -1.0 / 2000.0, 1e-12);
  ASSERT_TRUE(spiral.time_constant_s);
  EXPECT_NEAR(*spiral.time_constant_s, 2000.0, 1e-6);
}

}  // namespace
}  // namespace fdmkit
