// The picture class of the bundled aircraft (include/fdmkit/run/aircraft_class.hpp), against what
// each one is by its source: the Aerosonde a small UAV (Beard & McLain), the Cessna 172 and the
// Navion light aircraft, the F-16 a fighter (Stevens & Lewis), the Boeing 737 an airliner, the
// NESC sphere and brick bodies without wings.
#include <gtest/gtest.h>

#include <string>

#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/run/aircraft_class.hpp"
#include "support/bundled_files.hpp"

namespace fdmkit {
namespace {

TEST(AircraftClass, BundledAircraftAreDrawnAsWhatTheyAre) {
  const std::string d = testing::source_dir() + "/aircraft/";
  EXPECT_STREQ(aircraft_class(*load_aircraft(d + "aerosonde.toml")), "uav");
  EXPECT_STREQ(aircraft_class(*load_aircraft(d + "c172.toml")), "light");
  EXPECT_STREQ(aircraft_class(*load_aircraft(d + "navion.toml")), "light");
  EXPECT_STREQ(aircraft_class(*load_aircraft(d + "f16.toml")), "fighter");
  EXPECT_STREQ(aircraft_class(*load_aircraft(d + "b737.toml")), "airliner");
  EXPECT_STREQ(aircraft_class(*load_aircraft(d + "nesc_sphere.toml")), "sphere");
  EXPECT_STREQ(aircraft_class(*load_aircraft(d + "nesc_brick.toml")), "sphere");
}

}  // namespace
}  // namespace fdmkit
