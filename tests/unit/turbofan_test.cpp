// The turbofan against its own file's numbers (tests/data/turbofan_test.toml), interpolated by
// hand here: thrust at a table point and between points, linear in the power level between idle,
// military and afterburner; fuel flow = TSFC x thrust; the reverser's thrust.
#include <gtest/gtest.h>

#include "fdmkit/dynamics/propulsion.hpp"
#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/math/units.hpp"

namespace fdmkit {
namespace {

const std::string kFile = std::string(FDMKIT_SOURCE_DIR) + "/tests/data/turbofan_test.toml";
// 1 lb/(lbf h) in kg/(N s).
const double kTsfcUnit = units::kLbmToKg / (units::kLbfToN * 3600.0);

struct Jet {
  AircraftModelPtr model = load_aircraft(kFile);
  const Engine& e = model->engines.at(0);
  double sub[kEngineSubStates] = {0, 0};
  int failure = 0;
  std::uint64_t clamped = 0;
  EnginePoint at(double level, double alt, double mach, double reverser_pos = 0.0) {
    sub[kEngineLevel] = level;
    sub[kEngineAux] = reverser_pos;
    EngineCondition c;
    c.alt = alt;
    c.mach = mach;
    c.rho = 1.0;
    c.throttle = level;
    c.failure = failure;
    return turbofan_point(e, sub, c, clamped);
  }
};

TEST(Turbofan, ThrustAtTablePoints) {
  Jet j;
  ASSERT_EQ(j.e.type, EngineType::Turbofan);
  EXPECT_NEAR(j.at(0.0, 5000.0, 0.4).thrust, 3000.0, 1e-9);    // idle row 2, column 2
  EXPECT_NEAR(j.at(1.0, 5000.0, 0.4).thrust, 66000.0, 1e-9);   // military
  EXPECT_NEAR(j.at(2.0, 10000.0, 0.8).thrust, 62000.0, 1e-9);  // full afterburner, last corner
  // Half way from idle to military at sea level, static: (6000 + 120000) / 2.
  EXPECT_NEAR(j.at(0.5, 0.0, 0.0).thrust, 63000.0, 1e-9);
  // Half afterburner: (120000 + 180000) / 2.
  EXPECT_NEAR(j.at(1.5, 0.0, 0.0).thrust, 150000.0, 1e-9);
  // Stopped (-1) gives nothing; half way from stopped to idle gives half the idle thrust.
  EXPECT_NEAR(j.at(-1.0, 0.0, 0.0).thrust, 0.0, 1e-12);
  EXPECT_NEAR(j.at(-0.5, 0.0, 0.0).thrust, 3000.0, 1e-9);
  EXPECT_EQ(j.clamped, 0u);
}

TEST(Turbofan, ThrustBetweenPointsIsBilinear) {
  Jet j;
  // alt 2500 m (half way between rows 0 and 5000), Mach 0.6 (half way between 0.4 and 0.8).
  const double mil = 0.5 * (0.5 * (95000.0 + 85000.0) + 0.5 * (66000.0 + 60000.0));
  const double idle = 0.5 * (0.5 * (4000.0 + 3000.0) + 0.5 * (3000.0 + 2000.0));
  EXPECT_NEAR(j.at(1.0, 2500.0, 0.6).thrust, mil, 1e-9);
  EXPECT_NEAR(j.at(0.0, 2500.0, 0.6).thrust, idle, 1e-9);
  // A quarter of the way from idle to military at alt 7500 m, Mach 0.1 (weights 0.5 and 0.25).
  const auto bil = [](double a00, double a01, double a10, double a11) {
    return 0.5 * (0.75 * a00 + 0.25 * a01) + 0.5 * (0.75 * a10 + 0.25 * a11);
  };
  const double mil2 = bil(80000.0, 66000.0, 50000.0, 42000.0);
  const double idle2 = bil(4000.0, 3000.0, 2500.0, 2000.0);
  EXPECT_NEAR(j.at(0.25, 7500.0, 0.1).thrust, idle2 + 0.25 * (mil2 - idle2), 1e-9);
}

TEST(Turbofan, OutsideTheTableHoldsTheEdgeAndCounts) {
  Jet j;
  EXPECT_NEAR(j.at(1.0, 12000.0, 0.9).thrust, 40000.0, 1e-9);
  EXPECT_GT(j.clamped, 0u);
}

TEST(Turbofan, FuelFlowIsTsfcTimesThrust) {
  Jet j;
  EXPECT_NEAR(j.at(1.0, 5000.0, 0.4).fuel_flow, 0.6 * kTsfcUnit * 66000.0, 1e-12);
  EXPECT_NEAR(j.at(1.5, 0.0, 0.0).fuel_flow, 1.8 * kTsfcUnit * 150000.0, 1e-12);
  // A failed engine burns nothing, whatever its spool still gives.
  j.failure = static_cast<int>(EngineFailure::Flameout);
  EnginePoint p = j.at(0.5, 0.0, 0.0);
  EXPECT_EQ(p.fuel_flow, 0.0);
}

TEST(Turbofan, ReverserTurnsAFractionOfTheThrust) {
  Jet j;
  const double fwd = 0.5 * (6000.0 + 120000.0);
  EXPECT_NEAR(j.at(0.5, 0.0, 0.0, 1.0).thrust, -0.4 * fwd, 1e-9);
  EXPECT_NEAR(j.at(0.5, 0.0, 0.0, 0.5).thrust, fwd * (1.0 - 0.5 * 1.4), 1e-9);
}

TEST(Turbofan, RotorSpeedFollowsTheLevel) {
  Jet j;
  const double rpm = 2.0 * units::kPi / 60.0;
  EXPECT_NEAR(j.at(0.0, 0.0, 0.0).rotor_speed, 1500.0 * rpm, 1e-9);
  EXPECT_NEAR(j.at(1.0, 0.0, 0.0).rotor_speed, 5000.0 * rpm, 1e-9);
  EXPECT_NEAR(j.at(0.5, 0.0, 0.0).rotor_speed, 3250.0 * rpm, 1e-9);
}

}  // namespace
}  // namespace fdmkit
