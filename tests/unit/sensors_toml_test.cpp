// The [sensors] section: units converted by their exact definitions, one number or [x, y, z] per
// axis, defaults, and one bad key per case with its message.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "fdmkit/io/error.hpp"
#include "fdmkit/io/sensors_toml.hpp"

namespace fdmkit {
namespace {

SensorSpec parse(const std::string& body) {
  const toml::table t = parse_toml_string("[sensors]\n" + body, "s.toml");
  TomlSection root(t, "s.toml", "");
  TomlSection sec = *root.section("sensors");
  return parse_sensors(sec);
}

std::string message(const std::string& body) {
  try {
    parse(body);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(no error)";
}

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(SensorsToml, UnitsAxesAndDefaults) {
  const SensorSpec s = parse(
      "seed = 12\n"
      "gyro_bias_degps = [0.1, -0.2, 0.3]\n"
      "gyro_noise_radps = 0.001\n"
      "accel_bias_ftps2 = 1.0\n"
      "accel_noise_mps2 = [0.01, 0.02, 0.03]\n"
      "gyro_bias_walk_degps = 0.01\n"
      "gps_rate_hz = 10\n"
      "gps_pos_noise_ft = 10.0\n"
      "gps_vel_noise_kt = 1.0\n"
      "adc_tas_noise_mps = 0.5\n"
      "adc_alpha_bias_deg = 1.0\n"
      "adc_baro_alt_noise_m = 2.0\n");
  EXPECT_EQ(s.seed, 12u);
  EXPECT_DOUBLE_EQ(s.imu.gyro_bias.y(), -0.2 * kDeg);
  EXPECT_EQ(s.imu.gyro_noise, Vec3::Constant(0.001));
  EXPECT_DOUBLE_EQ(s.imu.accel_bias.z(), 0.3048);
  EXPECT_DOUBLE_EQ(s.imu.accel_noise.z(), 0.03);
  EXPECT_DOUBLE_EQ(s.imu.gyro_bias_walk.x(), 0.01 * kDeg);
  EXPECT_EQ(s.imu.accel_bias_walk, Vec3::Zero());
  EXPECT_EQ(s.gps.rate_hz, 10.0);
  EXPECT_DOUBLE_EQ(s.gps.horizontal_noise, 3.048);
  EXPECT_DOUBLE_EQ(s.gps.vertical_noise, 3.048);  // defaults to the horizontal one
  EXPECT_DOUBLE_EQ(s.gps.velocity_noise, 1852.0 / 3600.0);
  EXPECT_DOUBLE_EQ(s.air_data.alpha_bias, kDeg);
  EXPECT_EQ(s.air_data.baro_alt_noise, 2.0);
  const SensorSpec empty = parse("");
  EXPECT_EQ(empty.gps.rate_hz, 1.0);
  EXPECT_EQ(empty.imu.gyro_noise, Vec3::Zero());
}

// Before: "unknown key" alone (the absent per-axis keys were never asked for, so no name was known).
TEST(SensorsToml, AMisspeltKeyIsNamedWithTheKeyMeant) {
  EXPECT_NE(message("gyro_bais_degps = 0.1\n").find("sensors.gyro_bais_degps': unknown key; did you mean 'gyro_bias_degps'?"),
            std::string::npos)
      << message("gyro_bais_degps = 0.1\n");
  EXPECT_NE(message("gps_rtae_hz = 5.0\n").find("sensors.gps_rtae_hz': unknown key; did you mean 'gps_rate_hz'?"),
            std::string::npos)
      << message("gps_rtae_hz = 5.0\n");
}

TEST(SensorsToml, BadKeysNameTheKeyAndWhatWasExpected) {
  EXPECT_NE(message("gyro_bais_degps = 0.1\n").find("sensors.gyro_bais_degps': unknown key"), std::string::npos);
  EXPECT_NE(message("gyro_noise_degps = -0.1\n").find("standard deviation >= 0"), std::string::npos);
  EXPECT_NE(message("accel_noise_g = 0.1\n").find("unknown unit 'g'"), std::string::npos);
  EXPECT_NE(message("gyro_bias_degps = [0.1, 0.2]\n").find("3 numbers"), std::string::npos);
  EXPECT_NE(message("gps_rate_hz = 0\n").find("rate > 0"), std::string::npos);
  EXPECT_NE(message("seed = 1.5\n").find("integer seed"), std::string::npos);
  EXPECT_NE(message("seed = -3\n").find("integer seed"), std::string::npos);
  EXPECT_NE(message("gps_pos_noise_m = \"big\"\n").find("expected a number"), std::string::npos);
  EXPECT_NE(message("\n\ngps_alt_noise_m = -1\n").find("s.toml:4"), std::string::npos);
}

}  // namespace
}  // namespace fdmkit
