#include "fdmkit/nav/air_data_sensor.hpp"

namespace fdmkit {

AirDataSample AirDataSensor::measure(const Evaluation& ev) {
  AirDataSample s;
  s.tas_mps = ev.air.tas + spec_.tas_bias + spec_.tas_noise * stream_.next();
  s.alpha_rad = ev.air.alpha + spec_.alpha_bias + spec_.alpha_noise * stream_.next();
  s.beta_rad = ev.air.beta + spec_.beta_bias + spec_.beta_noise * stream_.next();
  s.baro_alt_m = ev.geodetic.alt + spec_.baro_alt_bias + spec_.baro_alt_noise * stream_.next();
  return s;
}

}  // namespace fdmkit
