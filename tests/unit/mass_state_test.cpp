// Mass properties of the moment and the tanks' drain (src/dynamics/mass_state.cpp), and their
// effect on a run. Oracles: the weighted mean and the parallel-axis theorem worked by hand about
// the centre of mass (the code sums about the body origin and shifts); central differences of the
// inertia; the closed-form fuel burn tsfc * T * t; conservation of I w for a symmetric spinning
// body losing mass, w(t) = I0 w0 / I(t).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "fdmkit/dynamics/mass_state.hpp"
#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/io/toml_reader.hpp"
#include "fdmkit/sim/simulation.hpp"

namespace fdmkit {
namespace {

// An invented twin with two wing tanks, a centre tank given by volume and two point masses.
constexpr const char* kTwin = R"(
name = "fuel test twin"
[mass]
mass_kg = 1000.0
ixx_kgm2 = 1000.0
iyy_kgm2 = 2000.0
izz_kgm2 = 2500.0
ixz_kgm2 = 100.0
cg_m = [1.0, 0.0, 0.1]
[reference]
wing_area_m2 = 10.0
span_m = 10.0
chord_m = 1.0
aero_reference_point_m = [1.0, 0.0, 0.0]
[[engine]]
name = "left"
type = "simple"
position_m = [0.0, -1.5, 0.0]
thrust_axis_body = [1.0, 0.0, 0.0]
max_thrust_n = 1000.0
tsfc_kg_per_ns = 2.0e-5
[[engine]]
name = "right"
type = "simple"
position_m = [0.0, 1.5, 0.0]
thrust_axis_body = [1.0, 0.0, 0.0]
max_thrust_n = 1000.0
tsfc_kg_per_ns = 2.0e-5
[[point_mass]]
name = "pilot"
mass_kg = 80.0
position_m = [2.0, -0.3, -0.5]
ixx_kgm2 = 5.0
iyy_kgm2 = 6.0
izz_kgm2 = 3.0
[[point_mass]]
name = "cargo"
mass_kg = 100.0
position_m = [-1.0, 0.0, 0.2]
[[tank]]
name = "left_wing"
capacity_kg = 90.0
position_m = [1.2, -2.0, 0.0]
size_m = [0.6, 2.0, 0.2]
feeds = ["left"]
priority = 1
[[tank]]
name = "right_wing"
capacity_kg = 90.0
position_m = [1.2, 2.0, 0.0]
size_m = [0.6, 2.0, 0.2]
feeds = ["right"]
priority = 1
[[tank]]
name = "centre"
volume_l = 100.0
fuel = "jet_a"
position_m = [0.8, 0.0, 0.3]
size_m = [1.0, 1.0, 0.4]
)";

AircraftModelPtr compile_text(const std::string& text) {
  return compile_aircraft(parse_toml_string(text, "twin.toml"), "twin.toml");
}

// Jet fuel's standard weight, 6.7 lb per US gallon (FAA-H-8083-30, ch. 4), in kg per litre.
const double kJetA = 6.7 * 0.45359237 / 3.785411784;

struct Part {
  double m;
  Vec3 p;
  Mat3 own;  // inertia about its own centre, tensor form
};

Mat3 box(double m, double lx, double ly, double lz) {
  return Vec3(m * (ly * ly + lz * lz) / 12.0, m * (lx * lx + lz * lz) / 12.0, m * (lx * lx + ly * ly) / 12.0)
      .asDiagonal();
}

// The parts of kTwin with `f` kg in each tank.
std::vector<Part> twin_parts(double left, double right, double centre) {
  Mat3 empty;
  empty << 1000.0, 0.0, -100.0, 0.0, 2000.0, 0.0, -100.0, 0.0, 2500.0;  // Ixz = +100 enters as -100
  return {{1000.0, Vec3(1.0, 0.0, 0.1), empty},
          {80.0, Vec3(2.0, -0.3, -0.5), Vec3(5.0, 6.0, 3.0).asDiagonal()},
          {100.0, Vec3(-1.0, 0.0, 0.2), Mat3::Zero()},
          {left, Vec3(1.2, -2.0, 0.0), box(left, 0.6, 2.0, 0.2)},
          {right, Vec3(1.2, 2.0, 0.0), box(right, 0.6, 2.0, 0.2)},
          {centre, Vec3(0.8, 0.0, 0.3), box(centre, 1.0, 1.0, 0.4)}};
}

// By hand, about the centre of mass directly: Ixx = sum own_xx + m (dy^2 + dz^2), the product
// entries -m dx dy ... (the textbook component form, not the code's origin-then-shift).
void expect_hand_mass(const MassProperties& got, const std::vector<Part>& parts, const char* what) {
  double m = 0.0;
  Vec3 mx = Vec3::Zero();
  for (const Part& q : parts) {
    m += q.m;
    mx += q.m * q.p;
  }
  const Vec3 c = mx / m;
  Mat3 I = Mat3::Zero();
  for (const Part& q : parts) {
    const Vec3 d = q.p - c;
    I(0, 0) += q.own(0, 0) + q.m * (d.y() * d.y() + d.z() * d.z());
    I(1, 1) += q.own(1, 1) + q.m * (d.x() * d.x() + d.z() * d.z());
    I(2, 2) += q.own(2, 2) + q.m * (d.x() * d.x() + d.y() * d.y());
    I(0, 1) += q.own(0, 1) - q.m * d.x() * d.y();
    I(0, 2) += q.own(0, 2) - q.m * d.x() * d.z();
    I(1, 2) += q.own(1, 2) - q.m * d.y() * d.z();
  }
  I(1, 0) = I(0, 1);
  I(2, 0) = I(0, 2);
  I(2, 1) = I(1, 2);
  EXPECT_NEAR(got.mass, m, 1e-9) << what;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got.cg_B[i], c[i], 1e-12) << what << " cg " << i;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(got.inertia_B(i, j), I(i, j), 1e-9) << what << " I " << i << j;
  EXPECT_TRUE((got.inertia_inv_B * got.inertia_B).isIdentity(1e-12)) << what;
}

// Offset of the first tank's fuel in kTwin's state (its layout: the rigid body, then the tanks).
std::size_t twin_tank(int i) {
  static const int first = compile_text(kTwin)->layout.tank;
  return static_cast<std::size_t>(first + i);
}

State with_fuel(double a, double b, double c) {
  State x(compile_text(kTwin)->layout);
  x.x[twin_tank(0)] = a;
  x.x[twin_tank(1)] = b;
  x.x[twin_tank(2)] = c;
  return x;
}

// Drain rates of every tank as a vector.
std::vector<double> drain(const AircraftModel& m, const State& x, const double* flow) {
  std::vector<double> r(m.tanks.size());
  tank_drain_rates(m, x, flow, r.data());
  return r;
}

TEST(MassState, CgAndInertiaByHandAtFullHalfAndNoFuel) {
  const AircraftModelPtr m = compile_text(kTwin);
  ASSERT_EQ(m->tanks.size(), 3u);
  const double centre = 100.0 * kJetA;
  EXPECT_NEAR(m->tanks[2].capacity, centre, 1e-9);
  // The model's mass: full tanks (the default) and the point masses.
  expect_hand_mass(m->mass, twin_parts(90.0, 90.0, centre), "full (model)");
  // The empty aircraft is the file's [mass].
  EXPECT_DOUBLE_EQ(m->empty_mass.mass, 1000.0);
  // During a run: the fuel in the state.
  expect_hand_mass(mass_properties(*m, with_fuel(45.0, 45.0, 0.5 * centre)), twin_parts(45.0, 45.0, 0.5 * centre),
                   "half");
  expect_hand_mass(mass_properties(*m, with_fuel(90.0, 20.0, 0.0)), twin_parts(90.0, 20.0, 0.0), "asymmetric");
  expect_hand_mass(mass_properties(*m, with_fuel(0.0, 0.0, 0.0)), twin_parts(0.0, 0.0, 0.0), "no fuel");
  // At the initial fuel the run's mass is the model's, bit for bit (trim flies the same mass).
  const MassProperties at_initial = mass_properties(*m, with_fuel(90.0, 90.0, m->tanks[2].capacity));
  EXPECT_EQ(at_initial.mass, m->mass.mass);
  EXPECT_EQ(at_initial.inertia_B, m->mass.inertia_B);
}

TEST(MassState, HalfFuelFromTheFileAndFromTheScenario) {
  // initial_frac in the file: both wing tanks (the two with priority = 1) half full.
  std::string half = kTwin;
  const std::string key = "priority = 1\n";
  for (std::size_t n = half.find(key); n != std::string::npos; n = half.find(key, n + 1))
    half.insert(n + key.size(), "initial_frac = 0.5\n");
  const AircraftModelPtr m = compile_text(half);
  const double centre = 100.0 * kJetA;
  expect_hand_mass(m->mass, twin_parts(45.0, 45.0, centre), "wings half in the file");

  // A scenario's [initial.fuel] overrides per tank, in kg or as a fraction.
  const AircraftModelPtr full = compile_text(kTwin);
  const std::string s = "duration_s = 1.0\ndt_s = 0.01\n[environment]\nearth = \"flat\"\n"
                        "[initial]\nalt_msl_m = 1000.0\ntas_mps = 50.0\n[initial.fuel]\n"
                        "left_wing_kg = 45.0\nright_wing_frac = 0.5\ncentre_frac = 0.5\n";
  const Scenario sc = compile_scenario(parse_toml_string(s, "s.toml"), "s.toml", ".", full);
  expect_hand_mass(sc.aircraft->mass, twin_parts(45.0, 45.0, 0.5 * centre), "scenario half");
  EXPECT_DOUBLE_EQ(full->mass.mass, 1180.0 + 180.0 + centre);  // the shared model is unchanged
  // And a run of that scenario starts with that fuel.
  Simulation sim(sc);
  EXPECT_DOUBLE_EQ(sim.state().x[twin_tank(0)], 45.0);
  EXPECT_DOUBLE_EQ(sim.state().x[twin_tank(2)], 0.5 * centre);
}

TEST(MassState, WithoutTanksTheModelsMassIsTheFilesMass) {
  const AircraftModelPtr m = load_aircraft(std::string(FDMKIT_SOURCE_DIR) + "/aircraft/aerosonde.toml");
  EXPECT_TRUE(m->tanks.empty());
  EXPECT_DOUBLE_EQ(m->mass.mass, 11.0);  // aircraft/aerosonde.toml [mass]
  EXPECT_EQ(m->empty_mass.inertia_B, m->mass.inertia_B);
  State x(m->layout);
  initialize_fuel(*m, x);
  EXPECT_EQ(mass_properties(*m, x).mass, m->mass.mass);
  EXPECT_TRUE(engine_has_fuel(*m, x, 0));
}

TEST(MassState, InertiaRateIsTheDerivativeOfTheInertiaAboutTheMovingCg) {
  const AircraftModelPtr m = compile_text(kTwin);
  const State x = with_fuel(60.0, 30.0, 40.0);
  const std::vector<double> rate{-0.3, -0.1, -0.7};  // uneven: the centre of mass moves
  const double h = 1e-3;
  State xp = x, xm = x;
  for (int i = 0; i < 3; ++i) {
    xp.x[twin_tank(i)] += h * rate[i];
    xm.x[twin_tank(i)] -= h * rate[i];
  }
  const Mat3 numeric = (mass_properties(*m, xp).inertia_B - mass_properties(*m, xm).inertia_B) / (2.0 * h);
  const Mat3 analytic = inertia_rate(*m, mass_properties(*m, x), rate.data());
  EXPECT_GT(analytic.norm(), 1.0);
  EXPECT_LT((analytic - numeric).norm(), 1e-6 * analytic.norm()) << analytic << "\n" << numeric;
}

TEST(MassState, EnginesDrawFromTheirLowestPriorityTanksInProportionToCapacity) {
  const AircraftModelPtr m = compile_text(kTwin);
  const double flow[2] = {0.02, 0.01};
  // The centre tank (priority 0, feeds both) supplies both engines while it has fuel.
  std::vector<double> r = drain(*m, with_fuel(90.0, 90.0, 10.0), flow);
  EXPECT_DOUBLE_EQ(r[0], 0.0);
  EXPECT_DOUBLE_EQ(r[1], 0.0);
  EXPECT_DOUBLE_EQ(r[2], -0.03);
  // Empty: each engine draws from its own wing tank.
  r = drain(*m, with_fuel(90.0, 90.0, 0.0), flow);
  EXPECT_DOUBLE_EQ(r[0], -0.02);
  EXPECT_DOUBLE_EQ(r[1], -0.01);
  EXPECT_DOUBLE_EQ(r[2], 0.0);
  // Left wing dry as well: the left engine has no fuel and its flow is not drawn.
  const State dry = with_fuel(0.0, 90.0, 0.0);
  r = drain(*m, dry, flow);
  EXPECT_DOUBLE_EQ(r[0], 0.0);
  EXPECT_DOUBLE_EQ(r[1], -0.01);
  EXPECT_FALSE(engine_has_fuel(*m, dry, 0));
  EXPECT_TRUE(engine_has_fuel(*m, dry, 1));

  // Equal priorities share in proportion to capacity: 30 kg and 90 kg tanks, 1 : 3.
  const std::string shared = R"(
name = "shared"
[mass]
mass_kg = 500.0
ixx_kgm2 = 100.0
iyy_kgm2 = 100.0
izz_kgm2 = 150.0
cg_m = [0.0, 0.0, 0.0]
[reference]
wing_area_m2 = 5.0
span_m = 5.0
chord_m = 1.0
aero_reference_point_m = [0.0, 0.0, 0.0]
[[engine]]
type = "simple"
position_m = [0.0, 0.0, 0.0]
thrust_axis_body = [1.0, 0.0, 0.0]
max_thrust_n = 1000.0
[[tank]]
name = "a"
capacity_kg = 30.0
initial_kg = 5.0
position_m = [0.0, -1.0, 0.0]
[[tank]]
name = "b"
capacity_kg = 90.0
position_m = [0.0, 1.0, 0.0]
)";
  const AircraftModelPtr s = compile_text(shared);
  const double one[1] = {0.04};
  State x(s->layout);
  initialize_fuel(*s, x);
  r = drain(*s, x, one);
  EXPECT_DOUBLE_EQ(r[0], -0.01);
  EXPECT_DOUBLE_EQ(r[1], -0.03);
}

// ---------------------------------------------------------------- runs

Scenario still_air(AircraftModelPtr m, double throttle) {
  Scenario s;
  s.aircraft = std::move(m);
  s.env.earth.shape = EarthShape::Flat;
  s.env.earth.gravity = GravityModel::Constant;
  s.env.earth.rotating = false;
  s.env.earth.constant_gravity = 0.0;  // thrust alone: the flight condition stays the same
  s.initial.position = {0.0, 0.0, 1000.0};
  s.initial.attitude_N = {0.0, 0.0, 0.0};
  s.initial.v_EB_N = Vec3::Zero();
  s.initial.w_B = Vec3::Zero();
  s.base_controls[Control::Throttle] = throttle;
  s.duration = 1000.0;
  s.dt = 0.01;
  s.integrator = IntegratorKind::RK4;
  return s;
}

TEST(FuelRun, FuelBurntIsTsfcTimesThrustTimesTime) {
  // kTwin at half throttle: 500 N per engine, 2e-5 kg/(N s): 0.01 kg/s each, 0.02 kg/s in all.
  const AircraftModelPtr m = compile_text(kTwin);
  Simulation sim(still_air(m, 0.5));
  const double centre0 = m->tanks[2].capacity;  // 80.28 kg: lasts 4014 s
  double lowest = 1e9;
  while (sim.time() < 100.0 - 1e-9) {
    ASSERT_EQ(sim.step(), StepStatus::Ok);
    for (int i = 0; i < 3; ++i) lowest = std::min(lowest, sim.state().x[twin_tank(i)]);
  }
  const double burnt = 2.0e-5 * 500.0 * 2.0 * 100.0;  // tsfc T t over both engines: 2 kg
  const State& x = sim.state();
  EXPECT_NEAR(centre0 - x.x[twin_tank(2)], burnt, 1e-9);  // all from the centre tank (priority 0)
  EXPECT_DOUBLE_EQ(x.x[twin_tank(0)], 90.0);
  EXPECT_DOUBLE_EQ(x.x[twin_tank(1)], 90.0);
  EXPECT_NEAR(sim.evaluate_now().mass.mass, m->mass.mass - burnt, 1e-9);
  EXPECT_GE(lowest, 0.0);
}

TEST(FuelRun, ATankRunningDryStopsItsDrainAndTheEngineHasNoFuel) {
  // The centre tank holds 1 kg (shared by both engines, 0.02 kg/s: dry at 50 s); then each engine
  // draws from its wing tank, of which the left holds 0.3 kg (dry 30 s later, at 80 s).
  const AircraftModelPtr full = compile_text(kTwin);
  const std::string s = "duration_s = 200.0\ndt_s = 0.01\n[environment]\nearth = \"flat\"\n"
                        "[initial]\nalt_msl_m = 1000.0\n[initial.fuel]\n"
                        "centre_kg = 1.0\nleft_wing_kg = 0.3\n";
  Scenario sc = compile_scenario(parse_toml_string(s, "s.toml"), "s.toml", ".", full);
  sc.env.earth.constant_gravity = 0.0;
  sc.base_controls[Control::Throttle] = 0.5;
  Simulation sim(sc);
  const AircraftModel& m = *sc.aircraft;
  bool left_had_fuel_at_79 = false;
  double lowest = 1e9;
  while (sim.time() < 120.0 - 1e-9) {
    ASSERT_EQ(sim.step(), StepStatus::Ok);
    ASSERT_TRUE(sim.state().all_finite());
    for (int i = 0; i < 3; ++i) lowest = std::min(lowest, sim.state().x[twin_tank(i)]);
    if (std::abs(sim.time() - 79.0) < 1e-9) left_had_fuel_at_79 = engine_has_fuel(m, sim.state(), 0);
  }
  const State& x = sim.state();
  EXPECT_GE(lowest, 0.0);  // never below zero
  EXPECT_TRUE(left_had_fuel_at_79);
  EXPECT_EQ(x.x[twin_tank(0)], 0.0);
  EXPECT_EQ(x.x[twin_tank(2)], 0.0);
  EXPECT_FALSE(engine_has_fuel(m, x, 0));
  EXPECT_TRUE(engine_has_fuel(m, x, 1));
  // The right wing fed the right engine from 50 s on: 0.01 kg/s for 70 s, within one step's flow
  // of the instant the centre tank ran dry.
  EXPECT_NEAR(90.0 - x.x[twin_tank(1)], 0.7, 2.0 * 0.01 * 0.01);
  // The left engine's flow (the Simple engine still reports it) drains nothing any more.
  const Evaluation ev = sim.evaluate_now();
  const std::vector<double> r = drain(m, x, ev.fuel_flow_kgps.data());
  EXPECT_EQ(r[0], 0.0);
  EXPECT_EQ(r[2], 0.0);
  EXPECT_DOUBLE_EQ(r[1], -ev.fuel_flow_kgps[1]);
}

TEST(FuelRun, TanksNeverGoBelowZeroNorRefillWithAnyIntegrator) {
  // The centre tank (1 kg, 0.02 kg/s) runs dry at 50 s; a multistep method's history must not put
  // fuel back into it, and no tank ever rises or goes negative.
  const AircraftModelPtr full = compile_text(kTwin);
  auto m = std::make_shared<AircraftModel>(*full);
  m->tanks[2].initial = 1.0;
  m->mass = loaded_mass_properties(*m, std::vector<double>{90.0, 90.0, 1.0});
  for (const IntegratorKind integ : {IntegratorKind::RK4, IntegratorKind::RK45, IntegratorKind::AB2,
                                     IntegratorKind::AB3, IntegratorKind::Euler}) {
    Scenario s = still_air(m, 0.5);
    s.integrator = integ;
    Simulation sim(s);
    State last = sim.state();
    bool monotonic = true, nonnegative = true;
    while (sim.time() < 60.0 - 1e-9) {
      ASSERT_EQ(sim.step(), StepStatus::Ok);
      for (int i = 0; i < 3; ++i) {
        monotonic &= sim.state().x[twin_tank(i)] <= last.x[twin_tank(i)];
        nonnegative &= sim.state().x[twin_tank(i)] >= 0.0;
      }
      last = sim.state();
    }
    const std::string name(integrator_name(integ));
    EXPECT_TRUE(monotonic) << name;
    EXPECT_TRUE(nonnegative) << name;
    EXPECT_EQ(sim.state().x[twin_tank(2)], 0.0) << name;
    // 10 s on the wing tanks after the centre ran dry: 0.1 kg each, within a step's flow or two.
    EXPECT_NEAR(90.0 - sim.state().x[twin_tank(0)], 0.1, 3.0 * 0.01 * 0.01) << name;
  }
}

TEST(FuelRun, ASpinningBodyLosingMassSymmetricallyKeepsIw) {
  // Two equal tanks at y = +-2 m (boxes 0.4 x 1 x 0.2 m) on an axisymmetric body spinning about z;
  // one engine on the x axis through the CG burns 1 kg/s: no external moment, so
  // d(Izz w)/dt = 0 and w(t) = Izz(0) w0 / Izz(t).
  const std::string text = R"(
name = "spinner"
[mass]
mass_kg = 200.0
ixx_kgm2 = 100.0
iyy_kgm2 = 100.0
izz_kgm2 = 150.0
cg_m = [0.0, 0.0, 0.0]
[reference]
wing_area_m2 = 1.0
span_m = 1.0
chord_m = 1.0
aero_reference_point_m = [0.0, 0.0, 0.0]
[[engine]]
name = "rocket"
type = "simple"
position_m = [-1.0, 0.0, 0.0]
thrust_axis_body = [1.0, 0.0, 0.0]
max_thrust_n = 1000.0
tsfc_kg_per_ns = 1.0e-3
[[tank]]
name = "port"
capacity_kg = 50.0
position_m = [0.0, -2.0, 0.0]
size_m = [0.4, 1.0, 0.2]
[[tank]]
name = "starboard"
capacity_kg = 50.0
position_m = [0.0, 2.0, 0.0]
size_m = [0.4, 1.0, 0.2]
)";
  const AircraftModelPtr m = compile_text(text);
  Scenario s = still_air(m, 1.0);
  s.initial.w_B = Vec3(0.0, 0.0, 1.0);
  s.initial.rates_frame = RatesFrame::Inertial;
  Simulation sim(s);
  const auto izz = [](double fuel) {  // both tanks together, by hand
    return 150.0 + fuel * (2.0 * 2.0) + fuel * (0.4 * 0.4 + 1.0 * 1.0) / 12.0;
  };
  const double w0 = 1.0, I0 = izz(100.0);
  while (sim.time() < 90.0 - 1e-9) ASSERT_EQ(sim.step(), StepStatus::Ok);
  const double fuel = 100.0 - 1.0 * 90.0;  // 1e-3 kg/(N s) x 1000 N x 90 s
  EXPECT_NEAR(total_fuel(sim.model(), sim.state()), fuel, 1e-9);
  const Vec3 w = sim.state().w_IB_B();
  const double expected = I0 * w0 / izz(fuel);  // 2.8 times the start
  EXPECT_GT(expected, 2.5);
  EXPECT_NEAR(w.z(), expected, 1e-8 * expected);
  EXPECT_NEAR(w.x(), 0.0, 1e-12);
  EXPECT_NEAR(w.y(), 0.0, 1e-12);
}

}  // namespace
}  // namespace fdmkit
