#pragma once
// A GPS receiver: position (white noise in local north, east and down metres) and Earth-relative
// velocity (white noise per NED axis), fixed at its own rate and held between fixes.
#include "fdmkit/dynamics/derivatives.hpp"
#include "fdmkit/env/random_stream.hpp"
#include "fdmkit/nav/sensor_spec.hpp"

namespace fdmkit {

struct GpsFix {
  double time_s = 0.0;           // when the fix was taken
  Geodetic position{};           // rad, rad, m
  Vec3 v_EB_N = Vec3::Zero();    // m/s
};

class Gps {
 public:
  Gps(const GpsSpec& spec, NormalStream stream) : spec_(spec), stream_(stream) {}
  // The fix held at time t: a new one when t has reached the next fix time (the first at once).
  const GpsFix& update(const EarthModel& earth, const State& x, const Evaluation& ev, double t);

 private:
  GpsSpec spec_;
  NormalStream stream_;
  GpsFix fix_;
  long next_fix_ = 0;
};

}  // namespace fdmkit
