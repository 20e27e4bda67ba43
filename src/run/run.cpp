#include "fdmkit/run/run.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fdmkit/run/aircraft_class.hpp"
#include "fdmkit/analysis/trim_json.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/sim/csv_recorder.hpp"
#include "fdmkit/sim/divergence.hpp"
#include "fdmkit/math/units.hpp"

namespace fdmkit {

const char* step_status_text(StepStatus s) {
  switch (s) {
    case StepStatus::Ok: return "completed";
    case StepStatus::NonFiniteState: return "stopped: the state became non-finite";
    case StepStatus::BelowStopAltitude: return "stopped: below the stop altitude (ground)";
    case StepStatus::GroundContact: return "stopped: reached the ground (the aircraft has no landing gear)";
  }
  return "?";
}

void write_sidecar(const Scenario& s, const RunSummary& r, const std::string& path) {
  nlohmann::json j;
  j["fdmkit_version"] = FDMKIT_VERSION;
  j["git_revision"] = FDMKIT_GIT_REV;
  j["scenario"] = s.source_file;
  j["scenario_name"] = s.name;
  j["aircraft"] = s.aircraft_file;
  j["aircraft_name"] = s.aircraft ? s.aircraft->name : "";
  if (s.aircraft) j["aircraft_class"] = aircraft_class(*s.aircraft);  // the picture the view draws
  j["integrator"] = std::string(integrator_name(s.integrator));
  j["dt_s"] = s.dt;
  j["duration_s"] = s.duration;
  j["output_rate_hz"] = s.output.rate_hz;
  j["csv"] = r.csv_path;
  j["status"] = step_status_text(r.status);
  j["end_time_s"] = r.end_time_s;
  j["steps"] = r.steps;
  j["rows"] = r.rows;
  j["clamped_table_lookups"] = r.clamped_lookups;
  // Seconds each channel was held at a limit, for the channels that were (empty: none was).
  nlohmann::json sat = nlohmann::json::object();
  for (int c = 0; c < kControlCount; ++c)
    if (r.saturated_s[static_cast<std::size_t>(c)] > 0.0) sat[std::string(kControlNames[static_cast<std::size_t>(c)])] = r.saturated_s[static_cast<std::size_t>(c)];
  j["saturated_s"] = sat;
  if (r.status == StepStatus::NonFiniteState) {
    j["last_finite"] = {{"time_s", r.last_finite_time_s},
                        {"lat_deg", units::to_deg(r.final_position.lat)},
                        {"lon_deg", units::to_deg(r.final_position.lon)},
                        {"alt_msl_m", r.final_position.alt},
                        {"tas_mps", r.final_tas_mps}};
    j["divergence"] = r.divergence;
    if (r.suggested_dt_s > 0.0) j["suggested_dt_s"] = r.suggested_dt_s;
  }
  if (r.field) j.update(field_report_to_json(*r.field));  // "takeoff", "landing"
  if (r.stop_crossing_time_s >= 0.0)
    j["stop_crossing"] = {{"time_s", r.stop_crossing_time_s}, {"sink_rate_mps", r.final_sink_rate_mps},
                          {"ground_speed_mps", r.final_ground_speed_mps}};
  if (s.sensors) j["sensors_seed"] = s.sensors->seed;
  if (s.trim) j["trim"] = trim_to_json(*s.trim);  // the trimmed start, to reproduce the run
  std::ofstream out(path);
  out << j.dump(2) << "\n";
}

RunSummary run_scenario(const Scenario& s) {
  const auto wall0 = std::chrono::steady_clock::now();
  Simulation sim(s);
  RunSummary r;
  std::optional<CsvRecorder> recorder;
  if (!s.output.file.empty()) {
    recorder.emplace(s.output, s.source_file, sim, s.sensors);
    r.csv_path = s.output.file;
    r.created_directory = recorder->created_directory();
    recorder->record(sim);
  }
  // Takeoff and landing figures need contact points; sampled after every step.
  std::optional<FieldMonitor> field;
  StartPoint start;
  if (!sim.model().gear.empty()) {
    field.emplace();
    start = start_point(sim);
    field->add(field_sample(sim, start));
  }
  const auto n_steps = static_cast<std::int64_t>(std::llround(s.duration / s.dt));
  while (sim.steps() < n_steps) {
    r.status = sim.step();
    if (r.status == StepStatus::NonFiniteState) break;  // never write the NaN row
    if (recorder) recorder->record(sim);
    if (field) field->add(field_sample(sim, start));
    if (r.status != StepStatus::Ok) break;
  }
  if (field) r.field = field->report();
  r.end_time_s = sim.time();
  r.steps = static_cast<long>(sim.steps());
  r.clamped_lookups = sim.workspace().clamped_lookups;
  for (int c = 0; c < kControlCount; ++c)
    r.saturated_s[static_cast<std::size_t>(c)] = sim.saturated_time_s(static_cast<Control>(c));
  if (r.status != StepStatus::NonFiniteState) {
    const Evaluation evf = sim.evaluate_now();
    r.final_position = evf.geodetic;
    r.final_tas_mps = evf.air.tas;
    r.last_finite_time_s = r.end_time_s;
    r.stop_crossing_time_s = sim.stop_crossing_time_s();
    r.final_sink_rate_mps = evf.v_EB_N.z();
    r.final_ground_speed_mps = std::hypot(evf.v_EB_N.x(), evf.v_EB_N.y());
  } else {
    // The final values are those of the last finite state, and the report says why it diverged.
    const DivergenceReport d = diagnose_divergence(sim);
    r.final_position = d.last_position;
    r.final_tas_mps = d.last_tas_mps;
    r.last_finite_time_s = d.last_finite_time_s;
    r.divergence = d.message;
    r.suggested_dt_s = d.suggested_dt_s;
  }
  if (recorder) {
    r.rows = recorder->rows();
    recorder.reset();  // flush and close before the sidecar names the CSV
    r.sidecar_path = sidecar_path(s.output.file);
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!r.sidecar_path.empty()) write_sidecar(s, r, r.sidecar_path);
  return r;
}

}  // namespace fdmkit
