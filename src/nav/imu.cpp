#include "fdmkit/nav/imu.hpp"

#include <cmath>

namespace fdmkit {

ImuSample imu_truth(const State& x, const Evaluation& ev) {
  ImuSample s;
  s.f_B = ev.R_IB.transpose() * (ev.a_IB_I - ev.gravitation_I);
  s.w_IB_B = x.w_IB_B();
  return s;
}

Vec3 Imu::noise(const Vec3& sigma) {
  // Draw for every axis, even with sigma 0, so one axis's setting does not shift another's noise.
  Vec3 n;
  for (int i = 0; i < 3; ++i) n[i] = sigma[i] * stream_.next();
  return n;
}

ImuSample Imu::measure(const ImuSample& truth, double dt_s) {
  const double root_dt = std::sqrt(std::max(dt_s, 0.0));
  gyro_walk_ += noise(spec_.gyro_bias_walk * root_dt);
  accel_walk_ += noise(spec_.accel_bias_walk * root_dt);
  ImuSample m;
  m.w_IB_B = truth.w_IB_B + spec_.gyro_bias + gyro_walk_ + noise(spec_.gyro_noise);
  m.f_B = truth.f_B + spec_.accel_bias + accel_walk_ + noise(spec_.accel_noise);
  return m;
}

}  // namespace fdmkit
