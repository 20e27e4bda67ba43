#include "fdmkit/nav/sensor_suite.hpp"

#include "fdmkit/math/units.hpp"

namespace fdmkit {

const std::array<std::string_view, SensorSuite::kColumns>& SensorSuite::column_names() {
  static const std::array<std::string_view, kColumns> names = {
      "imu_fx_mps2", "imu_fy_mps2", "imu_fz_mps2", "imu_p_radps", "imu_q_radps", "imu_r_radps",
      "gps_time_s", "gps_lat_deg", "gps_lon_deg", "gps_alt_m", "gps_v_north_mps", "gps_v_east_mps",
      "gps_v_down_mps", "adc_tas_mps", "adc_alpha_deg", "adc_beta_deg", "adc_baro_alt_m"};
  return names;
}

SensorSuite::SensorSuite(const SensorSpec& spec)
    : spec_(spec),
      imu_(spec.imu, NormalStream::from_seed(spec.seed, kImuStream)),
      gps_(spec.gps, NormalStream::from_seed(spec.seed, kGpsStream)),
      adc_(spec.air_data, NormalStream::from_seed(spec.seed, kAirDataStream)) {}

void SensorSuite::restart() { *this = SensorSuite(spec_); }

void SensorSuite::sample(const EarthModel& earth, const State& x, const Evaluation& ev, double t, double* out) {
  const double dt = first_ ? 0.0 : t - last_t_;
  first_ = false;
  last_t_ = t;
  const ImuSample imu = imu_.measure(imu_truth(x, ev), dt);
  const GpsFix& fix = gps_.update(earth, x, ev, t);
  const AirDataSample adc = adc_.measure(ev);
  using units::kRadToDeg;
  const double v[kColumns] = {imu.f_B.x(), imu.f_B.y(), imu.f_B.z(), imu.w_IB_B.x(), imu.w_IB_B.y(), imu.w_IB_B.z(),
                              fix.time_s, fix.position.lat * kRadToDeg, fix.position.lon * kRadToDeg,
                              fix.position.alt, fix.v_EB_N.x(), fix.v_EB_N.y(), fix.v_EB_N.z(), adc.tas_mps,
                              adc.alpha_rad * kRadToDeg, adc.beta_rad * kRadToDeg, adc.baro_alt_m};
  for (std::size_t i = 0; i < kColumns; ++i) out[i] = v[i];
}

}  // namespace fdmkit
