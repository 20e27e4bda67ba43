// The engine wrench:
// - Beard & McLain's electric propeller (aircraft/aerosonde.toml, ../shared/reference/aircraft/
//   aerosonde.md): the speed it returns balances the motor torque KQ ((V - KV Omega) / R - i0)
//   against the propeller torque rho D^5 C_Q(J) Omega^2 / (4 pi^2), found here by bisection, and
//   thrust and rolling moment follow from C_T and C_Q at that speed;
// - thrust moments about the instant's CG, (r - cg) x T axis;
// - the gyroscopic moment of the rotating parts, -w_IB_B x (I Omega sign axis).
#include <gtest/gtest.h>

#include <cmath>

#include "fdmkit/dynamics/derivatives.hpp"
#include "fdmkit/dynamics/propulsion.hpp"
#include "fdmkit/io/aircraft_toml.hpp"

namespace fdmkit {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(ElectricPropeller, SpeedBalancesMotorAndPropellerTorque) {
  const auto m = load_aircraft(std::string(FDMKIT_SOURCE_DIR) + "/aircraft/aerosonde.toml");
  const Engine& e = m->engines.at(0);
  ASSERT_EQ(e.type, EngineType::ElectricPropeller);
  // The reference's numbers (aerosonde.md).
  const double D = 0.508, KV = 60.0 / (2.0 * kPi * 145.0), KQ = KV,  // 145 rpm per volt (aerosonde.md)
               R = 0.042, i0 = 1.5, Vmax = 44.4;
  const double CT0 = 0.09357, CT1 = -0.06044, CT2 = -0.1079, CQ0 = 0.005230, CQ1 = 0.004970, CQ2 = -0.01664;
  for (const double Va : {0.0, 15.0, 25.0, 35.0}) {
    for (const double dt : {0.3, 0.7, 1.0}) {
      const double rho = 1.2;
      const double V = Vmax * dt;
      auto excess = [&](double w) {
        const double J = 2.0 * kPi * Va / (w * D);
        const double Qm = KQ * ((V - KV * w) / R - i0);
        const double Qp = rho * std::pow(D, 5) * (CQ0 + CQ1 * J + CQ2 * J * J) * w * w / (4.0 * kPi * kPi);
        return Qm - Qp;
      };
      double lo = 1.0, hi = 10.0 * V / KV;  // far above: the propeller's Omega^2 term wins
      ASSERT_GT(excess(lo), 0.0);
      ASSERT_LT(excess(hi), 0.0);
      for (int k = 0; k < 200; ++k) (excess(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
      const double w = 0.5 * (lo + hi), J = 2.0 * kPi * Va / (w * D);
      const auto op = electric_propeller(e.prop, rho, Va, dt);
      EXPECT_NEAR(op.omega, w, 1e-9 * w) << Va << " " << dt;
      const double T = rho * std::pow(D, 4) * (CT0 + CT1 * J + CT2 * J * J) * w * w / (4.0 * kPi * kPi);
      const double Q = rho * std::pow(D, 5) * (CQ0 + CQ1 * J + CQ2 * J * J) * w * w / (4.0 * kPi * kPi);
      EXPECT_NEAR(op.thrust, T, 1e-8 * std::abs(T) + 1e-9);
      EXPECT_NEAR(op.torque, Q, 1e-8 * std::abs(Q) + 1e-9);
    }
  }
}

// Evaluation of one instant for thrust_wrench: air at rest around a body moving at tas along x.
Evaluation air_at(double rho, double tas, double mach, double alt) {
  Evaluation ev;
  ev.atmosphere.density = rho;
  ev.air.tas = tas;
  ev.air.mach = mach;
  ev.geodetic.alt = alt;
  return ev;
}

TEST(ThrustWrench, MomentAboutTheInstantsCentreOfMass) {
  const auto m = load_aircraft(std::string(FDMKIT_SOURCE_DIR) + "/tests/data/turbofan_test.toml");
  State x(m->layout);
  engine_substate(*m, x, 0)[kEngineLevel] = 1.0;  // military: 66000 N at 5000 m, Mach 0.4
  Controls u;
  u[Control::Throttle] = 1.0;
  Workspace ws;
  Evaluation ev = air_at(0.7, 128.0, 0.4, 5000.0);
  ev.mass = m->mass;
  ev.mass.cg_B = Vec3(0.5, 0.2, -0.1);  // fuel burnt: the CG moved
  thrust_wrench(*m, x, u, ws, ev);
  const Vec3 f(66000.0, 0.0, 0.0);
  const Vec3 r = Vec3(2.0, -5.0, 1.5) - Vec3(0.5, 0.2, -0.1);
  EXPECT_NEAR((ev.f_thrust_B - f).norm(), 0.0, 1e-9);
  EXPECT_NEAR((ev.m_thrust_B - r.cross(f)).norm(), 0.0, 1e-7);
  EXPECT_NEAR(ev.engine_thrust_n[0], 66000.0, 1e-9);
  EXPECT_NEAR(ev.engine_rpm[0], 5000.0, 1e-9);
}

TEST(ThrustWrench, GyroscopicMomentOfTheRotatingParts) {
  const auto m = load_aircraft(std::string(FDMKIT_SOURCE_DIR) + "/tests/data/turbofan_test.toml");
  State x(m->layout);
  engine_substate(*m, x, 0)[kEngineLevel] = 0.5;  // rotor at (1500 + 5000) / 2 rpm
  Controls u;
  u[Control::Throttle] = 0.5;
  Workspace ws;
  Evaluation still = air_at(0.7, 128.0, 0.4, 5000.0);
  thrust_wrench(*m, x, u, ws, still);
  const Vec3 w(0.1, -0.2, 0.3);
  x.w_IB_B() = w;
  Evaluation turning = air_at(0.7, 128.0, 0.4, 5000.0);
  thrust_wrench(*m, x, u, ws, turning);
  // h = I Omega along +x (clockwise from behind: right-handed about the thrust axis).
  const Vec3 h = 30.0 * (3250.0 * 2.0 * kPi / 60.0) * Vec3::UnitX();
  const Vec3 expected = -w.cross(h);
  EXPECT_NEAR((turning.m_thrust_B - still.m_thrust_B - expected).norm(), 0.0, 1e-9 * h.norm());
  // By components: -w x (h, 0, 0) = (0, -r h, q h).
  const double dM_y = turning.m_thrust_B.y() - still.m_thrust_B.y();
  const double dM_z = turning.m_thrust_B.z() - still.m_thrust_B.z();
  EXPECT_NEAR(dM_y, -0.3 * h.x(), 1e-9 * h.norm());
  EXPECT_NEAR(dM_z, -0.2 * h.x(), 1e-9 * h.norm());
  EXPECT_NEAR(turning.m_thrust_B.x() - still.m_thrust_B.x(), 0.0, 1e-9 * h.norm());
}

TEST(ThrustWrench, PropellerTorqueReactionOpposesTheRotation) {
  const auto m = load_aircraft(std::string(FDMKIT_SOURCE_DIR) + "/tests/data/piston_apc10x7.toml");
  State x(m->layout);
  Controls u;
  u[Control::Throttle] = 1.0;
  Evaluation ev = air_at(1.225, 10.0, 0.03, 0.0);
  EngineCondition c;
  c.rho = 1.225;
  c.tas = 10.0;
  c.throttle = 1.0;
  settle_engine(m->engines[0], engine_substate(*m, x, 0), c);
  Workspace ws;
  thrust_wrench(*m, x, u, ws, ev);
  const double omega = engine_substate(*m, x, 0)[kEngineLevel];
  // Roll moment: the reaction -P / Omega (clockwise rotation from behind: the airframe rolls left),
  // plus the thrust's arm (position z = 0.05 below the CG: T x arm gives no roll).
  EXPECT_NEAR(ev.m_thrust_B.x(), -ev.engine_power_w[0] / omega, 1e-9);
  // Pitch: r x f with r = (0.5, 0, 0.05), f = (T, 0, 0): M_y = 0.05 T.
  EXPECT_NEAR(ev.m_thrust_B.y(), 0.05 * ev.engine_thrust_n[0], 1e-9);
}

}  // namespace
}  // namespace fdmkit
