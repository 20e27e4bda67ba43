#pragma once
// What the sensors of a scenario's [sensors] section are like (docs/dead-reckoning.md). Plain
// data in SI; the models are in imu.hpp, gps.hpp and air_data_sensor.hpp.
#include <cstdint>

#include "fdmkit/math/rotation.hpp"

namespace fdmkit {

// Per body axis: measured = truth + bias + random walk + white noise.
struct ImuSpec {
  Vec3 gyro_bias = Vec3::Zero();        // rad/s, constant
  Vec3 gyro_noise = Vec3::Zero();       // rad/s, standard deviation of each sample
  Vec3 gyro_bias_walk = Vec3::Zero();   // rad/s per sqrt(s): std of the bias change after 1 s
  Vec3 accel_bias = Vec3::Zero();       // m/s^2
  Vec3 accel_noise = Vec3::Zero();      // m/s^2 per sample
  Vec3 accel_bias_walk = Vec3::Zero();  // m/s^2 per sqrt(s)
};

// Position (noise in local north, east, down metres) and velocity, at its own rate, held between
// fixes.
struct GpsSpec {
  double rate_hz = 1.0;
  double horizontal_noise = 0.0;  // m, std per horizontal axis
  double vertical_noise = 0.0;    // m
  double velocity_noise = 0.0;    // m/s, std per NED axis
};

// Air data: true airspeed, angle of attack, sideslip, barometric altitude, every sample.
struct AirDataSpec {
  double tas_bias = 0.0, tas_noise = 0.0;            // m/s
  double alpha_bias = 0.0, alpha_noise = 0.0;        // rad
  double beta_bias = 0.0, beta_noise = 0.0;          // rad
  double baro_alt_bias = 0.0, baro_alt_noise = 0.0;  // m
};

// The IMU and air data are sampled at every output row (the [output] rate); the GPS at its rate.
struct SensorSpec {
  ImuSpec imu;
  GpsSpec gps;
  AirDataSpec air_data;
  std::uint64_t seed = 1;  // the noise streams; independent of the turbulence's
};

}  // namespace fdmkit
