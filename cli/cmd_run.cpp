// fdmkit run SCENARIO.toml: simulate a scenario and write its CSV and JSON sidecar.
#include <chrono>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "cli_util.hpp"
#include "command_registry.hpp"
#include "unit_flags.hpp"
#include "file_kind_check.hpp"
#include "fdmkit/analysis/trim_json.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/io/jsbsim_aircraft.hpp"
#include "fdmkit/io/jsbsim_script_reader.hpp"
#include "fdmkit/run/jsbsim_script_run.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/math/units.hpp"
#include "fdmkit/run/aircraft_class.hpp"
#include "fdmkit/run/realtime_run.hpp"
#include "fdmkit/run/run.hpp"
#ifdef FDMKIT_WEB_DIR
#include "view/live_view.hpp"  // built with cpp-httplib only
#endif

namespace fdmkit::cli {
namespace {

struct RunArgs {
  std::string scenario;
  std::string out;
  double duration_s = 0.0;
  double dt_s = 0.0;
  std::string integrator;
  bool json = false;
  bool realtime = false;
  double time_scale = 1.0;
  double frame_rate_hz = 60.0;
  std::string flightgear;
  std::string view;
  int control_port = -1;
  bool lockstep = false;
  std::string jsbsim_root;
  std::string jsbsim_properties;
  bool allow_unsupported = false;
};

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::size_t b = 0;
  while (b <= s.size()) {
    const std::size_t e = std::min(s.find(',', b), s.size());
    if (e > b) out.push_back(s.substr(b, e - b));
    b = e + 1;
  }
  return out;
}

// What the run wrote, every file and folder, or how to ask for a CSV when it wrote none.
void print_written(const RunSummary& r, const char* how_to_ask) {
  if (r.csv_path.empty()) {
    std::cout << fmt::format("  no CSV written (ask for one with {}); {:.3f} s\n", how_to_ask, r.wall_time_s);
    return;
  }
  if (!r.created_directory.empty()) std::cout << fmt::format("  created the folder {}\n", r.created_directory);
  std::cout << fmt::format("  wrote {} rows to {} (and {}) in {:.3f} s\n", r.rows, r.csv_path, r.sidecar_path, r.wall_time_s);
}

// The fields every run's JSON has: where it ended and what it wrote.
void add_summary(nlohmann::json& j, const RunSummary& r) {
  j["end_time_s"] = r.end_time_s;
  j["steps"] = r.steps;
  j["rows"] = r.rows;
  j["csv"] = r.csv_path;
  j["sidecar"] = r.sidecar_path;
  j["created_directory"] = r.created_directory;
  j["final_lat_deg"] = r.final_position.lat * units::kRadToDeg;
  j["final_lon_deg"] = r.final_position.lon * units::kRadToDeg;
  j["final_alt_msl_m"] = r.final_position.alt;
  j["final_tas_mps"] = r.final_tas_mps;
  if (r.field) j.update(field_report_to_json(*r.field));  // "takeoff", "landing"
  if (r.stop_crossing_time_s >= 0.0)
    j["stop_crossing"] = {{"time_s", r.stop_crossing_time_s}, {"sink_rate_mps", r.final_sink_rate_mps},
                          {"ground_speed_mps", r.final_ground_speed_mps}};
}

// fdmkit run SCRIPT.xml: a JSBSim run script, flown with fdmkit's engine.
void jsbsim_command(const RunArgs& a) {
  JsbsimScriptOptions o;
  o.root = a.jsbsim_root;
  o.allow_unsupported = a.allow_unsupported;
  o.out_csv = a.out;  // nothing is written unasked
  JsbsimScript script = load_jsbsim_script(a.scenario, o);
  if (a.duration_s > 0.0) script.scenario.duration = a.duration_s;
  if (a.dt_s > 0.0) script.scenario.dt = a.dt_s;
  if (!a.integrator.empty()) {
    auto k = integrator_from_name(a.integrator);
    if (!k) throw ModelError("", 0, "--integrator", "unknown integrator '" + a.integrator + "'; expected " + std::string(integrator_names_text()));
    script.scenario.integrator = *k;
  }
  JsbsimRunOptions ro;
  ro.jsbsim_properties = split_commas(a.jsbsim_properties);
  ro.quiet = a.json;
  const RunSummary r = run_jsbsim_script(script, ro);
  if (a.json) {
    nlohmann::json j;
    j["script"] = a.scenario;
    j["aircraft"] = script.scenario.aircraft->name;
    j["jsbsim_root"] = script.root;
    j["status"] = r.end_time_s + 0.5 * script.scenario.dt < script.scenario.duration ? "terminated by the script" : "completed";
    add_summary(j, r);
    j["notices"] = script.notices;
    j["wall_time_s"] = r.wall_time_s;
    print_json(j);
    return;
  }
  std::cout << fmt::format("\n{}: JSBSim aircraft {} ({}), t = {:.3f} s after {} steps of {} s ({}){}\n", script.name,
                           script.scenario.aircraft->name, script.scenario.aircraft_file, r.end_time_s, r.steps,
                           script.scenario.dt, integrator_name(script.scenario.integrator),
                           r.end_time_s + 0.5 * script.scenario.dt < script.scenario.duration ? ", terminated by the script" : "");
  for (const std::string& n : script.notices) std::cout << "  notice: " << n << "\n";
  std::cout << fmt::format("  final: lat {:.6f} deg, lon {:.6f} deg, alt {:.2f} m, TAS {:.2f} m/s\n",
                           r.final_position.lat * units::kRadToDeg, r.final_position.lon * units::kRadToDeg,
                           r.final_position.alt, r.final_tas_mps);
  print_written(r, "--out F.csv");
}

void realtime_command(const RunArgs& a, const Scenario& s) {
  RealtimeOptions opt;
  opt.time_scale = a.time_scale;
  opt.frame_rate_hz = a.frame_rate_hz;
  if (!a.flightgear.empty()) opt.flightgear = io::parse_udp_endpoint(a.flightgear, "--flightgear");
  opt.control_port = a.control_port;
  opt.lockstep = a.lockstep;
  if (a.lockstep && a.control_port < 0) throw ModelError("", 0, "--lockstep", "needs --control-port");
  RealtimeSummary r;
  if (!a.view.empty()) {
#ifdef FDMKIT_WEB_DIR
    nlohmann::json about;
    about["scenario"] = s.name;
    about["scenario_file"] = a.scenario;
    about["aircraft"] = s.aircraft->name;
    about["aircraft_class"] = aircraft_class(*s.aircraft);
    about["csv"] = s.output.file;
    r = view::run_with_view(s, opt, a.view, about);
#else
    throw ModelError("", 0, "--view", "this fdmkit was built without cpp-httplib (apt-get install libcpp-httplib-dev), so it has no live view");
#endif
  } else {
    r = run_realtime(s, opt);
  }
  nlohmann::json j;
  j["scenario"] = a.scenario;
  j["status"] = step_status_text(r.status);
  j["end_time_s"] = r.end_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["frame_rate_hz"] = r.frame_rate_hz;
  j["frames"] = r.frames;
  j["frame_overruns"] = r.pacing.overruns;
  j["worst_lateness_s"] = std::chrono::duration<double>(r.pacing.worst_lateness).count();
  j["controls_accepted"] = r.controls.accepted;
  j["controls_rejected"] = r.controls.rejected();
  j["flightgear_packets_sent"] = r.flightgear.sent;
  j["flightgear_send_errors"] = r.flightgear.errors + r.flightgear.refused + r.flightgear.would_block;
  j["flightgear_packets_refused"] = r.flightgear.refused;  // nothing listening at the port
  j["resets"] = r.resets;
  j["lockstep_timed_out"] = r.lockstep_timed_out;
  j["csv"] = s.output.file;
  j["rows"] = r.rows;
  if (!a.view.empty()) {
    j["live_frames"] = r.live_frames;
    j["live_frames_dropped"] = r.live_frames_dropped;
    j["live_commands"] = r.live_commands;
  }
  if (a.json) {
    print_json(j);
  } else {
    std::cout << fmt::format("{}: real time x{}, {:.4g} frames per simulated second (one FlightGear packet each): {} at t = "
                             "{:.2f} s in {:.2f} s of wall time\n",
                             s.name, a.time_scale, r.frame_rate_hz, step_status_text(r.status), r.end_time_s, r.wall_time_s);
    if (r.frame_rate_hz < a.frame_rate_hz)
      std::cout << fmt::format("  --frame-rate-hz {} is above 1 / dt_s = {:.4g} Hz: one step per frame\n", a.frame_rate_hz,
                               r.frame_rate_hz);
    std::cout << fmt::format("  frames {}, overruns {}, controls accepted {} / rejected {}\n", r.frames,
                             r.pacing.overruns, r.controls.accepted, r.controls.rejected());
    if (!a.view.empty())
      std::cout << fmt::format("  live view: {} frames streamed, {} dropped, {} commands from the pages\n", r.live_frames,
                               r.live_frames_dropped, r.live_commands);
    if (!a.flightgear.empty()) {
      std::cout << fmt::format("  FlightGear packets: {} sent", r.flightgear.sent);
      if (r.flightgear.refused > 0) std::cout << fmt::format(", {} refused (nothing listening at {})", r.flightgear.refused, a.flightgear);
      if (r.flightgear.would_block + r.flightgear.errors > 0)
        std::cout << fmt::format(", {} not sent (socket buffer full or error)", r.flightgear.would_block + r.flightgear.errors);
      std::cout << "\n";
    }
  }
}

void run_command(const RunArgs& a) {
  if (is_jsbsim_file(a.scenario, "runscript")) return jsbsim_command(a);
  if (is_jsbsim_file(a.scenario, "fdm_config"))
    throw ModelError(a.scenario, 0, "", "this is a JSBSim aircraft; fdmkit run takes a JSBSim script (<runscript>) that uses it, "
                                        "and fdmkit check takes the aircraft");
  Scenario s = prepare(load_scenario(a.scenario));
  if (a.duration_s > 0.0) s.duration = a.duration_s;
  if (a.dt_s > 0.0) s.dt = a.dt_s;
  if (!a.integrator.empty()) {
    auto k = integrator_from_name(a.integrator);
    if (!k) throw ModelError("", 0, "--integrator", "unknown integrator '" + a.integrator + "'; expected " + std::string(integrator_names_text()));
    s.integrator = *k;
  }
  if (!a.out.empty()) s.output.file = a.out;  // else the scenario's [output] file, or none
  if (!a.view.empty() && !a.realtime) throw ModelError("", 0, "--view", "needs --realtime (the live view watches a run in real time; fdmkit view shows a CSV)");
  if (a.realtime) return realtime_command(a, s);
  const RunSummary r = run_scenario(s);
  if (a.json) {
    nlohmann::json j;
    j["scenario"] = a.scenario;
    j["aircraft"] = s.aircraft->name;
    j["status"] = step_status_text(r.status);
    add_summary(j, r);
    j["clamped_table_lookups"] = r.clamped_lookups;
    nlohmann::json sat = nlohmann::json::object();
    for (int c = 0; c < kControlCount; ++c)
      if (r.saturated_s[std::size_t(c)] > 0.0) sat[std::string(kControlNames[std::size_t(c)])] = r.saturated_s[std::size_t(c)];
    j["saturated_s"] = sat;
    if (r.status == StepStatus::NonFiniteState) {
      j["last_finite_time_s"] = r.last_finite_time_s;
      j["divergence"] = r.divergence;
      if (r.suggested_dt_s > 0.0) j["suggested_dt_s"] = r.suggested_dt_s;
    }
    j["wall_time_s"] = r.wall_time_s;
    if (s.trim) j["trim"] = trim_to_json(*s.trim);
    print_json(j);
  } else {
    std::cout << fmt::format("{}: {} ({}), {} at t = {:.3f} s after {} steps of {} s ({})\n", s.name,
                             s.aircraft->name, std::filesystem::path(s.aircraft_file).filename().string(),
                             step_status_text(r.status), r.end_time_s, r.steps, s.dt, integrator_name(s.integrator));
    if (s.trim)
      std::cout << fmt::format("  started from a {} trim: alpha {:.4f} deg, theta {:.4f} deg, throttle {:.4f}, "
                               "elevator {:.4f} deg\n", trim_kind_name(s.trim->request.kind),
                               units::to_deg(s.trim->alpha_rad), units::to_deg(s.trim->theta_rad),
                               s.trim->throttle_frac, units::to_deg(s.trim->elevator_rad));
    if (r.status == StepStatus::NonFiniteState)
      std::cout << fmt::format("  last finite state at t = {:.6g} s: lat {:.6g} deg, lon {:.6g} deg, alt {:.6g} m, TAS {:.6g} m/s\n",
                               r.last_finite_time_s, r.final_position.lat * units::kRadToDeg,
                               r.final_position.lon * units::kRadToDeg, r.final_position.alt, r.final_tas_mps);
    else
      std::cout << fmt::format("  final: lat {:.6f} deg, lon {:.6f} deg, alt {:.2f} m, TAS {:.2f} m/s\n",
                               r.final_position.lat * units::kRadToDeg, r.final_position.lon * units::kRadToDeg,
                               r.final_position.alt, r.final_tas_mps);
    if (r.stop_crossing_time_s >= 0.0)
      std::cout << fmt::format("  {} at t = {:.3f} s (within the last step), sinking at {:.2f} m/s, {:.2f} m/s over the ground\n",
                               r.status == StepStatus::GroundContact ? "reached the ground" : "crossed the stop altitude",
                               r.stop_crossing_time_s, r.final_sink_rate_mps, r.final_ground_speed_mps);
    for (int c = 0; c < kControlCount; ++c) {
      const auto k = std::size_t(c);
      if (r.saturated_s[k] <= 0.0) continue;
      const bool angle = kControlNames[k].ends_with("_rad");
      const double f = angle ? units::kRadToDeg : 1.0;
      std::cout << fmt::format("  saturated: {} for {:.3f} s (held at its limits [{:.4g}, {:.4g}] {})\n", kControlNames[k],
                               r.saturated_s[k], s.aircraft->limits.lo[k] * f, s.aircraft->limits.hi[k] * f,
                               angle ? "deg" : "");
    }
    if (r.field)
      for (const std::string& line : field_report_lines(*r.field)) std::cout << line << "\n";
    if (r.clamped_lookups > 0)
      std::cout << fmt::format("  warning: {} table look-ups were outside the tables and clamped\n", r.clamped_lookups);
    print_written(r, "--out F.csv or [output] file in the scenario");
  }
  if (r.status == StepStatus::NonFiniteState) throw RunError("the simulation produced a non-finite state: " + r.divergence);
}

const RegisterCommand reg{"run", [](CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* sub = app.add_subcommand("run", "Simulate a scenario; write CSV and a JSON sidecar");
  sub->add_option("scenario", args->scenario, "Scenario file (TOML) or JSBSim script (XML)")
      ->required()
      ->check(CLI::ExistingFile)
      ->check(file_of_kind({FileKind::Scenario}, "run"));
  sub->add_option("--out", args->out, "Output CSV (default: the scenario's [output] file; none without it)");
  auto units = std::make_shared<UnitFlags>(sub);
  units->add("--duration-s", Dim::Time, &args->duration_s, "Override the duration", Sign::Positive);
  units->add("--dt-s", Dim::Time, &args->dt_s, "Override the integration step", Sign::Positive);
  sub->add_option("--integrator", args->integrator, "euler, ab2, ab3, rk4, rk45 or jsbsim (JSBSim's FGPropagate: one evaluation a step)");
  sub->add_flag("--json", args->json, "Print one JSON object");
  sub->add_flag("--realtime", args->realtime, "Run locked to the wall clock");
  sub->add_option("--time-scale", args->time_scale, "With --realtime: multiple of real time")->check(positive());
  units->add("--frame-rate-hz", Dim::Frequency, &args->frame_rate_hz, "With --realtime: frames per second", Sign::Positive);
  sub->add_option("--flightgear", args->flightgear, "Send FlightGear native-FDM packets to HOST:PORT");
  sub->add_option("--view", args->view, "With --realtime: serve the live view (page, stream, buttons) at HOST:PORT, e.g. 127.0.0.1:8765");
  sub->add_option("--control-port", args->control_port, "Take control datagrams on 127.0.0.1:PORT")->check(number_in(0, 65535));
  sub->add_flag("--lockstep", args->lockstep, "Wait for one control datagram before every frame");
  sub->add_option("--jsbsim-root", args->jsbsim_root, "JSBSim root of a script (default: the nearest folder above it holding aircraft/)");
  sub->add_option("--jsbsim-properties", args->jsbsim_properties, "Extra CSV columns named by JSBSim properties (a/b,c/d), in JSBSim's units");
  sub->add_flag("--allow-unsupported", args->allow_unsupported, "JSBSim elements fdmkit does not handle become notices, not errors");
  sub->callback(units->wrap([args] { run_command(*args); }));
}};

}  // namespace
}  // namespace fdmkit::cli
