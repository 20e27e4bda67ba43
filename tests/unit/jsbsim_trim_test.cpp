// JSBSim's do_simple_trim (analysis/jsbsim_trim.hpp) on a small inline JSBSim aircraft whose trim
// is known in closed form: linear lift and pitching moment in alpha and the elevator, a parabolic
// drag, a thrust along the velocity made by an external force proportional to the throttle, equal
// moments of inertia (no gyroscopic terms), on a flat, non-rotating Earth with constant gravity at
// sea level (rho = 1.225 kg/m^3). Level flight: CL = W / (qbar S), Cm = 0, T = D; a level turn
// at bank phi: CL = W / (cos(phi) qbar S), turn rate g tan(phi) / V, beta and the lateral
// controls zero; on the ground: three springs placed so that the rest attitude is level with
// every spring compressed by W / (sum of k).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "fdmkit/analysis/jsbsim_trim.hpp"
#include "fdmkit/base/error.hpp"
#include "fdmkit/dynamics/jsbsim_eval.hpp"
#include "fdmkit/dynamics/substates.hpp"
#include "fdmkit/io/jsbsim_aircraft.hpp"
#include "fdmkit/io/jsbsim_script_reader.hpp"
#include "fdmkit/run/jsbsim_script_run.hpp"
#include "fdmkit/sim/simulation.hpp"
#include "support/fcs_builder.hpp"

namespace fdmkit {
namespace {

namespace fs = std::filesystem;

constexpr double kFt = 0.3048, kLbf = 4.4482216152605, kDeg = M_PI / 180.0, kG = 9.80665;
// The aircraft (JSBSim units in the file).
constexpr double kWeightLbs = 2000.0, kAreaFt2 = 100.0, kChordFt = 5.0;
constexpr double kCL0 = 0.2, kCLa = 5.0, kCD0 = 0.03, kCDa2 = 0.5, kCm0 = 0.1, kCma = -1.0, kCmde = -1.2;
constexpr double kThrustMaxLbs = 800.0;

const char* kAircraft = R"(<?xml version="1.0"?>
<fdm_config name="trimmer" version="2.0">
  <metrics>
    <wingarea unit="FT2"> 100 </wingarea> <wingspan unit="FT"> 20 </wingspan> <chord unit="FT"> 5 </chord>
    <location name="AERORP" unit="IN"> <x> 24 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2"> 1000 </ixx> <iyy unit="SLUG*FT2"> 1000 </iyy> <izz unit="SLUG*FT2"> 1000 </izz>
    <emptywt unit="LBS"> 2000 </emptywt>
    <location name="CG" unit="IN"> <x> 24 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>
  GEAR
  <external_reactions>
    <property value="0"> fcs/throttle-cmd-norm </property>
    <property value="800"> propulsion/max-thrust-lbs </property>
    <force name="thrust" frame="WIND">
      <function> <product> <property> fcs/throttle-cmd-norm </property> <property> propulsion/max-thrust-lbs </property> </product> </function>
      <location unit="IN"> <x> 24 </x> <y> 0 </y> <z> 0 </z> </location>
      <direction> <x> 1 </x> <y> 0 </y> <z> 0 </z> </direction>
    </force>
  </external_reactions>
  <flight_control name="trimmer">
    <channel name="Pitch">
      <summer name="fcs/pitch-sum">
        <input> fcs/elevator-cmd-norm </input>
        <input> fcs/pitch-trim-cmd-norm </input>
        <clipto> <min> -1 </min> <max> 1 </max> </clipto>
      </summer>
      <actuator name="fcs/elevator-actuator">
        <input> fcs/pitch-sum </input>
        <lag> 20 </lag>
        <rate_limit> 0.5 </rate_limit>
        <output> fcs/elevator-pos-norm </output>
      </actuator>
      <lag_filter name="fcs/elevator-indicator">
        <input> fcs/elevator-pos-norm </input>
        <c1> 2 </c1>
      </lag_filter>
    </channel>
  </flight_control>
  <aerodynamics>
    <axis name="LIFT">
      <function name="aero/lift"> <product> <property> aero/qbar-area </property>
        <sum> <value> 0.2 </value> <product> <value> 5.0 </value> <property> aero/alpha-rad </property> </product> </sum>
      </product> </function>
    </axis>
    <axis name="DRAG">
      <function name="aero/drag"> <product> <property> aero/qbar-area </property>
        <sum> <value> 0.03 </value> <product> <value> 0.5 </value> <property> aero/alpha-rad </property> <property> aero/alpha-rad </property> </product> </sum>
      </product> </function>
    </axis>
    <axis name="SIDE">
      <function name="aero/side"> <product> <property> aero/qbar-area </property> <value> -0.5 </value> <property> aero/beta-rad </property> </product> </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/roll"> <product> <property> aero/qbar-area </property> <value> 20 </value>
        <sum> <product> <value> -0.1 </value> <property> aero/beta-rad </property> </product>
              <product> <value> 0.2 </value> <property> fcs/aileron-cmd-norm </property> </product> </sum>
      </product> </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/pitch"> <product> <property> aero/qbar-area </property> <value> 5 </value>
        <sum> <value> 0.1 </value>
              <product> <value> -1.0 </value> <property> aero/alpha-rad </property> </product>
              <product> <value> -1.2 </value> <property> fcs/elevator-pos-norm </property> </product> </sum>
      </product> </function>
    </axis>
    <axis name="YAW">
      <function name="aero/yaw"> <product> <property> aero/qbar-area </property> <value> 20 </value>
        <sum> <product> <value> 0.1 </value> <property> aero/beta-rad </property> </product>
              <product> <value> -0.15 </value> <property> fcs/rudder-cmd-norm </property> </product> </sum>
      </product> </function>
    </axis>
  </aerodynamics>
</fdm_config>
)";

// Nose 3 ft ahead of the CG, mains 1 ft behind at +-2 ft, all 4 ft below: k_main = 1.5 k_nose
// balances the pitching moment when every spring is compressed alike (3 k_n = 2 * 1 * k_m).
const char* kGear = R"(<ground_reactions>
    <contact type="BOGEY" name="NOSE"> <location unit="IN"> <x> -12 </x> <y> 0 </y> <z> -48 </z> </location>
      <spring_coeff unit="LBS/FT"> 4000 </spring_coeff> <damping_coeff unit="LBS/FT/SEC"> 400 </damping_coeff>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction> </contact>
    <contact type="BOGEY" name="LEFT_MAIN"> <location unit="IN"> <x> 36 </x> <y> -24 </y> <z> -48 </z> </location>
      <spring_coeff unit="LBS/FT"> 6000 </spring_coeff> <damping_coeff unit="LBS/FT/SEC"> 600 </damping_coeff>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction> </contact>
    <contact type="BOGEY" name="RIGHT_MAIN"> <location unit="IN"> <x> 36 </x> <y> 24 </y> <z> -48 </z> </location>
      <spring_coeff unit="LBS/FT"> 6000 </spring_coeff> <damping_coeff unit="LBS/FT/SEC"> 600 </damping_coeff>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction> </contact>
  </ground_reactions>)";

std::string write(const std::string& name, bool gear) {
  // One folder per process: ctest runs the tests of this file side by side, each writing its aircraft.
  const fs::path dir = fs::temp_directory_path() / ("fdmkit_jsbsim_trim_" + std::to_string(::getpid())) / name;
  fs::create_directories(dir);
  std::string text = kAircraft;
  text.replace(text.find("GEAR"), 4, gear ? kGear : "");
  const fs::path p = dir / (name + ".xml");
  std::ofstream(p) << text;
  return p.string();
}

Environment flat_earth() {
  Environment env;
  env.earth.shape = EarthShape::Flat;
  env.earth.gravity = GravityModel::Constant;
  env.earth.rotating = false;
  env.ground_alt_msl = 0.0;
  return env;
}

struct Fixture {
  AircraftModelPtr model;
  Environment env = flat_earth();
  State x;
  explicit Fixture(bool gear = false) : model(load_jsbsim_aircraft(write(gear ? "trimmer_gear" : "trimmer", gear)).model), x(model->layout) {
    initialize_substates(*model, x);
    Workspace ws(*model);
    x.r_I() = Vec3(0.0, 0.0, -1000.0);
    x.set_q_IB(Eigen::Quaterniond::Identity());
    jsbsim_sample(*model, env, Controls{}, 0.0, ws, x);
  }
  double& prop(const std::string& p) {
    const int s = model->jsbsim->slot_of(p);
    EXPECT_GE(s, 0) << p;
    return jsbsim_properties(*model, x)[std::max(s, 0)];
  }
  double prop_of(const State& s, const std::string& p) const {
    return jsbsim_properties(*model, s)[model->jsbsim->slot_of(p)];
  }
};

// 60 m/s at sea level: qbar = 0.5 * 1.225 * 60^2 Pa.
JsbsimTrimPoint cruise(double phi = 0.0) {
  JsbsimTrimPoint p;
  p.position = {0.0, 0.0, 0.0};
  p.tas_mps = 60.0;
  p.psi_rad = 30.0 * kDeg;
  p.phi_rad = phi;
  return p;
}

struct ClosedForm {
  double alpha, elevator, throttle;
};
ClosedForm closed_form(double load_factor) {
  const double qbar_psf = 0.5 * 1.225 * 60.0 * 60.0 / (kLbf / (kFt * kFt));
  const double CL = load_factor * kWeightLbs / (qbar_psf * kAreaFt2);
  const double alpha = (CL - kCL0) / kCLa;
  const double drag = qbar_psf * kAreaFt2 * (kCD0 + kCDa2 * alpha * alpha);
  return {alpha, -(kCm0 + kCma * alpha) / kCmde, drag / kThrustMaxLbs};
}

TEST(JsbsimTrim, LongitudinalTrimMatchesTheClosedForm) {
  Fixture f;
  const JsbsimTrimResult r = jsbsim_trim(*f.model, f.env, Controls{}, f.x, 0.0, cruise(), 0);
  ASSERT_TRUE(r.converged) << r.reason;
  const ClosedForm c = closed_form(1.0);
  // JSBSim's tolerances: wdot 1e-3 ft/s^2 is a lift error of 1e-3/32.174 W, i.e. 3e-5 of CL,
  // about 6e-6 rad of alpha; the trim is solved well inside them.
  EXPECT_NEAR(r.alpha_rad, c.alpha, 1e-5);
  EXPECT_NEAR(r.theta_rad, c.alpha, 1e-5);  // level: theta = alpha
  EXPECT_NEAR(r.pitch_trim, c.elevator, 1e-5);
  EXPECT_NEAR(r.throttle, c.throttle, 1e-5);
  // The trimmed commands are in the property array; the FCS passed them through its actuator and
  // its lag filter settled (their steady state is their input).
  EXPECT_NEAR(f.prop_of(r.state, "fcs/pitch-trim-cmd-norm"), c.elevator, 1e-5);
  EXPECT_NEAR(f.prop_of(r.state, "fcs/elevator-pos-norm"), c.elevator, 1e-5);
  EXPECT_NEAR(f.prop_of(r.state, "fcs/elevator-indicator"), c.elevator, 1e-5);
  EXPECT_NEAR(f.prop_of(r.state, "fcs/throttle-cmd-norm"), c.throttle, 1e-5);
  for (const JsbsimTrimResidual& e : r.residuals) EXPECT_LE(std::abs(e.value), e.tolerance) << e.name;
}

TEST(JsbsimTrim, TrimmedStateStaysTrimmedWhenFlown) {
  // An equilibrium stays put: one second of flight from the trim (FCS memory settled, so its
  // actuator lag and filter start without a transient) keeps alpha and the speed.
  Fixture f;
  const JsbsimTrimResult r = jsbsim_trim(*f.model, f.env, Controls{}, f.x, 0.0, cruise(), 0);
  ASSERT_TRUE(r.converged) << r.reason;
  Scenario sc;
  sc.aircraft = f.model;
  sc.env = f.env;
  sc.dt = 1.0 / 120.0;
  sc.duration = 1.0;
  sc.initial.position = {0.0, 0.0, 0.0};
  sc.initial.v_EB_N = Vec3(60.0, 0.0, 0.0);
  sc.stop_below_alt_msl = -1000.0;  // level at sea level, contactless: the ground would end the run
  Simulation sim(sc);
  sim.set_state(r.state);
  for (int k = 0; k < 120; ++k) ASSERT_EQ(sim.step(), StepStatus::Ok);
  const Evaluation ev = sim.evaluate_now();
  EXPECT_NEAR(ev.air.alpha, r.alpha_rad, 1e-5);
  EXPECT_NEAR(ev.air.tas, 60.0, 1e-3);
  EXPECT_NEAR(f.prop_of(sim.state(), "fcs/elevator-pos-norm"), r.pitch_trim, 1e-6);
}

TEST(JsbsimTrim, FullTrimAlsoZeroesTheLateralAxes) {
  Fixture f;
  JsbsimTrimPoint p = cruise(5.0 * kDeg);  // a bank to start from: the full trim levels the wings
  const JsbsimTrimResult r = jsbsim_trim(*f.model, f.env, Controls{}, f.x, 0.0, p, 1);
  ASSERT_TRUE(r.converged) << r.reason;
  const ClosedForm c = closed_form(1.0);
  EXPECT_NEAR(r.alpha_rad, c.alpha, 1e-5);
  EXPECT_NEAR(r.pitch_trim, c.elevator, 1e-5);
  EXPECT_NEAR(r.throttle, c.throttle, 1e-5);
  EXPECT_NEAR(r.phi_rad, 0.0, 1e-5);
  EXPECT_NEAR(r.aileron, 0.0, 1e-5);
  EXPECT_NEAR(r.rudder, 0.0, 1e-5);
  EXPECT_NEAR(r.psi_rad, 30.0 * kDeg, 1e-12);  // the heading is held
}

TEST(JsbsimTrim, LevelTurnHasTheLoadFactorAndTurnRateOfItsBank) {
  Fixture f;
  const double phi = 30.0 * kDeg;
  Fixture g;
  const JsbsimTrimResult r = jsbsim_trim(*g.model, g.env, Controls{}, g.x, 0.0, cruise(phi), 5);
  ASSERT_TRUE(r.converged) << r.reason;
  const ClosedForm c = closed_form(1.0 / std::cos(phi));
  EXPECT_NEAR(r.phi_rad, phi, 1e-12);  // held
  EXPECT_NEAR(r.alpha_rad, c.alpha, 1e-5);
  EXPECT_NEAR(r.pitch_trim, c.elevator, 1e-5);
  EXPECT_NEAR(r.throttle, c.throttle, 1e-5);
  // JSBSim's turn rate g tan(phi) / V takes the body's bank for the wind axes' one, so the turn
  // needs a little sideslip (of order alpha^2 / 2 relative: below 1e-3 rad here); the rolling and
  // yawing moments are zero at it: Cl = -0.1 beta + 0.2 da = 0, Cn = 0.1 beta - 0.15 dr = 0.
  EXPECT_LT(std::abs(r.beta_rad), 1e-3);
  EXPECT_NEAR(r.aileron, 0.5 * r.beta_rad, 1e-6);
  EXPECT_NEAR(r.rudder, r.beta_rad / 1.5, 1e-6);
  // The heading rate of the trimmed body rates: (q sin(phi) + r cos(phi)) / cos(theta).
  const Vec3 w = r.state.w_IB_B();
  const double psidot = (w.y() * std::sin(r.phi_rad) + w.z() * std::cos(r.phi_rad)) / std::cos(r.theta_rad);
  EXPECT_NEAR(psidot, kG * std::tan(phi) / 60.0, 1e-9);
  // Level: gamma = 0 gives tan(theta) = (sin(phi) sin(beta) + cos(phi) sin(alpha) cos(beta)) / (cos(alpha) cos(beta)).
  const double a = r.alpha_rad, b = r.beta_rad;
  EXPECT_NEAR(std::tan(r.theta_rad), (std::sin(phi) * std::sin(b) + std::cos(phi) * std::sin(a) * std::cos(b)) / (std::cos(a) * std::cos(b)), 1e-9);
}

TEST(JsbsimTrim, GroundTrimRestsOnTheSprings) {
  Fixture f(true);
  JsbsimTrimPoint p;
  p.position = {0.0, 0.0, 10.0};  // starts 10 m up, pitched and banked
  p.theta_rad = 2.0 * kDeg;
  p.phi_rad = 3.0 * kDeg;
  p.psi_rad = 0.0;
  const JsbsimTrimResult r = jsbsim_trim(*f.model, f.env, Controls{}, f.x, 0.0, p, 2);
  ASSERT_TRUE(r.converged) << r.reason;
  const double k_sum = (4000.0 + 2.0 * 6000.0) * kLbf / kFt;  // N/m
  const double compression = kWeightLbs * kLbf / k_sum;        // W / sum k, every spring alike
  EXPECT_NEAR(r.theta_rad, 0.0, 1e-5);
  EXPECT_NEAR(r.phi_rad, 0.0, 1e-5);
  EXPECT_NEAR(r.alt_m, 4.0 * kFt - compression, 1e-5);
}

TEST(JsbsimTrim, TooLittleThrustFailsNamingTheResidualAndTheThrottle) {
  Fixture f;
  f.prop("propulsion/max-thrust-lbs") = 50.0;  // the drag is about 140 lbs
  const JsbsimTrimResult r = jsbsim_trim(*f.model, f.env, Controls{}, f.x, 0.0, cruise(), 0);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.reason.find("udot stays at"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("throttle at its upper limit 1"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("longitudinal trim (mode 0)"), std::string::npos) << r.reason;
  // JSBSim restores the controls on failure: the state is the one given.
  EXPECT_EQ(f.prop_of(r.state, "fcs/throttle-cmd-norm"), f.prop("fcs/throttle-cmd-norm"));
}

TEST(JsbsimTrim, CustomAndNoneChangeNothingAndIllegalModesAreRefused) {
  Fixture f;
  for (int mode : {4, 6}) {
    const JsbsimTrimResult r = jsbsim_trim(*f.model, f.env, Controls{}, f.x, 0.0, cruise(), mode);
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.state.x, f.x.x);
    EXPECT_EQ(r.state.d, f.x.d);
  }
  EXPECT_THROW(jsbsim_trim(*f.model, f.env, Controls{}, f.x, 0.0, cruise(), 7), RunError);
  EXPECT_THROW(jsbsim_trim(*f.model, f.env, Controls{}, f.x, 0.0, cruise(), -1), RunError);
}

TEST(JsbsimTrim, FcsInTrimPassesActuatorsAndSettlesFilters) {
  // fcs_run's trimming (JSBSim's trim status): the rate-limited, lagged actuator reaches its input
  // in one frame; the lag filter gives its steady state, its input.
  Fixture f;
  f.prop("fcs/pitch-trim-cmd-norm") = 0.8;
  Workspace ws(*f.model);
  jsbsim_sample(*f.model, f.env, Controls{}, 1.0 / 120.0, ws, f.x, false, true);
  EXPECT_DOUBLE_EQ(f.prop("fcs/elevator-pos-norm"), 0.8);
  EXPECT_DOUBLE_EQ(f.prop("fcs/elevator-indicator"), 0.8);
  // Not trimming: the rate limit (0.5 per s) holds the next step of the command to 0.5/120.
  f.prop("fcs/pitch-trim-cmd-norm") = 0.0;
  jsbsim_sample(*f.model, f.env, Controls{}, 2.0 / 120.0, ws, f.x);
  EXPECT_NEAR(f.prop("fcs/elevator-pos-norm"), 0.8 - 0.5 / 120.0, 1e-12);
}

// fcs_run's trimming against JSBSim's trim semantics and the filters' steady states: the DC gain
// of (c1 s + c2) / (c3 s + c4) is c2 / c4, of (c1 s^2 + c2 s + c3) / (c4 s^2 + c5 s + c6) c3 / c6, of a
// washout 0; a settled filter's Tustin recurrence is at its fixed point, so ordinary frames with
// the same input keep the output.
TEST(JsbsimTrimFcs, FiltersGiveTheirSteadyStateAndStayThere) {
  test::FcsBuilder b;
  const int x = b.signal("x");
  const int ll = b.add(FcsKind::LeadLag, "ll", {{x, false}});
  const std::array<double, 4> cl{0.5, 3.0, 0.25, 2.0};
  for (std::size_t i = 0; i < 4; ++i) b.at(ll).c[i] = b.number(cl[i]);
  const int wo = b.add(FcsKind::Washout, "wo", {{x, false}});
  b.at(wo).c[0] = b.number(1.5);
  const int so = b.add(FcsKind::SecondOrder, "so", {{x, false}});
  const std::array<double, 6> c2{0.0, 1.0, 8.0, 1.0, 2.4, 16.0};
  for (std::size_t i = 0; i < 6; ++i)
    if (c2[i] != 0.0) b.at(so).c[i] = b.number(c2[i]);
  b.done(0.01);
  b[x] = 0.7;
  fcs_run(b.f, b.s.data(), b.st.data(), b.dt, 0, /*trimming=*/true);
  EXPECT_DOUBLE_EQ(b.out(ll), 0.7 * 3.0 / 2.0);
  EXPECT_DOUBLE_EQ(b.out(wo), 0.0);
  EXPECT_DOUBLE_EQ(b.out(so), 0.7 * 8.0 / 16.0);
  for (int k = 0; k < 50; ++k) b.run();
  EXPECT_NEAR(b.out(ll), 0.7 * 3.0 / 2.0, 1e-12);
  EXPECT_NEAR(b.out(wo), 0.0, 1e-12);
  EXPECT_NEAR(b.out(so), 0.7 * 8.0 / 16.0, 1e-12);
}

TEST(JsbsimTrimFcs, IntegratorsHoldAndKinematicsReachTheirInput) {
  test::FcsBuilder b;
  const int e = b.signal("e");
  const int in = b.add(FcsKind::Integrator, "i", {{e, false}});
  b.at(in).ki = b.number(2.0);
  const int f = b.signal("f", 1.0);
  const int k = b.add(FcsKind::Kinematic, "flaps", {{f, false}});
  b.at(k).detents = {0.0, 10.0, 30.0};
  b.at(k).transition_times_s = {0.0, 2.0, 4.0};
  b.done(0.01);
  b[e] = 1.0;
  for (int n = 0; n < 10; ++n) b.run();
  // Trapezoidal from a zero input memory: ki dt (0.5 + 9) = 0.19.
  EXPECT_NEAR(b.out(in), 2.0 * 0.01 * 9.5, 1e-12);
  b[e] = 5.0;
  for (int n = 0; n < 3; ++n) fcs_run(b.f, b.s.data(), b.st.data(), b.dt, 10 + n, /*trimming=*/true);
  EXPECT_NEAR(b.out(in), 0.19, 1e-12);  // held (fdmkit's choice: JSBSim would integrate on)
  EXPECT_DOUBLE_EQ(b.out(k), 30.0);     // FGKinemat in trim: the input at once
  b.run();  // then trapezoidal from the trim's input memory: + ki dt (5 + 5) / 2
  EXPECT_NEAR(b.out(in), 0.19 + 2.0 * 0.01 * 5.0, 1e-12);
}

TEST(JsbsimTrim, PullUpAtOneGIsTheLevelTrim) {
  // Mode 3 at the default load factor 1: q = g (n - cos(gamma)) / V = 0, and its equations (load
  // factor, heading = track) give the level flight of modes 0 and 1.
  Fixture f;
  const JsbsimTrimResult r = jsbsim_trim(*f.model, f.env, Controls{}, f.x, 0.0, cruise(), 3);
  ASSERT_TRUE(r.converged) << r.reason;
  const ClosedForm c = closed_form(1.0);
  EXPECT_NEAR(r.alpha_rad, c.alpha, 1e-5);
  EXPECT_NEAR(r.pitch_trim, c.elevator, 1e-5);
  EXPECT_NEAR(r.throttle, c.throttle, 1e-5);
  EXPECT_NEAR(r.beta_rad, 0.0, 1e-5);
  EXPECT_NEAR(r.phi_rad, 0.0, 1e-5);
}

// A JSBSim root holding the aircraft, an initialisation file and a script that trims.
std::string write_script(const std::string& name, const std::string& events) {
  const fs::path root = fs::temp_directory_path() / ("fdmkit_jsbsim_trim_scripts_" + std::to_string(::getpid())) / name;
  fs::create_directories(root / "aircraft" / "trimmer");
  fs::create_directories(root / "scripts");
  std::string text = kAircraft;
  text.replace(text.find("GEAR"), 4, "");
  std::ofstream(root / "aircraft" / "trimmer" / "trimmer.xml") << text;
  std::ofstream(root / "aircraft" / "trimmer" / "cruise.xml")
      << "<?xml version=\"1.0\"?>\n<initialize name=\"cruise\">\n  <vt unit=\"FT/SEC\"> 196.85 </vt>\n"
      << "  <latitude unit=\"DEG\"> 47 </latitude>\n  <longitude unit=\"DEG\"> 122 </longitude>\n"
      << "  <psi unit=\"DEG\"> 200 </psi>\n  <altitude unit=\"FT\"> 1000 </altitude>\n</initialize>\n";
  const fs::path script = root / "scripts" / (name + ".xml");
  std::ofstream(script) << "<?xml version=\"1.0\"?>\n<runscript name=\"" << name << "\">\n"
                        << "  <use aircraft=\"trimmer\" initialize=\"cruise\"/>\n"
                        << "  <run start=\"0.0\" end=\"1.0\" dt=\"0.008333333333333333\">\n" << events
                        << "  </run>\n</runscript>\n";
  return script.string();
}

TEST(JsbsimTrimScript, DoSimpleTrimTrimsAtTheInitialConditionAndTheRunGoesOn) {
  const std::string path = write_script("trims", R"(    <event name="Trim">
      <condition> simulation/sim-time-sec ge 0.5 </condition>
      <set name="simulation/do_simple_trim" value="1"/>
    </event>
)");
  JsbsimScriptOptions o;
  o.out_csv = (fs::temp_directory_path() / ("fdmkit_jsbsim_trim_script_" + std::to_string(::getpid()) + ".csv")).string();
  JsbsimScript s = load_jsbsim_script(path, o);
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].sets[0].target, JsbTarget::Trim);
  JsbsimRunOptions ro;
  ro.quiet = true;
  ro.jsbsim_properties = {"aero/alpha-rad", "aero/qbar-psf", "fcs/throttle-cmd-norm"};
  const RunSummary r = run_jsbsim_script(s, ro);
  EXPECT_NEAR(r.end_time_s, 1.0, 1e-9);
  // After the trim the lift carries the weight: alpha = (W / (qbar S) - CL0) / CLa at the row's
  // qbar. The weight JSBSim's trim balances is m times the local gravity of the rotating J2 Earth
  // at 47 deg, 0.2 % below g0 (less the centripetal term): 0.2 % of CL = 1e-3 is 2e-4 rad.
  std::ifstream in(o.out_csv);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> cols;
  for (std::size_t a = 0, b; a <= header.size(); a = b + 1) {
    b = header.find(',', a);
    if (b == std::string::npos) b = header.size();
    cols.push_back(header.substr(a, b - a));
  }
  auto col = [&](const std::string& n) { return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), n) - cols.begin()); };
  bool seen = false;
  while (std::getline(in, line)) {
    std::vector<double> v;
    for (std::size_t a = 0, b; a <= line.size(); a = b + 1) {
      b = line.find(',', a);
      if (b == std::string::npos) b = line.size();
      v.push_back(std::atof(line.substr(a, b - a).c_str()));
    }
    if (std::abs(v[0] - 0.6) > 1e-6) continue;
    seen = true;
    const double qbar = v[col("aero/qbar-psf")];
    const double alpha = (kWeightLbs / (qbar * kAreaFt2) - kCL0) / kCLa;
    EXPECT_NEAR(v[col("aero/alpha-rad")], alpha, 3e-4);
    EXPECT_GT(v[col("fcs/throttle-cmd-norm")], 0.05);
  }
  EXPECT_TRUE(seen);
}

TEST(JsbsimTrimScript, FailedTrimStopsTheRunNamingScriptEventAndMode) {
  const std::string path = write_script("fails", R"(    <event name="Weak engine">
      <condition> simulation/sim-time-sec ge 0.0 </condition>
      <set name="propulsion/max-thrust-lbs" value="50"/>
    </event>
    <event name="Trim">
      <condition> simulation/sim-time-sec ge 0.5 </condition>
      <set name="simulation/do_simple_trim" value="0"/>
    </event>
)");
  JsbsimScript s = load_jsbsim_script(path);
  JsbsimRunOptions ro;
  ro.quiet = true;
  try {
    run_jsbsim_script(s, ro);
    FAIL() << "the trim should have failed";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fails.xml"), std::string::npos) << what;
    EXPECT_NE(what.find("event 'Trim'"), std::string::npos) << what;
    EXPECT_NE(what.find("do_simple_trim = 0"), std::string::npos) << what;
    EXPECT_NE(what.find("udot stays at"), std::string::npos) << what;
  }
}

TEST(JsbsimTrimScript, AModeOutsideZeroToSixIsRefusedWhenRead) {
  const std::string path = write_script("illegal", R"(    <event name="Trim">
      <condition> simulation/sim-time-sec ge 0.5 </condition>
      <set name="simulation/do_simple_trim" value="9"/>
    </event>
)");
  try {
    load_jsbsim_script(path);
    FAIL() << "mode 9 should be refused";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("trim mode 0 to 6"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fdmkit
