#pragma once
// Running a scenario end to end: simulate, record the channels to CSV at the output rate, write
// the JSON sidecar that makes the run reproducible.
#include <array>
#include <optional>
#include <string>

#include "fdmkit/analysis/field_performance.hpp"
#include "fdmkit/sim/scenario.hpp"
#include "fdmkit/sim/simulation.hpp"

namespace fdmkit {

struct RunSummary {
  double end_time_s = 0.0;
  long steps = 0;
  long rows = 0;
  StepStatus status = StepStatus::Ok;
  std::string csv_path;
  std::string sidecar_path;
  std::string created_directory;  // made for the CSV because it did not exist ("" otherwise)
  Geodetic final_position{};
  double final_tas_mps = 0.0;
  // A run ended by the stop altitude or the ground: when it was crossed (interpolated within the
  // step; -1 otherwise) and how fast the aircraft was then sinking and moving over the ground.
  double stop_crossing_time_s = -1.0;
  double final_sink_rate_mps = 0.0, final_ground_speed_mps = 0.0;
  std::uint64_t clamped_lookups = 0;
  // Seconds each control channel was held at a limit (Simulation::saturated_steps x dt), per channel.
  std::array<double, kControlCount> saturated_s{};
  // A run that became non-finite: the last finite state and why (run_scenario; empty otherwise).
  double last_finite_time_s = 0.0;
  // final_position and final_tas_mps are then those of the last finite state.
  std::string divergence;  // a sentence or two: what went non-finite, the fastest mode and the step
  double suggested_dt_s = 0.0;  // > 0 when the step was above the integrator's stability limit
  double wall_time_s = 0.0;
  // Takeoff and landing figures, for an aircraft with landing gear (analysis/field_performance.hpp).
  std::optional<FieldReport> field;
};

const char* step_status_text(StepStatus s);

// The JSON sidecar of a run: aircraft, scenario, integrator, step, version, git revision, status.
void write_sidecar(const Scenario& s, const RunSummary& r, const std::string& path);

// Runs the scenario; writes the CSV (and FILE.json) when scenario.output.file is set.
RunSummary run_scenario(const Scenario& scenario);

}  // namespace fdmkit
