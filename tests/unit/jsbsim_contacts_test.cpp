// JSBSim's contacts as FGLGear and FGAccelerations compute them (src/dynamics/jsbsim_contacts.cpp),
// on inline aircraft whose ground motion is known in closed form: Coulomb friction's
// deceleration mu g of a sliding or rolling body, its hold (no motion at all) under a force below
// mu W, FGLGear's side force of the slip angle (Pacejka's formula with FGLGear's B, C, E as its
// header documents them), and its clamp of the compression speed to compression / dt.
// Three legs 4 ft below the CG: the nose 3 ft ahead, the mains 1 ft behind at +-2 ft.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "fdmkit/dynamics/jsbsim_contacts.hpp"
#include "fdmkit/dynamics/jsbsim_eval.hpp"
#include "fdmkit/dynamics/substates.hpp"
#include "fdmkit/io/jsbsim_aircraft.hpp"
#include "fdmkit/sim/simulation.hpp"

namespace fdmkit {
namespace {

namespace fs = std::filesystem;

constexpr double kFt = 0.3048, kLbf = 4.4482216152605, kDeg = M_PI / 180.0, kG = 9.80665;
constexpr double kWeightLbs = 2000.0;
constexpr double kSpring = 20000.0;  // lbs/ft per leg

// `type` BOGEY or STRUCTURE; `friction` the friction elements of every leg; `brakes`: the mains
// in the LEFT and RIGHT brake groups; `push_lbs` a constant force along body x (forward).
std::string aircraft(const std::string& type, const std::string& friction, bool brakes = false,
                     double push_lbs = 0.0) {
  auto leg = [&](const char* name, double x_in, double y_in, const std::string& extra) {
    return "<contact type=\"" + type + "\" name=\"" + name + "\"> <location unit=\"IN\"> <x> " + std::to_string(x_in) +
           " </x> <y> " + std::to_string(y_in) + " </y> <z> -48 </z> </location> <spring_coeff unit=\"LBS/FT\"> " +
           std::to_string(kSpring) + " </spring_coeff> <damping_coeff unit=\"LBS/FT/SEC\"> 2000 </damping_coeff> " +
           friction + extra + " </contact>\n";
  };
  return R"(<?xml version="1.0"?>
<fdm_config name="contacts" version="2.0">
  <metrics>
    <wingarea unit="FT2"> 100 </wingarea> <wingspan unit="FT"> 20 </wingspan> <chord unit="FT"> 5 </chord>
    <location name="AERORP" unit="IN"> <x> 24 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2"> 1000 </ixx> <iyy unit="SLUG*FT2"> 1000 </iyy> <izz unit="SLUG*FT2"> 1000 </izz>
    <emptywt unit="LBS"> 2000 </emptywt>
    <location name="CG" unit="IN"> <x> 24 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>
  <ground_reactions>
)" + leg("NOSE", -12, 0, "") +
         leg("LEFT_MAIN", 36, -24, brakes ? "<brake_group> LEFT </brake_group>" : "") +
         leg("RIGHT_MAIN", 36, 24, brakes ? "<brake_group> RIGHT </brake_group>" : "") + R"(
  </ground_reactions>
  <external_reactions>
    <force name="push" frame="BODY"> <location unit="IN"> <x> 24 </x> <y> 0 </y> <z> 0 </z> </location>
      <direction> <x> 1 </x> <y> 0 </y> <z> 0 </z> </direction>
      <function> <value> )" + std::to_string(push_lbs) + R"( </value> </function> </force>
  </external_reactions>
  <aerodynamics>
    <axis name="LIFT"> <function name="aero/lift"> <value> 0 </value> </function> </axis>
  </aerodynamics>
</fdm_config>
)";
}

AircraftModelPtr load(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "fdmkit_jsbsim_contacts" / name;
  fs::create_directories(dir);
  const fs::path p = dir / (name + ".xml");
  std::ofstream(p) << text;
  return load_jsbsim_aircraft(p.string()).model;
}

Environment flat_earth() {
  Environment env;
  env.earth.shape = EarthShape::Flat;
  env.earth.gravity = GravityModel::Constant;
  env.earth.rotating = false;
  env.ground_alt_msl = 0.0;
  return env;
}

// The CG's height with the legs at their static compressions: the nose leg 3 ft ahead of the CG,
// the mains 1 ft behind, so the nose carries 1/4 of the weight and each main 3/8; the CG, 1/4 of
// the wheelbase from the mains, is lowered by c_main + (c_nose - c_main) / 4.
double rest_alt_m() {
  const double c_nose = 0.25 * kWeightLbs / kSpring, c_main = 0.375 * kWeightLbs / kSpring;
  return (4.0 - (c_main + 0.25 * (c_nose - c_main))) * kFt;
}

Scenario on_the_ground(const AircraftModelPtr& model, const Vec3& v_EB_N) {
  Scenario sc;
  sc.aircraft = model;
  sc.env = flat_earth();
  sc.dt = 1.0 / 120.0;
  sc.initial.position = {0.0, 0.0, rest_alt_m()};
  sc.initial.v_EB_N = v_EB_N;
  return sc;
}

double ground_speed(const Simulation& sim) { return sim.evaluate_now().v_EB_N.head<2>().norm(); }

TEST(JsbsimContacts, ASlidingStructureStopsAtTheCoulombDistanceAndStays) {
  // Dynamic friction 0.5 while it slides: v(t) = v0 - mu_d g t, stopping after v0 / (mu_d g) at
  // v0^2 / (2 mu_d g); then the static friction holds it (no creep).
  const AircraftModelPtr model =
      load("slide", aircraft("STRUCTURE", "<static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>"));
  const double v0 = 5.0, mu = 0.5;
  Simulation sim(on_the_ground(model, Vec3(v0, 0.0, 0.0)));
  const Vec3 r0 = sim.state().r_I();
  for (int k = 0; k < 60; ++k) ASSERT_EQ(sim.step(), StepStatus::Ok);  // 0.5 s
  EXPECT_NEAR(ground_speed(sim), v0 - mu * kG * 0.5, 0.02 * v0);
  for (int k = 0; k < 240; ++k) ASSERT_EQ(sim.step(), StepStatus::Ok);  // to 2.5 s
  const Evaluation ev = sim.evaluate_now();
  EXPECT_NEAR(ev.geodetic.alt, rest_alt_m(), 0.01);
  const Vec3 r1 = sim.state().r_I();
  EXPECT_NEAR((r1 - r0).norm(), v0 * v0 / (2.0 * mu * kG), 0.02 * v0 * v0 / (2.0 * mu * kG));
  // Then it stays: the tyres hold, and the CG moves only as the body still rocks in pitch on its
  // struts (q times the 4 ft to the ground: micrometres).
  EXPECT_LT(ground_speed(sim), 1e-4);
  for (int k = 0; k < 240; ++k) ASSERT_EQ(sim.step(), StepStatus::Ok);  // 2 s more: it has not moved
  EXPECT_LT((sim.state().r_I() - r1).norm(), 1e-4);
}

TEST(JsbsimContacts, ARollingBogeyDeceleratesByItsRollingFriction) {
  // Rolling friction 0.02, no brakes, wheels aligned with the motion: v(t) = v0 - mu_r g t.
  const AircraftModelPtr model = load(
      "roll", aircraft("BOGEY", "<static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction> "
                                "<rolling_friction> 0.02 </rolling_friction>"));
  const double v0 = 10.0;
  Simulation sim(on_the_ground(model, Vec3(v0, 0.0, 0.0)));
  for (int k = 0; k < 600; ++k) ASSERT_EQ(sim.step(), StepStatus::Ok);  // 5 s
  EXPECT_NEAR(ground_speed(sim), v0 - 0.02 * kG * 5.0, 0.005);
  EXPECT_NEAR(sim.evaluate_now().v_EB_N.y(), 0.0, 1e-9);
}

TEST(JsbsimContacts, BrakesHoldAPushBelowTheStaticFrictionWithoutCreeping) {
  // The mains braked (coefficient 0.8: FGLGear's braked coefficient is the static one), the nose
  // rolling freely (0.02): the push of 0.2 W is below what the brakes hold, 0.8 * 3/4 W, so
  // nothing moves; with the brakes off it rolls away at (0.2 - 0.02) g.
  const std::string friction =
      "<static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction> <rolling_friction> 0.02 </rolling_friction>";
  const AircraftModelPtr model = load("brakes", aircraft("BOGEY", friction, true, 0.2 * kWeightLbs));
  Simulation sim(on_the_ground(model, Vec3::Zero()));
  State x = sim.state();
  double* v = jsbsim_properties(*model, x);
  const JsbsimModel& jm = *model->jsbsim;
  v[jm.slot_of("fcs/left-brake-cmd-norm")] = 1.0;
  v[jm.slot_of("fcs/right-brake-cmd-norm")] = 1.0;
  sim.set_state(x);
  for (int k = 0; k < 240; ++k) ASSERT_EQ(sim.step(), StepStatus::Ok);  // 2 s: settled
  const Vec3 r0 = sim.state().r_I();
  for (int k = 0; k < 600; ++k) ASSERT_EQ(sim.step(), StepStatus::Ok);  // 5 s more
  EXPECT_LT((sim.state().r_I() - r0).norm(), 1e-6);
  EXPECT_LT(ground_speed(sim), 1e-6);
  // The gear holds the push: its horizontal force (NED: the body's small pitch tilts the normal
  // force into body x) is minus the push's, 0.2 W cos(theta) with theta well under a degree.
  const Evaluation held = sim.evaluate_now();
  const Vec3 f_N = held.R_IN.transpose() * held.R_IB * held.gear.f_B;
  EXPECT_NEAR(f_N.head<2>().norm() / kLbf, 0.2 * kWeightLbs, 0.01 * 0.2 * kWeightLbs);

  State y = sim.state();
  double* w = jsbsim_properties(*model, y);
  w[jm.slot_of("fcs/left-brake-cmd-norm")] = 0.0;
  w[jm.slot_of("fcs/right-brake-cmd-norm")] = 0.0;
  sim.set_state(y);
  for (int k = 0; k < 240; ++k) ASSERT_EQ(sim.step(), StepStatus::Ok);  // 2 s
  EXPECT_NEAR(ground_speed(sim), (0.2 - 0.02) * kG * 2.0, 0.02 * (0.2 - 0.02) * kG * 2.0);
}

TEST(JsbsimContacts, ASideslippingBogeyGetsThePacejkaSideForceOfItsSlipAngle) {
  // Heading north, moving 10 deg east of it: every wheel slips by 10 deg, so the side force is
  // D sin(C atan(B a - E (B a - atan(B a)))) of the normal force with a = 10 deg (B 0.06, C 2.8,
  // D the static coefficient 0.8, E 1.03: 0.786), against the sideways velocity, and the rolling
  // friction 0.02 of it along the wheels. The first evaluation, before anything turns.
  const AircraftModelPtr model = load(
      "slip", aircraft("BOGEY", "<static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction> "
                                "<rolling_friction> 0.02 </rolling_friction>"));
  const double a = 10.0;
  const double bx = 0.06 * a;
  const double coeff = 0.8 * std::sin(2.8 * std::atan(bx - 1.03 * (bx - std::atan(bx))));
  EXPECT_NEAR(jsbsim_side_force_coefficient(a, 0.8), coeff, 1e-12);
  EXPECT_NEAR(jsbsim_side_force_coefficient(-a, 0.8), -coeff, 1e-12);
  Simulation sim(on_the_ground(model, 20.0 * Vec3(std::cos(a * kDeg), std::sin(a * kDeg), 0.0)));
  const Evaluation ev = sim.evaluate_now();
  double normal = 0.0;
  for (double nf : ev.gear.normal) normal += nf;
  ASSERT_GT(normal, 0.0);
  // Body axes (level, heading north): x north, y east.
  EXPECT_NEAR(ev.gear.f_B.y(), -coeff * normal, 1e-3 * coeff * normal);
  EXPECT_NEAR(ev.gear.f_B.x(), -0.02 * normal, 1e-3 * 0.02 * normal);
}

TEST(JsbsimContacts, TheCompressionSpeedIsAtMostTheCompressionOverTheFrame) {
  // A leg that has entered the ground by 1 mm within the frame while the aircraft descends at
  // 3 m/s: FGLGear takes the compression speed as 1 mm / dt (0.12 m/s at 120 Hz), not 3 m/s, so
  // the damper pushes with b * 0.12 m/s.
  const AircraftModelPtr model = load("clamp", aircraft("STRUCTURE", "<static_friction> 0.8 </static_friction>"));
  Scenario sc = on_the_ground(model, Vec3(0.0, 0.0, 3.0));
  sc.initial.position.alt = 4.0 * kFt - 1e-3;
  Simulation sim(sc);
  const Evaluation ev = sim.evaluate_now();
  const double dt = 1.0 / 120.0, c = 1e-3;
  const double k = kSpring * kLbf / kFt, b = 2000.0 * kLbf / kFt;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(ev.gear.compression[i], c, 1e-9) << i;
    EXPECT_NEAR(ev.gear.compression_rate[i], c / dt, 1e-6) << i;
    EXPECT_NEAR(ev.gear.normal[i], k * c + b * c / dt, 1e-6 * (k * c + b * c / dt)) << i;
  }
}

TEST(JsbsimContacts, AStructureWithoutSpringTakesFglgearsDefaultsOfTheEmptyWeight) {
  // FGLGear: a STRUCTURE's spring and damping default to the empty weight's number (lbs) in LBS/FT
  // and LBS/FT/SEC, its friction coefficients to 1.
  const fs::path dir = fs::temp_directory_path() / "fdmkit_jsbsim_contacts" / "defaults";
  fs::create_directories(dir);
  std::string text = aircraft("STRUCTURE", "");
  const std::string spring = "<spring_coeff unit=\"LBS/FT\"> " + std::to_string(kSpring) + " </spring_coeff> <damping_coeff unit=\"LBS/FT/SEC\"> 2000 </damping_coeff>";
  for (std::size_t at; (at = text.find(spring)) != std::string::npos;) text.erase(at, spring.size());
  const fs::path p = dir / "defaults.xml";
  std::ofstream(p) << text;
  const AircraftModelPtr model = load_jsbsim_aircraft(p.string()).model;
  ASSERT_EQ(model->gear.size(), 3u);
  EXPECT_NEAR(model->gear[0].spring, kWeightLbs * kLbf / kFt, 1e-6);
  EXPECT_NEAR(model->gear[0].damping, kWeightLbs * kLbf / kFt, 1e-6);
  EXPECT_NEAR(model->gear[0].rebound_damping, kWeightLbs * kLbf / kFt, 1e-6);
  EXPECT_EQ(model->jsbsim->contacts[0].static_friction, 1.0);
  EXPECT_EQ(model->jsbsim->contacts[0].dynamic_friction, 1.0);
  EXPECT_TRUE(model->jsbsim->contacts[0].structure);
}

}  // namespace
}  // namespace fdmkit
