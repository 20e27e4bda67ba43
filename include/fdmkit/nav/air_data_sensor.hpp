#pragma once
// An air-data computer: true airspeed, angle of attack, sideslip and barometric altitude, each
// with a constant bias and white noise. The barometric altitude is the truth's geometric
// altitude plus errors (no pressure-altitude model: the standard-day error is not simulated).
#include "fdmkit/dynamics/derivatives.hpp"
#include "fdmkit/env/random_stream.hpp"
#include "fdmkit/nav/sensor_spec.hpp"

namespace fdmkit {

struct AirDataSample {
  double tas_mps = 0.0;
  double alpha_rad = 0.0;
  double beta_rad = 0.0;
  double baro_alt_m = 0.0;
};

class AirDataSensor {
 public:
  AirDataSensor(const AirDataSpec& spec, NormalStream stream) : spec_(spec), stream_(stream) {}
  AirDataSample measure(const Evaluation& ev);

 private:
  AirDataSpec spec_;
  NormalStream stream_;
};

}  // namespace fdmkit
