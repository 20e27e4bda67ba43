#pragma once
// The sensors of a scenario, sampled at the CSV rows: the IMU and air data at every row, the GPS
// at its own rate (held between fixes). Its own random streams, seeded from SensorSpec::seed, so
// the sensor noise reproduces from the seed and never touches the simulated truth.
#include <array>
#include <string_view>

#include "fdmkit/nav/air_data_sensor.hpp"
#include "fdmkit/nav/gps.hpp"
#include "fdmkit/nav/imu.hpp"

namespace fdmkit {

class SensorSuite {
 public:
  static constexpr std::size_t kColumns = 17;
  // CSV column names with units, in the order of sample()'s output.
  static const std::array<std::string_view, kColumns>& column_names();

  explicit SensorSuite(const SensorSpec& spec);
  // Samples every sensor at time t (truth from the state and its evaluation) into out[kColumns].
  void sample(const EarthModel& earth, const State& x, const Evaluation& ev, double t, double* out);
  // Starts the noise streams and biases again (after a simulation reset).
  void restart();

  // Stream indices of SensorSpec::seed (random_stream.hpp): one per sensor.
  static constexpr std::uint64_t kImuStream = 1, kGpsStream = 2, kAirDataStream = 3;

 private:
  SensorSpec spec_;
  Imu imu_;
  Gps gps_;
  AirDataSensor adc_;
  double last_t_ = 0.0;
  bool first_ = true;
};

}  // namespace fdmkit
