// The landing-gear wrench against forces and moments worked out by hand for single contact points:
// spring and damper along the ground normal (never pulling), regularised Coulomb friction
// mu N tanh(v / v_eps) along and across the wheel, brakes per group, steering, retraction, the
// friction circle and the moment about the CG of the force at the tyre's ground contact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "fdmkit/dynamics/derivatives.hpp"
#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/io/toml_reader.hpp"
#include "fdmkit/math/units.hpp"

namespace fdmkit {
namespace {

constexpr double k = 50000.0, c = 3000.0, c_reb = 6000.0, mu_s = 0.8, mu_r = 0.02, mu_b = 0.5, v_eps = 0.05;

// A 1000 kg body with its CG 0.2 m ahead of the reference origin and one contact point (the
// caller's [[gear]] text).
AircraftModelPtr one_wheel(const std::string& gear) {
  const std::string text = R"(
name = "one wheel"
[mass]
mass_kg = 1000.0
ixx_kgm2 = 1000.0
iyy_kgm2 = 2000.0
izz_kgm2 = 2500.0
cg_m = [0.2, 0.0, 0.0]
[reference]
wing_area_m2 = 10.0
span_m = 10.0
chord_m = 1.0
aero_reference_point_m = [0.0, 0.0, 0.0]
)" + gear;
  return compile_aircraft(parse_toml_string(text, "one_wheel.toml"), "one_wheel.toml");
}

const std::string kWheel = R"(
[[gear]]
name = "w"
position_m = [1.2, -0.5, 1.0]
spring_npm = 50000.0
damping_nspm = 3000.0
rebound_damping_nspm = 6000.0
static_friction = 0.8
rolling_friction = 0.02
brake = "left"
brake_friction = 0.5
friction_speed_mps = 0.05
)";

// Arm of the wheel from the CG: (1.2 - 0.2, -0.5, 1.0).
const Vec3 kArm(1.0, -0.5, 1.0);

GearOutput wrench(const AircraftModel& m, const Mat3& R_NB, double h, const Vec3& v_N, const Vec3& w_B,
                  const Controls& u) {
  GearOutput out;
  gear_wrench(m, R_NB, h, v_N, w_B, u, out);
  return out;
}

TEST(GearWrench, SpringAndDamperAlongTheGroundNormal) {
  const auto m = one_wheel(kWheel);
  // Level, CG 0.9 m above the ground: the wheel (1.0 m below the CG) is 0.1 m in; sinking at 0.3 m/s.
  const GearOutput g = wrench(*m, Mat3::Identity(), 0.9, Vec3(0, 0, 0.3), Vec3::Zero(), Controls{});
  const double N = k * 0.1 + c * 0.3;
  EXPECT_NEAR(g.normal[0], N, 1e-9);
  EXPECT_NEAR(g.compression[0], 0.1, 1e-12);
  EXPECT_EQ(g.on_ground, 1);
  EXPECT_NEAR(g.f_B.x(), 0.0, 1e-12);
  EXPECT_NEAR(g.f_B.z(), -N, 1e-9);
  // Force (0, 0, -N) at the tyre's contact, the arm raised by the compression: (1.0, -0.5, 0.9).
  const Vec3 at(1.0, -0.5, 0.9);
  const Vec3 M = at.cross(Vec3(0, 0, -N));
  EXPECT_NEAR(g.m_B.x(), M.x(), 1e-9);
  EXPECT_NEAR(g.m_B.y(), M.y(), 1e-9);
  EXPECT_NEAR(g.m_B.z(), 0.0, 1e-12);
  EXPECT_NEAR(g.m_B.x(), 0.5 * N, 1e-9);  // y F_z = -0.5 (-N): a load under the left wing rolls right
  EXPECT_NEAR(g.m_B.y(), N * 1.0, 1e-9);  // -x F_z: a load ahead of the CG pitches the nose up
}

TEST(GearWrench, ReboundDampingAndTheGroundNeverPulls) {
  const auto m = one_wheel(kWheel);
  // Extending at 0.2 m/s: k 0.1 - c_reb 0.2 = 5000 - 1200.
  GearOutput g = wrench(*m, Mat3::Identity(), 0.9, Vec3(0, 0, -0.2), Vec3::Zero(), Controls{});
  EXPECT_NEAR(g.normal[0], k * 0.1 - c_reb * 0.2, 1e-9);
  // Extending at 1 m/s: the damper would pull (5000 - 6000 < 0): no force at all.
  g = wrench(*m, Mat3::Identity(), 0.9, Vec3(0, 0, -1.0), Vec3::Zero(), Controls{});
  EXPECT_EQ(g.normal[0], 0.0);
  EXPECT_EQ(g.on_ground, 0);
  EXPECT_EQ(g.f_B, Vec3::Zero());
  EXPECT_EQ(g.m_B, Vec3::Zero());
  // Above the ground: nothing, whatever the speed.
  g = wrench(*m, Mat3::Identity(), 1.01, Vec3(0, 0, 5.0), Vec3::Zero(), Controls{});
  EXPECT_EQ(g.normal[0], 0.0);
  EXPECT_EQ(g.compression[0], 0.0);
}

TEST(GearWrench, CompressionOfAPitchedBody) {
  const auto m = one_wheel(kWheel);
  const double th = units::deg(10.0);
  const Mat3 R_NB = quat_from_euler({0.0, th, 0.0}).toRotationMatrix();
  // Down offset of the wheel in NED: -x sin(theta) + z cos(theta) with the arm (1.0, -0.5, 1.0).
  const double down = -1.0 * std::sin(th) + 1.0 * std::cos(th);
  const double h = down - 0.05;
  const GearOutput g = wrench(*m, R_NB, h, Vec3::Zero(), Vec3::Zero(), Controls{});
  EXPECT_NEAR(g.compression[0], 0.05, 1e-12);
  EXPECT_NEAR(g.normal[0], k * 0.05, 1e-8);
  // Vertical force -N in NED is (N sin(theta), 0, -N cos(theta)) in body axes.
  EXPECT_NEAR(g.f_B.x(), k * 0.05 * std::sin(th), 1e-8);
  EXPECT_NEAR(g.f_B.z(), -k * 0.05 * std::cos(th), 1e-8);
}

TEST(GearWrench, RotationOfTheBodyMovesTheContactPoint) {
  const auto m = one_wheel(kWheel);
  // Pitching up at 0.5 rad/s: w x r = (0, 0.5, 0) x (1, -0.5, 1) = (0.5, 0, -0.5), so the wheel
  // 1.0 m ahead of the CG rises (extends) at 0.5 m/s and moves forward at 0.5 m/s.
  const GearOutput g = wrench(*m, Mat3::Identity(), 0.9, Vec3::Zero(), Vec3(0, 0.5, 0), Controls{});
  EXPECT_NEAR(g.normal[0], k * 0.1 - c_reb * 0.5, 1e-9);
  // Rolling friction acts backwards.
  const double N = k * 0.1 - c_reb * 0.5;
  EXPECT_NEAR(g.f_B.x(), -mu_r * N * std::tanh(0.5 / v_eps), 1e-9);
}

TEST(GearWrench, RollingAndSideFrictionAreRegularisedCoulomb) {
  const auto m = one_wheel(kWheel);
  for (const double v : {0.0, 0.01, 0.05, 0.2, 3.0, -1.0}) {
    const GearOutput g = wrench(*m, Mat3::Identity(), 0.9, Vec3(v, 0.5 * v, 0.0), Vec3::Zero(), Controls{});
    const double N = k * 0.1;
    double fx = -mu_r * N * std::tanh(v / v_eps), fy = -mu_s * N * std::tanh(0.5 * v / v_eps);
    const double lim = mu_s * N, ft = std::hypot(fx, fy);
    if (ft > lim) {  // the friction circle
      fx *= lim / ft;
      fy *= lim / ft;
    }
    EXPECT_NEAR(g.f_B.x(), fx, 1e-9) << v;
    EXPECT_NEAR(g.f_B.y(), fy, 1e-9) << v;
    EXPECT_LE(std::hypot(g.f_B.x(), g.f_B.y()), mu_s * N * (1 + 1e-12)) << v;
  }
}

TEST(GearWrench, BrakesRaiseTheLongitudinalCoefficientOfTheirGroup) {
  const auto m = one_wheel(kWheel);  // brake group left
  const double v = 2.0, N = k * 0.1;
  for (const auto& [brake, left, right, frac] :
       {std::tuple{1.0, 0.0, 0.0, 1.0}, std::tuple{0.0, 0.6, 0.0, 0.6}, std::tuple{0.0, 0.0, 1.0, 0.0},
        std::tuple{0.7, 0.7, 0.0, 1.0}}) {
    Controls u;
    u[Control::Brake] = brake;
    u[Control::BrakeLeft] = left;
    u[Control::BrakeRight] = right;
    const GearOutput g = wrench(*m, Mat3::Identity(), 0.9, Vec3(v, 0, 0), Vec3::Zero(), u);
    const double mu = mu_r + frac * (mu_b - mu_r);
    const double fx = -mu * N * std::tanh(v / v_eps);
    EXPECT_NEAR(g.f_B.x(), fx, 1e-9) << brake << " " << left << " " << right;
    // A braked left wheel (y = -0.5) yaws the nose left: M_z = x F_y - y F_x = 0.5 F_x < 0.
    EXPECT_NEAR(g.m_B.z(), 0.5 * fx, 1e-9);
  }
}

TEST(GearWrench, SteeringTurnsTheRollingDirection) {
  const auto m = one_wheel(R"(
[[gear]]
name = "nose"
position_m = [1.2, 0.0, 1.0]
spring_npm = 50000.0
static_friction = 0.8
rolling_friction = 0.0
steerable = true
max_steering_deg = 30.0
rudder_to_steering = -1.0
)");
  const double N = k * 0.1, v = 0.02;  // slow, so the friction stays inside the circle
  // Steering 20 deg right while moving straight ahead: the wheel slides to its left at
  // v sin(20 deg) and rolls at v cos(20 deg) with no rolling friction, so the force is the side
  // force alone, along the wheel's right-hand direction (-sin, cos): -mu N tanh(-v sin / v_eps).
  for (const auto& [steer, rudder] : {std::pair{units::deg(20.0), 0.0}, std::pair{0.0, units::deg(-20.0)},
                                      std::pair{units::deg(50.0), units::deg(-10.0)}}) {
    Controls u;
    u[Control::Steering] = steer;
    u[Control::Rudder] = rudder;
    const double d = std::clamp(steer - rudder, -units::deg(30.0), units::deg(30.0));
    const GearOutput g = wrench(*m, Mat3::Identity(), 0.9, Vec3(v, 0, 0), Vec3::Zero(), u);
    const double f_side = -0.8 * N * std::tanh(-v * std::sin(d) / v_eps);
    EXPECT_NEAR(g.f_B.x(), f_side * -std::sin(d), 1e-9) << d;
    EXPECT_NEAR(g.f_B.y(), f_side * std::cos(d), 1e-9) << d;
    EXPECT_GT(g.f_B.y(), 0.0);  // the ground pushes the nose to the right: a right turn
  }
}

TEST(GearWrench, RetractedGearDoesNotTouch) {
  const auto m = one_wheel(kWheel + "retractable = true\n");
  Controls u;
  u[Control::Gear] = 0.5;  // in transit
  EXPECT_EQ(wrench(*m, Mat3::Identity(), 0.9, Vec3::Zero(), Vec3::Zero(), u).normal[0], 0.0);
  u[Control::Gear] = 1.0;  // down and locked
  EXPECT_NEAR(wrench(*m, Mat3::Identity(), 0.9, Vec3::Zero(), Vec3::Zero(), u).normal[0], k * 0.1, 1e-9);
}

TEST(GearWrench, UnitsOfTheGearKeys) {
  const auto m = one_wheel(R"(
[[gear]]
name = "imperial"
position_ft = [3.0, 0.0, 4.0]
spring_lbfpin = 100.0
damping_lbfspft = 50.0
max_steering_deg = 20.0
steerable = true
)");
  const GearContact& g = m->gear.at(0);
  EXPECT_NEAR(g.position_B.x(), 0.9144, 1e-12);
  EXPECT_NEAR(g.spring, 100.0 * 4.4482216152605 / 0.0254, 1e-6);
  EXPECT_NEAR(g.damping, 50.0 * 4.4482216152605 / 0.3048, 1e-9);
  EXPECT_NEAR(g.rebound_damping, g.damping, 0.0);  // default: the compression damping
  EXPECT_NEAR(g.max_steer, units::deg(20.0), 1e-15);
  EXPECT_DOUBLE_EQ(g.static_friction, 0.8);   // defaults of docs/aircraft-format.md
  EXPECT_DOUBLE_EQ(g.rolling_friction, 0.02);
  EXPECT_DOUBLE_EQ(g.friction_speed, 0.05);
  EXPECT_EQ(g.brake, BrakeGroup::None);
}

}  // namespace
}  // namespace fdmkit
