#pragma once
// Dead reckoning through a GPS outage of a recorded flight (a CSV from `fdmkit run` with
// [sensors]): (a) the aircraft's flight model propagated from the last good state with the
// recorded controls and a wind estimate, (b) pure strapdown integration of the recorded IMU from
// the same state. Both are compared with the truth columns. See docs/dead-reckoning.md.
#include <optional>
#include <string>
#include <vector>

#include "fdmkit/nav/flight_log.hpp"
#include "fdmkit/sim/scenario.hpp"

namespace fdmkit {

struct DeadReckoningOptions {
  double t1_s = 0.0;                     // GPS lost
  double t2_s = 0.0;                     // GPS back
  Vec3 wind_estimate_N = Vec3::Zero();   // steady wind the model assumes, m/s (no turbulence)
  double report_interval_s = 1.0;        // spacing of the error table
};

// Position errors (estimate - truth) at one time, m.
struct DeadReckoningError {
  double time_s = 0.0;
  double model_horizontal_m = 0.0, model_vertical_m = 0.0;  // vertical: signed, up positive
  double imu_horizontal_m = 0.0, imu_vertical_m = 0.0;
};

struct DeadReckoningResult {
  double t1_s = 0.0, t2_s = 0.0;  // the outage as used (snapped to CSV rows)
  double start_s = 0.0;           // the last GPS fix at or before t1: both methods start here
  std::vector<DeadReckoningError> table;   // at t1, t1 + interval, ..., and t2
  std::vector<DeadReckoningError> series;  // every CSV row from start_s to t2
  DeadReckoningError at_t2;
  double max_model_horizontal_m = 0.0, max_imu_horizontal_m = 0.0;
};

// The columns the dead reckoning reads (truth, controls, sensors).
const std::vector<std::string>& dead_reckoning_columns();

// `scenario` is the one that flew the log (its aircraft, environment, integrator and step).
// Throws ModelError for missing columns or an outage outside the flight or with t1 >= t2.
DeadReckoningResult dead_reckon(const FlightLog& log, const Scenario& scenario, const DeadReckoningOptions& opt);

// Local north, east, down offset of `to` from `from` in the NED axes at `from` (flat Earth: the
// Earth model's own NED coordinates).
Vec3 ned_offset(const EarthModel& earth, const Geodetic& from, const Geodetic& to);

}  // namespace fdmkit
