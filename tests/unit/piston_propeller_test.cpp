// The piston engine and propeller against hand calculations from the file's numbers:
// - thrust = rho n^2 D^4 C_T(J) and power = rho n^3 D^5 C_P(J) with the published APC 10x7 table
//   (UIUC Propeller Database, tests/data/piston_apc10x7.toml), at a table point and between;
// - the shaft equilibrium (engine torque = propeller torque), found here by bisection on
//   hand-interpolated tables;
// - windmilling with the engine failed: the speed where C_P(J) = 0, J0 interpolated by hand;
// - a constant-speed propeller settling at its governed speed with the engine's power absorbed.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fdmkit/dynamics/propulsion.hpp"
#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/io/toml_reader.hpp"
#include "fdmkit/math/units.hpp"
#include "support/bundled_files.hpp"

namespace fdmkit {
namespace {

const std::string kFile = std::string(FDMKIT_SOURCE_DIR) + "/tests/data/piston_apc10x7.toml";
constexpr double kPi = 3.14159265358979323846;
constexpr double kD = 10.0 * 0.0254;  // m
constexpr double kRho = 1.225;

// The file's tables, copied here for the hand calculation.
const std::vector<double> kJ = {0.144, 0.180, 0.214, 0.251, 0.287, 0.327, 0.361, 0.390, 0.437,
                                0.468, 0.501, 0.539, 0.568, 0.611, 0.647, 0.674, 0.718};
const std::vector<double> kCt = {0.1389, 0.1339, 0.1289, 0.1229, 0.1174, 0.1102, 0.1039, 0.0984, 0.0903,
                                 0.0849, 0.0789, 0.0724, 0.0659, 0.0576, 0.0498, 0.0438, 0.0326};
const std::vector<double> kCp = {0.0726, 0.0719, 0.0710, 0.0699, 0.0686, 0.0666, 0.0649, 0.0632, 0.0610,
                                 0.0591, 0.0571, 0.0546, 0.0520, 0.0487, 0.0453, 0.0427, 0.0374};
const std::vector<double> kRpm = {2000.0, 6000.0, 10000.0, 12000.0};
const std::vector<double> kFrac = {0.15, 0.55, 1.0, 0.95};

double interp(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  std::size_t i = 0;
  while (xs[i + 1] < x) ++i;
  return ys[i] + (ys[i + 1] - ys[i]) * (x - xs[i]) / (xs[i + 1] - xs[i]);
}

EngineCondition air(double tas, double throttle) {
  EngineCondition c;
  c.rho = kRho;
  c.tas = tas;
  c.throttle = throttle;
  return c;
}

TEST(PistonPropeller, PublishedTableAtAPointAndBetween) {
  const auto m = load_aircraft(kFile);
  const Engine& e = m->engines.at(0);
  ASSERT_EQ(e.type, EngineType::PistonPropeller);
  std::uint64_t clamped = 0;
  const double n = 100.0, omega = 2.0 * kPi * n;  // 6000 rpm
  // J = 0.251, a table point.
  PropellerLoad L = propeller_load(e.propeller, omega, 0.251 * n * kD, kRho, 0.0, clamped);
  EXPECT_NEAR(L.J, 0.251, 1e-12);
  EXPECT_NEAR(L.thrust, kRho * n * n * std::pow(kD, 4) * 0.1229, 1e-9);
  EXPECT_NEAR(L.torque * omega, kRho * n * n * n * std::pow(kD, 5) * 0.0699, 1e-9);  // power
  // J = 0.30, between 0.287 and 0.327.
  const double w = (0.30 - 0.287) / (0.327 - 0.287);
  L = propeller_load(e.propeller, omega, 0.30 * n * kD, kRho, 0.0, clamped);
  EXPECT_NEAR(L.thrust, kRho * n * n * std::pow(kD, 4) * (0.1174 + w * (0.1102 - 0.1174)), 1e-9);
  EXPECT_NEAR(L.torque * omega, kRho * n * n * n * std::pow(kD, 5) * (0.0686 + w * (0.0666 - 0.0686)), 1e-9);
}

TEST(PistonPropeller, ShaftEquilibriumWhereEngineTorqueMeetsPropellerTorque) {
  const auto m = load_aircraft(kFile);
  const Engine& e = m->engines.at(0);
  const double V = 10.0;
  // Hand model: P_engine = 400 W frac(rpm) (Gagg-Ferrar lapse is 1 at sea-level density),
  // P_prop = rho n^3 D^5 C_P(J); bisection on P_engine - P_prop over the shaft speed.
  auto excess = [&](double omega) {
    const double n = omega / (2.0 * kPi), rpm = omega * 60.0 / (2.0 * kPi);
    return 400.0 * interp(kRpm, kFrac, rpm) - kRho * n * n * n * std::pow(kD, 5) * interp(kJ, kCp, V / (n * kD));
  };
  double lo = 2.0 * kPi * 6000.0 / 60.0, hi = 2.0 * kPi * 12000.0 / 60.0;
  ASSERT_GT(excess(lo), 0.0);
  ASSERT_LT(excess(hi), 0.0);
  for (int k = 0; k < 200; ++k) (excess(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  const double omega_eq = 0.5 * (lo + hi);

  double sub[kEngineSubStates] = {0, 0};
  const EngineCondition c = air(V, 1.0);
  piston_settle(e, sub, c);
  EXPECT_NEAR(sub[kEngineLevel], omega_eq, 1e-6 * omega_eq);
  // At the settled speed the shaft does not accelerate.
  double rates[kEngineSubStates] = {0, 0};
  piston_rates(e, sub, c, rates);
  EXPECT_NEAR(rates[kEngineLevel] * e.rotor_inertia, 0.0, 1e-6);

  std::uint64_t clamped = 0;
  const EnginePoint p = piston_point(e, sub, c, clamped);
  const double n = omega_eq / (2.0 * kPi), J = V / (n * kD);
  EXPECT_NEAR(p.thrust, kRho * n * n * std::pow(kD, 4) * interp(kJ, kCt, J), 1e-4);
  EXPECT_NEAR(p.efficiency, J * interp(kJ, kCt, J) / interp(kJ, kCp, J), 1e-6);
  EXPECT_NEAR(p.shaft_power, 400.0 * interp(kRpm, kFrac, omega_eq * 60.0 / (2.0 * kPi)), 1e-6);
  // Fuel: BSFC 1.5 kg/kWh.
  EXPECT_NEAR(p.fuel_flow, 1.5 / 3.6e6 * p.shaft_power, 1e-12);
  // The airframe feels the engine torque's reaction, against the (clockwise) rotation.
  EXPECT_NEAR(p.reaction_torque, -p.shaft_power / omega_eq, 1e-9);
}

TEST(PistonPropeller, GaggFerrarLapse) {
  const auto m = load_aircraft(kFile);
  std::uint64_t clamped = 0;
  const double omega = 2.0 * kPi * 10000.0 / 60.0;
  const double sigma = 0.7;
  EXPECT_NEAR(piston_power(m->engines[0], omega, sigma * kRho, 0.0, 1.0, clamped), 400.0 * (1.132 * sigma - 0.132), 1e-9);
  EXPECT_NEAR(piston_power(m->engines[0], omega, kRho, 0.0, 0.5, clamped), 200.0, 1e-9);
}

// A synthetic (not published) propeller whose C_P crosses zero, for the windmilling speed.
const char* kWindmill = R"(
name = "windmill"
[mass]
mass_kg = 1000.0
ixx_kgm2 = 1000.0
iyy_kgm2 = 2000.0
izz_kgm2 = 2500.0
cg_m = [0.0, 0.0, 0.0]
[reference]
wing_area_m2 = 16.0
span_m = 11.0
chord_m = 1.5
aero_reference_point_m = [0.0, 0.0, 0.0]
[[engine]]
type = "piston_propeller"
position_m = [2.0, 0.0, 0.0]
thrust_axis_body = [1.0, 0.0, 0.0]
max_power_hp = 160.0
power_rpm = [1000.0, 2700.0]
power_frac = [0.4, 1.0]
bsfc_lb_per_hp_h = 0.45
rotor_inertia_kgm2 = 2.5
[engine.propeller]
diameter_m = 1.9
advance_ratio = [0.2, 0.6, 1.0, 1.4]
ct = [0.10, 0.05, -0.02, -0.08]
cp = [0.06, 0.04, -0.01, -0.05]
)";

TEST(PistonPropeller, WindmillsWherePowerCoefficientVanishes) {
  const auto m = compile_aircraft(parse_toml_string(kWindmill, "windmill.toml"), "windmill.toml");
  const Engine& e = m->engines.at(0);
  double sub[kEngineSubStates] = {0, 0};
  const double V = 50.0;
  EngineCondition c = air(V, 1.0);
  c.failure = static_cast<int>(EngineFailure::EngineOut);
  piston_settle(e, sub, c);
  // C_P = 0 between J = 0.6 (0.04) and 1.0 (-0.01): J0 = 0.6 + 0.4 * 0.04 / 0.05 = 0.92.
  const double J0 = 0.6 + 0.4 * 0.04 / 0.05;
  const double omega = 2.0 * kPi * V / (J0 * 1.9);
  EXPECT_NEAR(sub[kEngineLevel], omega, 1e-6 * omega);
  std::uint64_t clamped = 0;
  const EnginePoint p = piston_point(e, sub, c, clamped);
  EXPECT_EQ(p.shaft_power, 0.0);
  EXPECT_EQ(p.fuel_flow, 0.0);
  // The windmilling propeller drags: C_T(J0) = 0.05 + 0.8 (-0.07) < 0.
  const double n = omega / (2.0 * kPi);
  EXPECT_NEAR(p.thrust, kRho * n * n * std::pow(1.9, 4) * (0.05 - 0.8 * 0.07), 1e-3);
  EXPECT_LT(p.thrust, 0.0);
  // From a faster spin the shaft decelerates towards it (propeller torque positive there).
  sub[kEngineLevel] = 1.5 * omega;
  double rates[kEngineSubStates] = {0, 0};
  piston_rates(e, sub, c, rates);
  EXPECT_LT(rates[kEngineLevel], 0.0);
}

// The same propeller on a dead engine with 50 N m of friction at every speed: the windmill settles
// where the airflow's torque balances it, -rho n^2 D^5 C_P(J) / (2 pi) = Q_f with n = V / (J D)
// and C_P = -0.01 - 0.1 (J - 1) on [1, 1.4]: 2 pi Q_f J^2 - 0.1 a J + 0.09 a = 0, a = rho V^2 D^3;
// the faster spin is the smaller root. It turns slower than without friction and drags more.
TEST(PistonPropeller, FrictionOfTheDeadEngineLoadsTheWindmill) {
  std::string text = kWindmill;
  text.insert(text.find("[engine.propeller]"), "friction_rpm = [0.0, 3000.0]\nfriction_torque_nm = [50.0, 50.0]\n");
  const auto m = compile_aircraft(parse_toml_string(text, "windmill.toml"), "windmill.toml");
  const Engine& e = m->engines.at(0);
  const double V = 50.0, D = 1.9, Qf = 50.0;
  EngineCondition c = air(V, 1.0);
  c.failure = static_cast<int>(EngineFailure::EngineOut);
  double sub[kEngineSubStates] = {0, 0};
  piston_settle(e, sub, c);
  const double a = kRho * V * V * D * D * D, A = 2.0 * kPi * Qf, B = -0.1 * a, C = 0.09 * a;
  const double J = (-B - std::sqrt(B * B - 4.0 * A * C)) / (2.0 * A);
  ASSERT_GT(J, 1.0);
  ASSERT_LT(J, 1.4);
  const double omega = 2.0 * kPi * V / (J * D);
  EXPECT_NEAR(sub[kEngineLevel], omega, 1e-6 * omega);
  std::uint64_t clamped = 0;
  const EnginePoint p = piston_point(e, sub, c, clamped);
  const double n = omega / (2.0 * kPi);
  EXPECT_NEAR(p.thrust, kRho * n * n * std::pow(D, 4) * (-0.02 - 0.15 * (J - 1.0)), 1e-3);
  EXPECT_EQ(p.shaft_power, 0.0);
  // Held there; and a running engine feels no friction term (the power curve is brake power).
  double rates[kEngineSubStates] = {0, 0};
  piston_rates(e, sub, c, rates);
  EXPECT_NEAR(rates[kEngineLevel], 0.0, 1e-6);
}

TEST(PistonPropeller, NegativeFrictionTorqueIsRefused) {
  std::string text = kWindmill;
  text.insert(text.find("[engine.propeller]"), "friction_rpm = [0.0, 3000.0]\nfriction_torque_nm = [50.0, -1.0]\n");
  try {
    compile_aircraft(parse_toml_string(text, "windmill.toml"), "windmill.toml");
    FAIL() << "expected an error";
  } catch (const std::exception& ex) {
    EXPECT_NE(std::string(ex.what()).find("friction_torque_nm"), std::string::npos) << ex.what();
  }
}

// A synthetic constant-speed propeller aircraft, shared with the other propeller tests.
const std::string kConstantSpeed = testing::read_text(std::string(FDMKIT_SOURCE_DIR) + "/tests/data/constant_speed_propeller.toml");

TEST(PistonPropeller, ConstantSpeedSettlesAtTheGovernedSpeed) {
  const auto m = compile_aircraft(parse_toml_string(kConstantSpeed, "cs.toml"), "cs.toml");
  const Engine& e = m->engines.at(0);
  double sub[kEngineSubStates] = {0, 0};
  const double V = 60.0;
  const EngineCondition c = air(V, 1.0);
  piston_settle(e, sub, c);
  const double omega = 2.0 * kPi * 2400.0 / 60.0, n = 40.0, J = V / (n * 2.0);
  EXPECT_NEAR(sub[kEngineLevel], omega, 1e-9);
  // Engine power at 2400 rpm: 150 kW (0.4 + 0.6 (1400 / 1700)); the propeller absorbs it at the
  // settled pitch: C_P bilinear in (pitch, J) by hand.
  const double P = 150e3 * (0.4 + 0.6 * 1400.0 / 1700.0);
  const double wp = (sub[kEngineAux] * 180.0 / kPi - 15.0) / 20.0;
  ASSERT_GT(wp, 0.0);
  ASSERT_LT(wp, 1.0);
  const double cp = (1 - wp) * (0.04 + J * (0.02 - 0.04)) + wp * (0.12 + J * (0.10 - 0.12));
  EXPECT_NEAR(kRho * n * n * n * std::pow(2.0, 5) * cp, P, 1e-6 * P);
  // Held there: no shaft acceleration, no pitch change.
  double rates[kEngineSubStates] = {0, 0};
  piston_rates(e, sub, c, rates);
  EXPECT_NEAR(rates[kEngineLevel], 0.0, 1e-6);
  EXPECT_NEAR(rates[kEngineAux], 0.0, 1e-12);
}

}  // namespace
}  // namespace fdmkit
