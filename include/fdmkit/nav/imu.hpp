#pragma once
// A strapdown IMU at the centre of mass: specific force f_B (what accelerometers read: the
// inertial acceleration minus gravitation, body axes) and angular rate w_IB_B, each with a
// constant bias, a random-walk bias and white noise per axis.
#include "fdmkit/dynamics/derivatives.hpp"
#include "fdmkit/env/random_stream.hpp"
#include "fdmkit/nav/sensor_spec.hpp"

namespace fdmkit {

struct ImuSample {
  Vec3 f_B = Vec3::Zero();     // specific force, m/s^2
  Vec3 w_IB_B = Vec3::Zero();  // angular rate relative to inertial space, rad/s
};

// The perfect IMU: what the sensors would read with no error.
ImuSample imu_truth(const State& x, const Evaluation& ev);

class Imu {
 public:
  Imu(const ImuSpec& spec, NormalStream stream) : spec_(spec), stream_(stream) {}
  // One sample, `dt_s` after the previous one (0 for the first: no random-walk step).
  ImuSample measure(const ImuSample& truth, double dt_s);
  const Vec3& gyro_walk() const { return gyro_walk_; }
  const Vec3& accel_walk() const { return accel_walk_; }

 private:
  Vec3 noise(const Vec3& sigma);
  ImuSpec spec_;
  NormalStream stream_;
  Vec3 gyro_walk_ = Vec3::Zero();
  Vec3 accel_walk_ = Vec3::Zero();
};

}  // namespace fdmkit
