#include "fdmkit/io/sensors_toml.hpp"

#include <cmath>
#include <string>

namespace fdmkit {
namespace {

// A per-axis quantity: one number for all three body axes, or an array [x, y, z].
Vec3 axes(TomlSection& sec, std::string_view base, Dim dim, bool non_negative) {
  // The key <base>_<unit>, whatever the unit (a wrong one is reported by quantity() below).
  const std::string prefix = std::string(base) + "_";
  std::string key;
  for (const std::string& k : sec.keys())
    if (k.rfind(prefix, 0) == 0 && k.find('_', prefix.size()) == std::string::npos) key = k;
  if (key.empty()) {
    sec.quantity(base, dim);  // absent; asked, so that a misspelling of it is matched against it
    return Vec3::Zero();
  }
  const toml::node* n = sec.raw(key);
  const Vec3 v = n->is_array() ? *sec.vec3_quantity(base, dim) : Vec3::Constant(*sec.quantity(base, dim));
  if (non_negative && (v.array() < 0.0).any())
    sec.fail(key, "expected a standard deviation >= 0 (one number or [x, y, z])");
  return v;
}

double sigma(TomlSection& sec, std::string_view base, Dim dim) {
  const double v = sec.quantity(base, dim).value_or(0.0);
  if (v < 0.0) sec.fail(sec.quantity_key(base, dim), "expected a standard deviation >= 0");
  return v;
}

}  // namespace

SensorSpec parse_sensors(TomlSection& sec) {
  SensorSpec s;
  if (auto seed = sec.number("seed")) {
    if (!(*seed >= 0.0 && *seed < 9007199254740992.0 && std::floor(*seed) == *seed))
      sec.fail("seed", "expected an integer seed >= 0");
    s.seed = static_cast<std::uint64_t>(*seed);
  }
  ImuSpec& imu = s.imu;
  imu.gyro_bias = axes(sec, "gyro_bias", Dim::AngularRate, false);
  imu.gyro_noise = axes(sec, "gyro_noise", Dim::AngularRate, true);
  imu.gyro_bias_walk = axes(sec, "gyro_bias_walk", Dim::AngularRate, true);
  imu.accel_bias = axes(sec, "accel_bias", Dim::Acceleration, false);
  imu.accel_noise = axes(sec, "accel_noise", Dim::Acceleration, true);
  imu.accel_bias_walk = axes(sec, "accel_bias_walk", Dim::Acceleration, true);

  GpsSpec& gps = s.gps;
  if (auto r = sec.quantity("gps_rate", Dim::Frequency)) {
    if (!(*r > 0.0)) sec.fail(sec.quantity_key("gps_rate", Dim::Frequency), "expected a rate > 0");
    gps.rate_hz = *r;
  }
  gps.horizontal_noise = sigma(sec, "gps_pos_noise", Dim::Length);
  gps.vertical_noise = sec.has_quantity("gps_alt_noise") ? sigma(sec, "gps_alt_noise", Dim::Length)
                                                         : gps.horizontal_noise;
  gps.velocity_noise = sigma(sec, "gps_vel_noise", Dim::Speed);

  AirDataSpec& adc = s.air_data;
  adc.tas_bias = sec.quantity("adc_tas_bias", Dim::Speed).value_or(0.0);
  adc.tas_noise = sigma(sec, "adc_tas_noise", Dim::Speed);
  adc.alpha_bias = sec.quantity("adc_alpha_bias", Dim::Angle).value_or(0.0);
  adc.alpha_noise = sigma(sec, "adc_alpha_noise", Dim::Angle);
  adc.beta_bias = sec.quantity("adc_beta_bias", Dim::Angle).value_or(0.0);
  adc.beta_noise = sigma(sec, "adc_beta_noise", Dim::Angle);
  adc.baro_alt_bias = sec.quantity("adc_baro_alt_bias", Dim::Length).value_or(0.0);
  adc.baro_alt_noise = sigma(sec, "adc_baro_alt_noise", Dim::Length);
  sec.reject_unknown();
  return s;
}

}  // namespace fdmkit
