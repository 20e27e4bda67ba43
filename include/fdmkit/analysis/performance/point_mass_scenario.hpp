#pragma once
// Scenarios for the 2-D point-mass model (point_mass.hpp), read from a TOML file with
// model = "point_mass" (io/performance_toml.hpp):
// the performance model (a parameter set or an aircraft file, as `fdmkit perf` takes), the
// initial speed, flight-path angle, altitude and mass, a schedule of thrust fraction and CL (or
// angle of attack) over time, the duration and the step. Run by `fdmkit perf simulate`; the
// format is in docs/performance.md, an example in scenarios/perf/jet_climb.toml.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "fdmkit/analysis/performance/aircraft_performance.hpp"
#include "fdmkit/analysis/performance/point_mass.hpp"

namespace fdmkit::performance {

// Controls against time: each channel linear between the points (or held, `step`), constant
// outside them.
struct PointMassSchedule {
  std::vector<double> time_s;       // strictly increasing; one point: constant
  std::vector<double> thrust_frac;  // of the thrust available at the current speed and altitude
  std::vector<double> cl;           // lift coefficient, or
  std::vector<double> alpha_rad;    // angle of attack (CL = a (alpha - alpha_zero_lift))
  double alpha_zero_lift_rad = 0;
  bool step = false;

  PointMassControls at(const PerformanceModel& m, const Atmosphere& atm, double t_s,
                       const PointMassState& x) const;
  double thrust_frac_at(double t_s) const;
  double cl_at(const PerformanceModel& m, double t_s) const;
};

struct PointMassScenario {
  std::string file, name, description;
  std::string model_file;  // as resolved (relative to the scenario's folder)
  PerformanceModel model;
  std::optional<AircraftPerformanceInfo> aircraft;  // when the model is an aircraft file
  double temperature_offset_k = 0;
  PointMassState initial;
  PointMassSchedule schedule;
  double duration_s = 0, dt_s = 0;
  int record_every = 1;
  std::optional<double> stop_at_alt_m;  // end the run on reaching this altitude going down
  std::string csv;                      // output file (relative to the working directory), or ""
};

struct PointMassRecord {
  double time_s, tas_mps, gamma_rad, x_m, alt_m, mass_kg, thrust_frac, thrust_n, cl, cd;
  double lift_n, drag_n, rate_of_climb_mps, load_factor, mach, eas_mps;
};

struct PointMassScenarioRun {
  std::vector<PointMassRecord> records;
  bool reached_stop_altitude = false;
  bool ended_early = false;  // speed fell to zero (a tail slide is outside the model)
  bool stalled = false;      // CL above CLmax at some recorded point
};

PointMassScenarioRun run_point_mass_scenario(const PointMassScenario& s);

// CSV with a header of unit-suffixed columns: time_s, tas_mps, gamma_deg, x_m, alt_m, mass_kg,
// thrust_frac, thrust_n, cl, cd, lift_n, drag_n, rate_of_climb_mps, load_factor, mach, eas_mps.
void write_point_mass_csv(const PointMassScenarioRun& run, std::ostream& out);

}  // namespace fdmkit::performance
