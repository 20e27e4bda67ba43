// [[tank]], [[point_mass]] (src/io/fuel_toml.cpp) and a scenario's [initial.fuel]
// (src/io/initial_fuel_toml.cpp): units, defaults, and one broken precondition per error case.
// Oracles: exact unit definitions (1 US gal = 3.785411784 L, 1 lbm = 0.45359237 kg) and the FAA
// standard fuel weights (6.0 lb/US gal avgas, 6.7 lb/US gal jet fuel; FAA-H-8083-30 ch. 4).
#include <gtest/gtest.h>

#include <string>

#include "fdmkit/dynamics/mass_state.hpp"
#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/io/toml_reader.hpp"

namespace fdmkit {
namespace {

constexpr const char* kBase = R"(
name = "tank test"
[mass]
mass_kg = 700.0
ixx_kgm2 = 1200.0
iyy_kgm2 = 1800.0
izz_kgm2 = 2700.0
cg_m = [1.0, 0.0, 0.0]
[reference]
wing_area_m2 = 16.0
span_m = 11.0
chord_m = 1.5
aero_reference_point_m = [1.0, 0.0, 0.0]
[[engine]]
name = "left"
type = "simple"
position_m = [0.0, -2.0, 0.0]
thrust_axis_body = [1.0, 0.0, 0.0]
max_thrust_n = 1000.0
[[engine]]
name = "right"
type = "simple"
position_m = [0.0, 2.0, 0.0]
thrust_axis_body = [1.0, 0.0, 0.0]
max_thrust_n = 1000.0
)";

AircraftModelPtr compile_text(const std::string& extra) {
  return compile_aircraft(parse_toml_string(std::string(kBase) + extra, "a.toml"), "a.toml");
}

constexpr double kUsGal = 3.785411784;  // L
constexpr double kLbm = 0.45359237;     // kg

TEST(FuelToml, CapacityByMassOrByVolumeAndFuel) {
  const auto m = compile_text(R"(
[[tank]]
name = "a"
capacity_lbm = 100.0
position_m = [1.0, -1.0, 0.0]
[[tank]]
name = "b"
volume_usgal = 26.5
fuel = "avgas_100ll"
position_m = [1.0, 1.0, 0.0]
[[tank]]
name = "c"
volume_l = 1000.0
fuel = "jet_a"
position_m = [1.0, 0.0, 0.0]
[[tank]]
name = "d"
volume_m3 = 0.5
density_kgpm3 = 790.0
position_m = [1.0, 0.0, 0.0]
)");
  ASSERT_EQ(m->tanks.size(), 4u);
  EXPECT_NEAR(m->tanks[0].capacity, 100.0 * kLbm, 1e-12);
  EXPECT_NEAR(m->tanks[1].capacity, 26.5 * 6.0 * kLbm, 1e-9);  // 26.5 US gal at 6.0 lb/gal: 72.1 kg
  EXPECT_NEAR(m->tanks[2].capacity, 1000.0 / kUsGal * 6.7 * kLbm, 1e-9);  // 0.803 kg/L
  EXPECT_NEAR(m->tanks[2].capacity, 802.8, 0.1);
  EXPECT_NEAR(m->tanks[3].capacity, 395.0, 1e-9);
  // Defaults: full, feeding every engine, priority 0.
  for (const auto& t : m->tanks) {
    EXPECT_EQ(t.initial, t.capacity) << t.name;
    EXPECT_EQ(t.feeds, std::vector<bool>({true, true})) << t.name;
    EXPECT_EQ(t.priority, 0) << t.name;
  }
  EXPECT_NEAR(m->mass.mass, 700.0 + 100.0 * kLbm + 26.5 * 6.0 * kLbm + 1000.0 / kUsGal * 6.7 * kLbm + 395.0, 1e-9);
}

TEST(FuelToml, InitialFeedsPriorityAndPointMasses) {
  const auto m = compile_text(R"(
[[point_mass]]
name = "pilot"
mass_lbm = 170.0
position_m = [1.5, 0.0, 0.0]
[[tank]]
name = "left"
capacity_kg = 80.0
initial_frac = 0.25
position_m = [1.0, -1.0, 0.0]
feeds = ["left"]
priority = 2
[[tank]]
name = "right"
capacity_kg = 80.0
initial_lbm = 100.0
position_m = [1.0, 1.0, 0.0]
feeds = ["right", "left"]
[[tank]]
name = "ballast"
capacity_kg = 10.0
position_m = [1.0, 0.0, 0.0]
feeds = []
)");
  EXPECT_DOUBLE_EQ(m->tanks[0].initial, 20.0);
  EXPECT_NEAR(m->tanks[1].initial, 100.0 * kLbm, 1e-12);
  EXPECT_EQ(m->tanks[0].feeds, std::vector<bool>({true, false}));
  EXPECT_EQ(m->tanks[1].feeds, std::vector<bool>({true, true}));
  EXPECT_EQ(m->tanks[2].feeds, std::vector<bool>({false, false}));
  EXPECT_EQ(m->tanks[0].priority, 2);
  ASSERT_EQ(m->point_masses.size(), 1u);
  EXPECT_NEAR(m->point_masses[0].mass, 170.0 * kLbm, 1e-12);
  EXPECT_NEAR(m->mass.mass, 700.0 + 170.0 * kLbm + 20.0 + 100.0 * kLbm + 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(m->empty_mass.mass, 700.0);
}

TEST(FuelToml, BadTanksAreRejectedNamingTheKey) {
  const std::string tank = "[[tank]]\nname = \"t\"\nposition_m = [0.0, 0.0, 0.0]\n";
  struct Bad {
    std::string extra, key, expected;
  };
  const Bad cases[] = {
      {tank, "tank.capacity_kg", "missing required key: the usable fuel as capacity_kg"},
      {tank + "capacity_kg = 10.0\nvolume_l = 10.0\nfuel = \"jet_a\"\n", "tank.capacity_kg", "give the capacity once"},
      {tank + "capacity_kg = -10.0\n", "tank.capacity_kg", "expected a capacity > 0"},
      {tank + "capacity_kg = 0.0\n", "tank.capacity_kg", "expected a capacity > 0"},
      {tank + "volume_l = 10.0\n", "tank.fuel", "a volume needs the fuel type"},
      {tank + "volume_l = 10.0\nfuel = \"diesel\"\n", "tank.fuel", "unknown fuel 'diesel'; expected one of avgas_100ll, jet_a, jet_a1"},
      {tank + "volume_l = 10.0\nfuel = \"jet_a\"\ndensity_kgpm3 = 800.0\n", "tank.fuel", "not both"},
      {tank + "capacity_kg = 10.0\nfuel = \"jet_a\"\n", "tank.fuel", "with capacity_kg give neither"},
      {tank + "volume_gal = 10.0\nfuel = \"jet_a\"\n", "tank.volume_gal", "unknown unit 'gal' for volume"},
      {tank + "capacity_kg = 10.0\ninitial_kg = 12.0\n", "tank.initial_kg", "more fuel than the tank's capacity"},
      {tank + "capacity_kg = 10.0\ninitial_kg = -1.0\n", "tank.initial_kg", "expected a fuel mass >= 0"},
      {tank + "capacity_kg = 10.0\ninitial_frac = 1.5\n", "tank.initial_frac", "in [0, 1]"},
      {tank + "capacity_kg = 10.0\ninitial_kg = 1.0\ninitial_frac = 0.5\n", "tank.initial_kg", "given twice"},
      {tank + "capacity_kg = 10.0\ninitial_l = 1.0\n", "tank.initial_l", "unknown unit 'l' for initial"},
      {tank + "capacity_kg = 10.0\nfeeds = [\"centre\"]\n", "tank.feeds",
       "unknown engine 'centre'; the [[engine]] names are: left, right"},
      {tank + "capacity_kg = 10.0\npriority = 1.5\n", "tank.priority", "expected a whole number"},
      {tank + "capacity_kg = 10.0\nsize_m = [1.0, -1.0, 1.0]\n", "tank.size_m", "expected box dimensions >= 0"},
      {tank + "capacity_kg = 10.0\ncolour = \"red\"\n", "tank.colour", "unknown key"},
      {tank + "capacity_kg = 10.0\n" + tank + "capacity_kg = 10.0\n", "tank.name", "duplicate tank name 't'"},
      {"[[point_mass]]\nname = \"p\"\nmass_kg = -80.0\nposition_m = [0.0, 0.0, 0.0]\n", "point_mass.mass_kg",
       "expected a mass > 0"},
      {"[[point_mass]]\nname = \"p\"\nmass_kg = 80.0\n", "point_mass.position_m", "missing required key"},
  };
  for (const Bad& b : cases) {
    try {
      compile_text(b.extra);
      ADD_FAILURE() << "no error for:\n" << b.extra;
    } catch (const ModelError& e) {
      EXPECT_EQ(e.key(), b.key) << e.what();
      EXPECT_NE(std::string(e.what()).find(b.expected), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("a.toml:", 0), 0u) << e.what();
    }
  }
}

TEST(FuelToml, AnyNumberOfTanksEachWithItsOwnState) {
  // No cap: 20 tanks of 1 + i kg each get 20 fuel states, named after the tanks, in file order.
  std::string tanks;
  double total = 0.0;
  for (int i = 0; i < 20; ++i) {
    tanks += "[[tank]]\nname = \"t" + std::to_string(i) + "\"\ncapacity_kg = " + std::to_string(1 + i) +
             ".0\nposition_m = [0.0, 0.0, 0.0]\n";
    total += 1.0 + i;
  }
  const auto m = compile_text(tanks);
  ASSERT_EQ(m->tanks.size(), 20u);
  ASSERT_EQ(m->layout.tanks, 20);
  const auto& names = m->layout.continuous_names;
  EXPECT_EQ(names[std::size_t(m->layout.tank)], "fuel_t0_kg");
  EXPECT_EQ(names[std::size_t(m->layout.tank + 19)], "fuel_t19_kg");
  State x(m->layout);
  initialize_fuel(*m, x);
  EXPECT_DOUBLE_EQ(total_fuel(*m, x), total);  // full tanks by default: the sum of the capacities
  EXPECT_DOUBLE_EQ(x.x[std::size_t(m->layout.tank + 19)], 20.0);
}

TEST(FuelToml, ScenarioInitialFuelByTankName) {
  const auto m = compile_text(R"(
[[tank]]
name = "left_main"
capacity_kg = 80.0
position_m = [1.0, -1.0, 0.0]
[[tank]]
name = "left"
capacity_kg = 40.0
position_m = [1.0, -1.0, 0.0]
)");
  const auto scenario = [&](const std::string& fuel) {
    const std::string s = "duration_s = 1.0\ndt_s = 0.01\n[environment]\nearth = \"flat\"\n"
                          "[initial]\nalt_msl_m = 1000.0\ntas_mps = 50.0\n[initial.fuel]\n" + fuel;
    return compile_scenario(parse_toml_string(s, "s.toml"), "s.toml", ".", m);
  };
  // A tank whose name is another's prefix is told apart by the unit suffix.
  const Scenario a = scenario("left_main_frac = 0.5\nleft_kg = 10.0\n");
  EXPECT_DOUBLE_EQ(a.aircraft->tanks[0].initial, 40.0);
  EXPECT_DOUBLE_EQ(a.aircraft->tanks[1].initial, 10.0);
  EXPECT_DOUBLE_EQ(a.aircraft->mass.mass, 750.0);
  const Scenario b = scenario("left_lbm = 22.0462262\n");
  EXPECT_DOUBLE_EQ(b.aircraft->tanks[0].initial, 80.0);  // not named: the file's (full)
  EXPECT_NEAR(b.aircraft->tanks[1].initial, 10.0, 1e-7);

  struct Bad {
    std::string fuel, key, expected;
  };
  const Bad cases[] = {
      {"right_kg = 10.0\n", "initial.fuel.right_kg", "unknown tank in 'right_kg'"},
      {"left_frac = 1.2\n", "initial.fuel.left_frac", "in [0, 1]"},
      {"left_kg = 41.0\n", "initial.fuel.left_kg", "more fuel than tank 'left' holds"},
      {"left_kg = 10.0\nleft_frac = 0.5\n", "initial.fuel.left_kg", "given twice"},
      {"left_l = 10.0\n", "initial.fuel.left_l", "unknown unit 'l' for left"},
  };
  for (const Bad& c : cases) {
    try {
      scenario(c.fuel);
      ADD_FAILURE() << "no error for " << c.fuel;
    } catch (const ModelError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace fdmkit
