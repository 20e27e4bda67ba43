// `fdmkit perf SUBCOMMAND (PARAMS.toml | AIRCRAFT.toml) [options] [--json] [--plot FILE.png]`:
// point-mass performance from a parameter set (route 1b) or from a full aircraft model (route
// 1a, aircraft_performance.hpp); the file's top-level keys tell which. Each subcommand
// prints a table, or one JSON object with --json; --plot hands the same JSON to
// python/fdmkit/perf_plots.py, which draws the textbook diagram with matplotlib.
#include <fmt/core.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "fdmkit/analysis/performance/aircraft_performance.hpp"
#include "fdmkit/analysis/performance/performance.hpp"
#include "fdmkit/analysis/performance/point_mass_scenario.hpp"
#include "fdmkit/io/toml_reader.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/math/units.hpp"

extern char** environ;

namespace {

namespace perf = fdmkit::performance;
using nlohmann::json;
using fdmkit::units::to_deg;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------- shared options and output

struct Common {
  std::string params;
  bool json = false;
  std::string plot;
  double weight_n = kNaN;
  double alt_m = kNaN;
  double temperature_offset_k = 0;
  int points = 200;
  // Overrides of the file's limits (both routes).
  double n_pos = kNaN, n_neg = kNaN, v_c = kNaN, v_d = kNaN;
};

struct Context {
  perf::PerformanceModel model;
  fdmkit::Atmosphere atm;
  double weight_n;
  std::optional<perf::AircraftPerformanceInfo> aircraft;  // route (1a) only
};

void add_common(CLI::App* sub, Common& c, bool altitude) {
  sub->add_option("params", c.params,
                  "performance parameter file (aircraft/perf/*.toml) or aircraft file (aircraft/*.toml)")
      ->required();
  sub->add_flag("--json", c.json, "print one JSON object instead of tables");
  sub->add_option("--plot", c.plot, "write the diagram to this PNG file (matplotlib)");
  sub->add_option("--weight-n", c.weight_n, "aircraft weight, N (default: the gross weight)");
  if (altitude) sub->add_option("--alt-m", c.alt_m, "geometric altitude, m (default 0)");
  sub->add_option("--temperature-offset-k", c.temperature_offset_k,
                  "sea-level temperature offset from the standard day, K")->capture_default_str();
  sub->add_option("--points", c.points, "speeds in each curve")->capture_default_str();
  sub->add_option("--limit-load-factor-positive", c.n_pos, "override the positive limit load factor");
  sub->add_option("--limit-load-factor-negative", c.n_neg, "override the negative limit load factor");
  sub->add_option("--max-speed-mps", c.v_c, "override V_C, the design cruise / maximum speed, TAS m/s");
  sub->add_option("--max-dive-speed-mps", c.v_d, "override V_D, the design dive speed, TAS m/s");
}

void print_aircraft_preamble(const Context& ctx);

Context load(const Common& c) {
  const fdmkit::Atmosphere atm(c.temperature_offset_k);
  Context ctx{{}, atm, 0.0, std::nullopt};
  const toml::table t = fdmkit::parse_toml_file(c.params);
  if (perf::performance_file_kind(t, c.params) == perf::PerformanceFileKind::aircraft) {
    perf::AircraftPerformance ap = perf::load_aircraft_performance(c.params, atm);
    ctx.model = std::move(ap.model);
    ctx.aircraft = std::move(ap.info);
  } else {
    ctx.model = perf::load_performance_model(c.params);
  }
  perf::PerformanceModel& m = ctx.model;
  if (!std::isnan(c.n_pos)) m.limit_load_factor_positive = c.n_pos;
  if (!std::isnan(c.n_neg)) m.limit_load_factor_negative = c.n_neg;
  if (!std::isnan(c.v_c)) {
    // V_D follows a new V_C unless given too (it may have defaulted to 1.25 V_C).
    if (std::isnan(c.v_d) && m.max_dive_speed_mps < c.v_c) m.max_dive_speed_mps = 1.25 * c.v_c;
    m.max_speed_mps = c.v_c;
  }
  if (!std::isnan(c.v_d)) m.max_dive_speed_mps = c.v_d;
  if (!std::isnan(c.n_pos) || !std::isnan(c.n_neg) || !std::isnan(c.v_c) || !std::isnan(c.v_d)) perf::validate(m);
  ctx.weight_n = std::isnan(c.weight_n) ? m.weight_n : c.weight_n;
  if (!(ctx.weight_n > 0)) throw fdmkit::ModelError("", 0, "--weight-n", "expected a weight > 0 N");
  if (c.points < 2 || c.points > 100000) throw fdmkit::ModelError("", 0, "--points", "expected 2 to 100000");
  if (!c.json) print_aircraft_preamble(ctx);
  return ctx;
}

// What route (1a) took from the aircraft model, for the JSON header and the table's preamble.
json aircraft_json(const perf::AircraftPerformanceInfo& a) {
  return {{"route", "aircraft model (1a)"},
          {"mass_kg", a.mass_kg}, {"wing_area_m2", a.wing_area_m2}, {"span_m", a.span_m},
          {"cl_max_trimmed", a.cl_max_model}, {"cl_max_alpha_deg", to_deg(a.cl_max_alpha_rad)},
          {"cl_max_limited_by", perf::to_string(a.cl_max_limited_by)}, {"cl_max_overridden", a.cl_max_overridden},
          {"cl_min_trimmed", a.cl_min_model}, {"cl_min_alpha_deg", to_deg(a.cl_min_alpha_rad)},
          {"cl_min_limited_by", perf::to_string(a.cl_min_limited_by)}, {"cl_min_overridden", a.cl_min_overridden},
          {"parabolic_fit", {{"cd0", a.cd0_fit}, {"k", a.k_fit}, {"rms", a.fit_rms}}},
          {"polar_depends_on_mach_alt", a.polar_depends_on_mach_alt}, {"polar_nodes", a.polar_nodes},
          {"polar_mach", a.polar_mach}, {"polar_alt_m", a.polar_alt_m},
          {"engine", a.engine_description}, {"fuel_flow_available", a.fuel_flow_available},
          {"notes", a.notes}};
}

void print_aircraft_preamble(const Context& ctx) {
  if (!ctx.aircraft) return;
  const auto& a = *ctx.aircraft;
  fmt::print("From the aircraft model {}: trimmed CLmax {:.4g} at alpha {:.3g} deg ({}), CLmin {:.4g} ({}); {}\n",
             a.aircraft_file, a.cl_max_model, to_deg(a.cl_max_alpha_rad), perf::to_string(a.cl_max_limited_by),
             a.cl_min_model, perf::to_string(a.cl_min_limited_by), a.engine_description);
  for (const auto& n : a.notes) fmt::print("  note: {}\n", n);
  fmt::print("\n");
}

double altitude(const Common& c, double fallback = 0.0) { return std::isnan(c.alt_m) ? fallback : c.alt_m; }

const char* engine_name(perf::EngineKind k) {
  switch (k) {
    case perf::EngineKind::jet: return "jet";
    case perf::EngineKind::propeller: return "propeller";
    case perf::EngineKind::none: return "none";
  }
  return "none";
}

json header(const std::string& command, const Context& ctx, const Common& c) {
  json j = {{"command", "perf " + command},
            {"model", {{"name", ctx.model.name}, {"file", c.params}, {"engine", engine_name(ctx.model.propulsion.kind)}}},
            {"weight_n", ctx.weight_n},
            {"temperature_offset_k", c.temperature_offset_k}};
  if (ctx.aircraft) j["model"]["from_aircraft"] = aircraft_json(*ctx.aircraft);
  return j;
}

// Runs the plotting script on the JSON; argv passed directly, no shell.
void plot(const std::string& kind, const json& data, const std::string& png) {
  char tmpl[] = "/tmp/fdmkit_perf_XXXXXX.json";
  const int fd = mkstemps(tmpl, 5);
  if (fd < 0) throw fdmkit::RunError("perf --plot: cannot create a temporary file");
  {
    const std::string text = data.dump();
    const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
    ::close(fd);
    if (!ok) { std::remove(tmpl); throw fdmkit::RunError("perf --plot: cannot write the temporary file"); }
  }
  const std::string python = "/usr/bin/python3";
  const std::string script = std::string(FDMKIT_SOURCE_DIR) + "/python/fdmkit/perf_plots.py";
  std::vector<std::string> args = {python, script, kind, tmpl, png};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid;
  const int rc = posix_spawn(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ);
  int status = 0;
  if (rc == 0) waitpid(pid, &status, 0);
  std::remove(tmpl);
  if (rc != 0) throw fdmkit::RunError("perf --plot: cannot start " + python);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw fdmkit::RunError("perf --plot: " + script + " failed for " + png);
}

void emit(const Common& c, const std::string& kind, const json& j, const std::function<void()>& table) {
  if (c.json) std::cout << j.dump(2) << "\n";
  else table();
  if (!c.plot.empty()) {
    plot(kind, j, c.plot);
    if (!c.json) fmt::print("\nplot written to {}\n", c.plot);
  }
}

// A fixed-width table; rows are subsampled to at most `max_rows` (first and last kept).
void table(const std::vector<std::string>& head, const std::vector<std::vector<double>>& cols,
           size_t max_rows = 25) {
  for (const auto& h : head) fmt::print("{:>14}", h);
  fmt::print("\n");
  const size_t n = cols.empty() ? 0 : cols[0].size();
  const size_t stride = n > max_rows ? (n + max_rows - 2) / (max_rows - 1) : 1;
  for (size_t i = 0; i < n; i += stride) {
    for (const auto& col : cols) fmt::print("{:>14.5g}", col[i]);
    fmt::print("\n");
    if (i + stride >= n && i != n - 1) {
      for (const auto& col : cols) fmt::print("{:>14.5g}", col[n - 1]);
      fmt::print("\n");
    }
  }
}

void line(const std::string& label, double value, const std::string& unit) {
  fmt::print("  {:<44} {:>12.6g} {}\n", label, value, unit);
}

template <class T, class F>
std::vector<double> column(const std::vector<T>& v, F f) {
  std::vector<double> out;
  out.reserve(v.size());
  for (const T& x : v) out.push_back(f(x));
  return out;
}

// ---------------------------------------------------------------- steady level flight

json summary_json(const perf::SteadyFlightSummary& s) {
  return {{"alt_m", s.alt_m}, {"density_kgpm3", s.density}, {"stall_speed_mps", s.stall_speed_mps},
          {"min_thrust_speed_mps", s.min_thrust_speed_mps}, {"min_thrust_n", s.min_thrust_n},
          {"min_thrust_cl", s.min_thrust_cl}, {"min_thrust_at_stall", s.min_thrust_at_stall},
          {"min_power_speed_mps", s.min_power_speed_mps}, {"min_power_w", s.min_power_w},
          {"min_power_cl", s.min_power_cl}, {"min_power_at_stall", s.min_power_at_stall},
          {"level_flight_possible", s.level_flight_possible},
          {"min_level_speed_mps", s.min_level_speed_mps},
          {"min_level_limited_by", perf::to_string(s.min_level_limited_by)},
          {"max_level_speed_mps", s.max_level_speed_mps},
          {"max_level_limited_by", perf::to_string(s.max_level_limited_by)},
          {"max_level_speed_thrust_mps", s.max_level_speed_thrust_mps}};
}

void level_curve_command(CLI::App* perf_app, const std::string& name, bool power) {
  auto c = std::make_shared<Common>();
  auto* sub = perf_app->add_subcommand(name, power ? "power required and available against speed"
                                                   : "thrust required and available against speed");
  add_common(sub, *c, true);
  auto tas = std::make_shared<double>(kNaN);
  sub->add_option("--tas-mps", *tas, "also report level flight at this true airspeed, m/s");
  sub->callback([c, name, power, tas] {
    Context ctx = load(*c);
    const double h = altitude(*c);
    const perf::LevelFlightCurve curve = perf::level_flight_curve(ctx.model, ctx.atm, h, ctx.weight_n, c->points);
    const perf::CruiseSpeeds cs = perf::best_cruise_speeds(ctx.model, ctx.atm, h, ctx.weight_n);
    const auto& p = curve.points;
    json j = header(name, ctx, *c);
    j["alt_m"] = h;
    j["summary"] = summary_json(curve.summary);
    j["best_range_tas_mps"] = cs.best_range_tas_mps;
    j["best_endurance_tas_mps"] = cs.best_endurance_tas_mps;
    j["range_criterion"] = cs.range_criterion;
    j["endurance_criterion"] = cs.endurance_criterion;
    j["max_speed_mps"] = ctx.model.max_speed_mps;
    perf::LevelFlightPoint at{};
    if (!std::isnan(*tas)) {
      if (!(*tas > 0)) throw fdmkit::ModelError("", 0, "--tas-mps", "expected a speed > 0 m/s");
      at = perf::level_flight(ctx.model, ctx.atm, *tas, h, ctx.weight_n);
      j["at_tas"] = {{"tas_mps", at.tas_mps}, {"eas_mps", at.eas_mps}, {"mach", at.mach}, {"cl", at.cl},
                     {"cd", at.cd}, {"lift_to_drag", at.lift_to_drag}, {"thrust_required_n", at.thrust_required_n},
                     {"power_required_w", at.power_required_w}, {"thrust_available_n", at.thrust_available_n},
                     {"power_available_w", at.power_available_w}, {"above_stall", at.above_stall}};
    }
    j["curve"] = {{"tas_mps", column(p, [](auto& x) { return x.tas_mps; })},
                  {"eas_mps", column(p, [](auto& x) { return x.eas_mps; })},
                  {"mach", column(p, [](auto& x) { return x.mach; })},
                  {"cl", column(p, [](auto& x) { return x.cl; })},
                  {"cd", column(p, [](auto& x) { return x.cd; })},
                  {"lift_to_drag", column(p, [](auto& x) { return x.lift_to_drag; })},
                  {"thrust_required_n", column(p, [](auto& x) { return x.thrust_required_n; })},
                  {"thrust_available_n", column(p, [](auto& x) { return x.thrust_available_n; })},
                  {"power_required_w", column(p, [](auto& x) { return x.power_required_w; })},
                  {"power_available_w", column(p, [](auto& x) { return x.power_available_w; })}};
    emit(*c, name, j, [&] {
      const auto& s = curve.summary;
      fmt::print("{} at {} m, W = {} N ({})\n\n", power ? "Power" : "Thrust", h, ctx.weight_n, ctx.model.name);
      if (power)
        table({"tas_mps", "mach", "cl", "L/D", "P_req_kw", "P_avail_kw"},
              {j["curve"]["tas_mps"], j["curve"]["mach"], j["curve"]["cl"], j["curve"]["lift_to_drag"],
               column(p, [](auto& x) { return x.power_required_w / 1e3; }),
               column(p, [](auto& x) { return x.power_available_w / 1e3; })});
      else
        table({"tas_mps", "mach", "cl", "cd", "L/D", "T_req_n", "T_avail_n"},
              {j["curve"]["tas_mps"], j["curve"]["mach"], j["curve"]["cl"], j["curve"]["cd"],
               j["curve"]["lift_to_drag"], j["curve"]["thrust_required_n"], j["curve"]["thrust_available_n"]});
      fmt::print("\n");
      line("stall speed", s.stall_speed_mps, "m/s");
      line("minimum thrust (drag) speed", s.min_thrust_speed_mps, "m/s");
      line("minimum thrust required", s.min_thrust_n, "N");
      line("  CL there", s.min_thrust_cl, "");
      line("minimum power speed", s.min_power_speed_mps, "m/s");
      line("minimum power required", s.min_power_w, "W");
      line("  CL there", s.min_power_cl, "");
      if (s.level_flight_possible) {
        line(std::string("minimum level speed (") + perf::to_string(s.min_level_limited_by) + ")", s.min_level_speed_mps, "m/s");
        line(std::string("maximum level speed (") + perf::to_string(s.max_level_limited_by) + ")", s.max_level_speed_mps, "m/s");
        if (s.max_level_speed_thrust_mps > 0) line("  where thrust available = required", s.max_level_speed_thrust_mps, "m/s");
      } else {
        fmt::print("  level flight is not possible: thrust available is below thrust required\n");
      }
      line("best range speed", cs.best_range_tas_mps, "m/s");
      line("best endurance speed", cs.best_endurance_tas_mps, "m/s");
      if (!std::isnan(*tas)) {
        line(fmt::format("at {:g} m/s: CL", at.tas_mps), at.cl, at.above_stall ? "" : "(above CLmax: stalled)");
        line("  thrust required", at.thrust_required_n, "N");
        line("  power required", at.power_required_w, "W");
        line("  thrust available", at.thrust_available_n, "N");
      }
    });
  });
}

// ---------------------------------------------------------------- stall

void stall_command(CLI::App* perf_app) {
  auto c = std::make_shared<Common>();
  auto* sub = perf_app->add_subcommand("stall", "stall speeds, clean and per flap setting, with altitude and weight");
  add_common(sub, *c, true);
  auto max_alt = std::make_shared<double>(12000.0);
  sub->add_option("--max-alt-m", *max_alt, "top of the altitude sweep, m")->capture_default_str();
  sub->callback([c, max_alt] {
    Context ctx = load(*c);
    const double h = altitude(*c);
    const auto now = perf::stall_speeds(ctx.model, ctx.atm, h, ctx.weight_n);
    std::vector<double> alts;
    for (int i = 0; i <= 48; ++i) alts.push_back(*max_alt * i / 48.0);
    std::vector<double> weights = {ctx.weight_n};
    if (ctx.model.zero_fuel_weight_n() < ctx.weight_n) weights.push_back(ctx.model.zero_fuel_weight_n());
    const auto sweep = perf::stall_sweep(ctx.model, ctx.atm, alts, weights);
    json j = header("stall", ctx, *c);
    j["alt_m"] = h;
    j["configurations"] = json::array();
    for (const auto& s : now)
      j["configurations"].push_back({{"configuration", s.configuration}, {"flap_deflection_deg", s.flap_deflection_deg},
                                     {"cl_max", s.cl_max}, {"tas_mps", s.tas_mps}, {"eas_mps", s.eas_mps}});
    json series = json::array();
    for (size_t i = 0; i < sweep.size(); i += alts.size()) {
      std::vector<double> v, e;
      for (size_t k = 0; k < alts.size(); ++k) { v.push_back(sweep[i + k].tas_mps); e.push_back(sweep[i + k].eas_mps); }
      series.push_back({{"configuration", sweep[i].configuration}, {"weight_n", sweep[i].weight_n},
                        {"tas_mps", v}, {"eas_mps", e}});
    }
    j["sweep"] = {{"alt_m", alts}, {"series", series}};
    emit(*c, "stall", j, [&] {
      fmt::print("Stall speeds at {} m, W = {} N ({})\n\n", h, ctx.weight_n, ctx.model.name);
      fmt::print("{:>14}{:>14}{:>14}{:>14}{:>14}\n", "config", "flap_deg", "cl_max", "tas_mps", "eas_mps");
      for (const auto& s : now)
        fmt::print("{:>14}{:>14.4g}{:>14.4g}{:>14.5g}{:>14.5g}\n", s.configuration, s.flap_deflection_deg, s.cl_max, s.tas_mps, s.eas_mps);
      fmt::print("\nClean stall speed (TAS, m/s) against altitude:\n");
      std::vector<std::vector<double>> cols = {alts};
      std::vector<std::string> head = {"alt_m"};
      for (size_t i = 0; i < weights.size(); ++i) {
        head.push_back(fmt::format("W={:.0f}N", weights[i]));
        cols.push_back(std::vector<double>(series[i]["tas_mps"]));
      }
      table(head, cols, 13);
    });
  });
}

// ---------------------------------------------------------------- (L/D)max and the polar

void ld_command(CLI::App* perf_app) {
  auto c = std::make_shared<Common>();
  auto* sub = perf_app->add_subcommand("ld", "(L/D)max, its CL and speed, and the drag polar");
  add_common(sub, *c, true);
  sub->callback([c] {
    Context ctx = load(*c);
    const double h = altitude(*c);
    const auto& m = ctx.model;
    const perf::LiftToDragMax ld = perf::max_lift_to_drag(m, ctx.atm, h, ctx.weight_n);
    const perf::CruiseSpeeds cs = perf::best_cruise_speeds(m, ctx.atm, h, ctx.weight_n);
    std::vector<double> cl, cd, e;
    for (int i = 0; i < c->points; ++i) {
      const double x = m.cl_min + (m.cl_max - m.cl_min) * i / (c->points - 1);
      cl.push_back(x);
      cd.push_back(m.drag_coefficient(x, ld.tas_mps, h));
      e.push_back(x / cd.back());
    }
    auto at_cl = [&](double x) {
      const double d = m.drag_coefficient(x, ld.tas_mps, h);
      return json{{"cl", x}, {"cd", d}, {"lift_to_drag", x / d}};
    };
    json j = header("ld", ctx, *c);
    j["alt_m"] = h;
    j["lift_to_drag_max"] = {{"lift_to_drag", ld.lift_to_drag}, {"cl", ld.cl}, {"cd", ld.cd},
                             {"tas_mps", ld.tas_mps}, {"eas_mps", ld.eas_mps}, {"at_stall", ld.at_stall}};
    j["best_range"] = at_cl(cs.best_range_cl);
    j["best_range"]["tas_mps"] = cs.best_range_tas_mps;
    j["best_range"]["criterion"] = cs.range_criterion;
    j["best_endurance"] = at_cl(cs.best_endurance_cl);
    j["best_endurance"]["tas_mps"] = cs.best_endurance_tas_mps;
    j["best_endurance"]["criterion"] = cs.endurance_criterion;
    j["cl_max"] = m.cl_max;
    j["cl_min"] = m.cl_min;
    j["polar"] = {{"cl", cl}, {"cd", cd}, {"lift_to_drag", e}};
    emit(*c, "ld", j, [&] {
      fmt::print("Lift-to-drag ratio at {} m, W = {} N ({})\n\n", h, ctx.weight_n, m.name);
      line("(L/D)max", ld.lift_to_drag, "");
      line("  CL there", ld.cl, "");
      line("  CD there", ld.cd, "");
      line("  speed (TAS)", ld.tas_mps, "m/s");
      line("  speed (EAS)", ld.eas_mps, "m/s");
      line("best range CL (" + cs.range_criterion + ")", cs.best_range_cl, "");
      line("  speed (TAS)", cs.best_range_tas_mps, "m/s");
      line("best endurance CL (" + cs.endurance_criterion + ")", cs.best_endurance_cl, "");
      line("  speed (TAS)", cs.best_endurance_tas_mps, "m/s");
      fmt::print("\nDrag polar:\n");
      table({"cl", "cd", "L/D"}, {cl, cd, e}, 15);
    });
  });
}

// ---------------------------------------------------------------- range and endurance

void cruise_command(CLI::App* perf_app, const std::string& name) {
  const bool range = name == "range";
  auto c = std::make_shared<Common>();
  auto* sub = perf_app->add_subcommand(name, range ? "Breguet range, closed form and integrated with fuel burn"
                                                   : "Breguet endurance, closed form and integrated with fuel burn");
  add_common(sub, *c, false);
  sub->add_option("--alt-m", c->alt_m, "cruise altitude, m (default: cruise_altitude_m of the file)");
  auto schedule = std::make_shared<std::string>("constant-cl");
  auto cl = std::make_shared<double>(kNaN);
  auto tas = std::make_shared<double>(kNaN);
  auto dt = std::make_shared<double>(60.0);
  auto fuel = std::make_shared<double>(0.0);
  sub->add_option("--schedule", *schedule, "speed schedule")->check(CLI::IsMember({"constant-cl", "constant-speed"}))->capture_default_str();
  sub->add_option("--cl", *cl, std::string("lift coefficient held (default: best ") + (range ? "range" : "endurance") + " CL at the start weight)");
  sub->add_option("--tas-mps", *tas, std::string("speed held, m/s (default: best ") + (range ? "range" : "endurance") + " speed at the start weight)");
  sub->add_option("--dt-s", *dt, "integration step, s")->capture_default_str();
  sub->add_option("--fuel-kg", *fuel, "fuel to burn, kg (default: all)");
  sub->callback([=] {
    Context ctx = load(*c);
    const double h = altitude(*c, ctx.model.cruise_altitude_m);
    if (ctx.aircraft && !ctx.model.has_fuel_consumption()) {
      // Route (1a) without a fuel flow: say so instead of inventing one.
      const std::string why = ctx.aircraft->engine_description +
                              ": the model gives no fuel flow, so " + name + " is not available. An electric "
                              "aircraft needs a battery model (fdmkit has none); for a fuel-burning engine give "
                              "tsfc_kg_per_n_s (jet) or psfc_kg_per_w_s with propeller_efficiency, and "
                              "fuel_mass_kg, in the aircraft file's [performance] section";
      json j = header(name, ctx, *c);
      j["alt_m"] = h;
      j["available"] = false;
      j["reason"] = why;
      if (c->json) std::cout << j.dump(2) << "\n";
      else fmt::print("{} not available: {}\n", range ? "Range" : "Endurance", why);
      if (!c->plot.empty()) std::cerr << "perf " << name << ": no plot written (" << name << " not available)\n";
      return;
    }
    const perf::CruiseSpeeds cs = perf::best_cruise_speeds(ctx.model, ctx.atm, h, ctx.weight_n);
    perf::CruiseOptions o;
    o.alt_m = h;
    o.schedule = *schedule == "constant-cl" ? perf::SpeedSchedule::constant_cl : perf::SpeedSchedule::constant_speed;
    o.cl = std::isnan(*cl) ? (range ? cs.best_range_cl : cs.best_endurance_cl) : *cl;
    o.tas_mps = std::isnan(*tas) ? (range ? cs.best_range_tas_mps : cs.best_endurance_tas_mps) : *tas;
    o.start_weight_n = ctx.weight_n;
    o.fuel_kg = *fuel;
    o.dt_s = *dt;
    const perf::CruiseResult r = perf::cruise(ctx.model, ctx.atm, o);
    const auto& hist = r.history;
    json j = header(name, ctx, *c);
    j["alt_m"] = h;
    j["available"] = true;
    if (ctx.aircraft)
      j["closed_form_basis"] = "least-squares parabola CD0 + k CL^2 fitted to the trimmed polar (see model.from_aircraft)";
    j["schedule"] = perf::to_string(r.schedule);
    j["dt_s"] = o.dt_s;
    j["result"] = {{"start_weight_n", r.start_weight_n}, {"end_weight_n", r.end_weight_n},
                   {"start_tas_mps", r.start_tas_mps}, {"end_tas_mps", r.end_tas_mps},
                   {"start_cl", r.start_cl}, {"end_cl", r.end_cl},
                   {"closed_form_available", r.closed_form_available},
                   {"breguet_range_m", r.breguet_range_m}, {"breguet_endurance_s", r.breguet_endurance_s},
                   {"cruise_climb_range_m", r.cruise_climb_range_m},
                   {"integrated_range_m", r.integrated_range_m}, {"integrated_endurance_s", r.integrated_endurance_s},
                   {"range_difference_m", r.range_difference_m}, {"endurance_difference_s", r.endurance_difference_s},
                   {"steps", r.steps}, {"thrust_limited", r.thrust_limited}, {"stall_limited", r.stall_limited}};
    j["history"] = {{"time_s", column(hist, [](auto& x) { return x.time_s; })},
                    {"distance_m", column(hist, [](auto& x) { return x.distance_m; })},
                    {"mass_kg", column(hist, [](auto& x) { return x.mass_kg; })},
                    {"tas_mps", column(hist, [](auto& x) { return x.tas_mps; })},
                    {"cl", column(hist, [](auto& x) { return x.cl; })},
                    {"thrust_n", column(hist, [](auto& x) { return x.thrust_n; })}};
    emit(*c, name, j, [&] {
      fmt::print("{} at {} m, {} schedule, from W = {} N burning {:.6g} kg ({})\n\n", range ? "Range" : "Endurance", h,
                 perf::to_string(r.schedule), r.start_weight_n, (r.start_weight_n - r.end_weight_n) / fdmkit::units::kStandardGravity,
                 ctx.model.name);
      line("speed, start / end", r.start_tas_mps, fmt::format("/ {:.6g} m/s", r.end_tas_mps));
      line("CL, start / end", r.start_cl, fmt::format("/ {:.6g}", r.end_cl));
      fmt::print("\n  {:<30}{:>16}{:>16}{:>16}\n", "", "closed form", "integrated", "difference");
      fmt::print("  {:<30}{:>16.7g}{:>16.7g}{:>16.3g}\n", "range, km", r.breguet_range_m / 1e3, r.integrated_range_m / 1e3, r.range_difference_m / 1e3);
      fmt::print("  {:<30}{:>16.7g}{:>16.7g}{:>16.3g}\n", "endurance, h", r.breguet_endurance_s / 3600, r.integrated_endurance_s / 3600, r.endurance_difference_s / 3600);
      fmt::print("\n");
      line("cruise-climb Breguet range (start L/D)", r.cruise_climb_range_m / 1e3, "km");
      line("RK4 steps of " + fmt::format("{:g}", o.dt_s) + " s", r.steps, "");
      if (r.thrust_limited) fmt::print("  warning: thrust required exceeds thrust available on part of this cruise\n");
      if (r.stall_limited) fmt::print("  warning: CL exceeds CLmax on part of this cruise\n");
    });
  });
}

// ---------------------------------------------------------------- glide

void glide_command(CLI::App* perf_app) {
  auto c = std::make_shared<Common>();
  auto* sub = perf_app->add_subcommand("glide", "minimum glide angle, best glide, minimum sink, distance from a height");
  add_common(sub, *c, true);
  auto height = std::make_shared<double>(1000.0);
  sub->add_option("--height-m", *height, "height above --alt-m to glide from, m")->capture_default_str();
  sub->callback([c, height] {
    Context ctx = load(*c);
    const double h = altitude(*c);
    if (!(*height >= 0)) throw fdmkit::ModelError("", 0, "--height-m", "expected a height >= 0 m");
    const perf::GlideCurve g = perf::glide_curve(ctx.model, ctx.atm, h, ctx.weight_n, *height, c->points);
    const auto& s = g.summary;
    json j = header("glide", ctx, *c);
    j["alt_m"] = h;
    j["summary"] = {{"stall_speed_mps", s.stall_speed_mps}, {"max_lift_to_drag", s.max_lift_to_drag},
                    {"min_glide_angle_deg", to_deg(s.min_glide_angle_rad)}, {"best_glide_tas_mps", s.best_glide_tas_mps},
                    {"best_glide_cl", s.best_glide_cl}, {"best_glide_sink_mps", s.best_glide_sink_mps},
                    {"best_glide_horizontal_speed_mps", s.best_glide_tas_mps * std::cos(s.min_glide_angle_rad)},
                    {"min_sink_mps", s.min_sink_mps}, {"min_sink_tas_mps", s.min_sink_tas_mps},
                    {"min_sink_cl", s.min_sink_cl}, {"min_sink_at_stall", s.min_sink_at_stall},
                    {"height_m", s.height_m}, {"glide_distance_m", s.glide_distance_m},
                    {"glide_distance_energy_m", s.glide_distance_energy_m},
                    {"glide_distance_integrated_m", s.glide_distance_integrated_m},
                    {"glide_time_integrated_s", s.glide_time_integrated_s},
                    {"glide_distance_difference_m", s.glide_distance_difference_m}};
    const auto& p = g.points;
    j["curve"] = {{"tas_mps", column(p, [](auto& x) { return x.tas_mps; })},
                  {"horizontal_speed_mps", column(p, [](auto& x) { return x.horizontal_speed_mps; })},
                  {"sink_rate_mps", column(p, [](auto& x) { return x.sink_rate_mps; })},
                  {"glide_angle_deg", column(p, [](auto& x) { return to_deg(x.glide_angle_rad); })},
                  {"lift_to_drag", column(p, [](auto& x) { return x.lift_to_drag; })}};
    emit(*c, "glide", j, [&] {
      fmt::print("Glide at {} m, W = {} N ({}), no thrust\n\n", h, ctx.weight_n, ctx.model.name);
      table({"tas_mps", "sink_mps", "gamma_deg", "L/D"},
            {j["curve"]["tas_mps"], j["curve"]["sink_rate_mps"], j["curve"]["glide_angle_deg"], j["curve"]["lift_to_drag"]});
      fmt::print("\n");
      line("(L/D)max", s.max_lift_to_drag, "");
      line("minimum glide angle", to_deg(s.min_glide_angle_rad), "deg");
      line("best glide speed (TAS)", s.best_glide_tas_mps, "m/s");
      line("  sink rate there", s.best_glide_sink_mps, "m/s");
      line("minimum sink rate", s.min_sink_mps, "m/s");
      line("  speed (TAS)", s.min_sink_tas_mps, "m/s");
      if (s.height_m > 0) {
        line(fmt::format("distance from {:g} m, h (L/D)max", s.height_m), s.glide_distance_m, "m");
        line("  with the kinetic energy given up", s.glide_distance_energy_m, "m");
        line("  integrated (point mass, constant CL)", s.glide_distance_integrated_m, "m");
        line("  integrated - h (L/D)max", s.glide_distance_difference_m, "m");
        line("  time (integrated)", s.glide_time_integrated_s, "s");
      }
    });
  });
}

// ---------------------------------------------------------------- level turn

void turn_command(CLI::App* perf_app) {
  auto c = std::make_shared<Common>();
  auto* sub = perf_app->add_subcommand("turn", "level turn: radius and rate, limits by stall, structure and thrust");
  add_common(sub, *c, true);
  auto bank = std::make_shared<double>(kNaN);
  auto nz = std::make_shared<double>(kNaN);
  auto tas = std::make_shared<double>(kNaN);
  auto* ob = sub->add_option("--bank-deg", *bank, "bank angle of the turn, deg (default 60)");
  auto* on = sub->add_option("--load-factor", *nz, "load factor of the turn (> 1)");
  ob->excludes(on);
  sub->add_option("--tas-mps", *tas, "also report the turn at this speed, m/s");
  sub->callback([=] {
    Context ctx = load(*c);
    const double h = altitude(*c);
    const auto& m = ctx.model;
    double n = 2.0;
    if (!std::isnan(*nz)) n = *nz;
    else if (!std::isnan(*bank)) {
      if (!(*bank > 0 && *bank < 90)) throw fdmkit::ModelError("", 0, "--bank-deg", "expected a bank angle in (0, 90) deg");
      n = 1.0 / std::cos(fdmkit::units::deg(*bank));
    }
    if (!(n > 1)) throw fdmkit::ModelError("", 0, "--load-factor", "expected a load factor > 1");
    const perf::TurnEnvelope env = perf::turn_envelope(m, ctx.atm, h, ctx.weight_n, c->points);
    const double v_min = perf::stall_speed_mps(m, ctx.atm, h, ctx.weight_n, n);
    const perf::LevelTurn at_min = perf::level_turn(m, ctx.atm, v_min, h, ctx.weight_n, n);
    const auto& p = env.points;
    std::vector<double> rr, rw;
    std::vector<bool> inst, sust;
    for (const auto& x : p) {
      const perf::LevelTurn t = perf::level_turn(m, ctx.atm, x.tas_mps, h, ctx.weight_n, n);
      rr.push_back(t.radius_m);
      rw.push_back(to_deg(t.rate_radps));
      inst.push_back(n <= x.n_instantaneous * (1 + 1e-12));
      sust.push_back(n <= x.n_sustained * (1 + 1e-12));
    }
    auto turn_json = [](const perf::LevelTurn& t) {
      return json{{"tas_mps", t.tas_mps}, {"load_factor", t.load_factor}, {"bank_deg", to_deg(t.bank_rad)},
                  {"radius_m", t.radius_m}, {"rate_degps", to_deg(t.rate_radps)}, {"cl", t.cl},
                  {"thrust_required_n", t.thrust_required_n}, {"thrust_available_n", t.thrust_available_n},
                  {"within_stall", t.within_stall}, {"within_structure", t.within_structure}, {"within_thrust", t.within_thrust}};
    };
    json j = header("turn", ctx, *c);
    j["alt_m"] = h;
    j["request"] = {{"load_factor", n}, {"bank_deg", to_deg(std::acos(1.0 / n))},
                    {"min_speed_mps", v_min}, {"at_min_speed", turn_json(at_min)}};
    if (!std::isnan(*tas)) j["request"]["at_tas"] = turn_json(perf::level_turn(m, ctx.atm, *tas, h, ctx.weight_n, n));
    j["envelope"] = {{"stall_speed_mps", env.stall_speed_mps}, {"corner_speed_mps", env.corner_speed_mps},
                     {"limit_load_factor", m.limit_load_factor_positive},
                     {"max_rate_instantaneous_degps", to_deg(env.max_rate_instantaneous_radps)},
                     {"max_rate_instantaneous_tas_mps", env.max_rate_instantaneous_tas_mps},
                     {"min_radius_instantaneous_m", env.min_radius_instantaneous_m},
                     {"min_radius_instantaneous_tas_mps", env.min_radius_instantaneous_tas_mps},
                     {"max_rate_sustained_degps", to_deg(env.max_rate_sustained_radps)},
                     {"max_rate_sustained_tas_mps", env.max_rate_sustained_tas_mps},
                     {"min_radius_sustained_m", env.min_radius_sustained_m},
                     {"min_radius_sustained_tas_mps", env.min_radius_sustained_tas_mps}};
    j["curve"] = {{"tas_mps", column(p, [](auto& x) { return x.tas_mps; })},
                  {"n_stall", column(p, [](auto& x) { return x.n_stall; })},
                  {"n_structure", column(p, [](auto& x) { return x.n_structure; })},
                  {"n_thrust", column(p, [](auto& x) { return x.n_thrust; })},
                  {"n_instantaneous", column(p, [](auto& x) { return x.n_instantaneous; })},
                  {"n_sustained", column(p, [](auto& x) { return x.n_sustained; })},
                  {"rate_instantaneous_degps", column(p, [](auto& x) { return to_deg(x.max_rate_instantaneous_radps); })},
                  {"rate_sustained_degps", column(p, [](auto& x) { return to_deg(x.max_rate_sustained_radps); })},
                  {"radius_instantaneous_m", column(p, [](auto& x) { return x.min_radius_instantaneous_m; })},
                  {"radius_sustained_m", column(p, [](auto& x) { return x.min_radius_sustained_m; })},
                  {"requested_radius_m", rr}, {"requested_rate_degps", rw},
                  {"requested_instantaneous_ok", inst}, {"requested_sustained_ok", sust}};
    emit(*c, "turn", j, [&] {
      fmt::print("Level turn at {} m, W = {} N ({}): n = {:.4g}, bank {:.4g} deg\n\n", h, ctx.weight_n, m.name, n,
                 to_deg(std::acos(1.0 / n)));
      table({"tas_mps", "n_stall", "n_thrust", "n_sustained", "R_req_m", "w_req_degps", "w_sust_degps"},
            {j["curve"]["tas_mps"], j["curve"]["n_stall"], j["curve"]["n_thrust"], j["curve"]["n_sustained"], rr, rw,
             j["curve"]["rate_sustained_degps"]});
      fmt::print("\n");
      line(fmt::format("slowest turn at n = {:.4g} (stall)", n), v_min, "m/s");
      line("  radius there", at_min.radius_m, "m");
      line("  rate there", to_deg(at_min.rate_radps), "deg/s");
      line("  thrust required / available", at_min.thrust_required_n, fmt::format("/ {:.6g} N", at_min.thrust_available_n));
      if (j["request"].contains("at_tas")) {
        const auto& t = j["request"]["at_tas"];
        line(fmt::format("at {:g} m/s: radius", *tas), t["radius_m"], "m");
        line("  rate", t["rate_degps"], "deg/s");
        fmt::print("  within stall: {}, structure: {}, thrust: {}\n", bool(t["within_stall"]), bool(t["within_structure"]),
                   bool(t["within_thrust"]));
      }
      line("corner speed", env.corner_speed_mps, "m/s");
      line("max instantaneous turn rate", to_deg(env.max_rate_instantaneous_radps), "deg/s");
      line("min instantaneous radius", env.min_radius_instantaneous_m, "m");
      line("max sustained turn rate", to_deg(env.max_rate_sustained_radps), "deg/s");
      line("  at speed", env.max_rate_sustained_tas_mps, "m/s");
      line("min sustained radius", env.min_radius_sustained_m, "m");
      line("  at speed", env.min_radius_sustained_tas_mps, "m/s");
    });
  });
}

// ---------------------------------------------------------------- pull-up and push-over

void pullup_command(CLI::App* perf_app) {
  auto c = std::make_shared<Common>();
  auto* sub = perf_app->add_subcommand("pullup", "pull-up, push-over and pull-down: radius and rate at a load factor");
  add_common(sub, *c, true);
  auto nz = std::make_shared<double>(kNaN);
  auto npush = std::make_shared<double>(kNaN);
  sub->add_option("--load-factor", *nz, "pull-up and pull-down load factor (default: the positive limit)");
  sub->add_option("--push-load-factor", *npush, "push-over load factor, < 1 (default: the negative limit)");
  sub->callback([=] {
    Context ctx = load(*c);
    const double h = altitude(*c);
    const auto& m = ctx.model;
    const double n = std::isnan(*nz) ? m.limit_load_factor_positive : *nz;
    const double np = std::isnan(*npush) ? m.limit_load_factor_negative : *npush;
    const perf::SpeedInterval iv = perf::speed_interval(m, ctx.atm, h, ctx.weight_n);
    const double hi = m.max_dive_speed_mps > iv.lower_mps ? m.max_dive_speed_mps : iv.upper_mps;
    std::vector<perf::VerticalManoeuvre> up, push, down;
    for (int i = 0; i < c->points; ++i) {
      const double v = iv.lower_mps + (hi - iv.lower_mps) * i / (c->points - 1);
      up.push_back(perf::pull_up(m, ctx.atm, v, h, ctx.weight_n, n));
      push.push_back(perf::push_over(m, ctx.atm, v, h, ctx.weight_n, np));
      down.push_back(perf::pull_down(m, ctx.atm, v, h, ctx.weight_n, n));
    }
    // Slowest speed for each manoeuvre: where the lift coefficient reaches CLmax (or CLmin).
    const double v_up = perf::stall_speed_mps(m, ctx.atm, h, ctx.weight_n, n);
    const double v_push = np < 0 ? perf::stall_speed_mps(m, ctx.atm, h, ctx.weight_n, np, m.cl_min) : iv.lower_mps;
    auto pack = [](const std::vector<perf::VerticalManoeuvre>& v) {
      std::vector<bool> ok;
      for (const auto& x : v) ok.push_back(x.within_stall && x.within_structure);
      return json{{"radius_m", column(v, [](auto& x) { return x.radius_m; })},
                  {"rate_degps", column(v, [](auto& x) { return to_deg(x.rate_radps); })},
                  {"feasible", ok}};
    };
    auto one = [](const perf::VerticalManoeuvre& x) {
      return json{{"tas_mps", x.tas_mps}, {"load_factor", x.load_factor}, {"radius_m", x.radius_m},
                  {"rate_degps", to_deg(x.rate_radps)}};
    };
    json j = header("pullup", ctx, *c);
    j["alt_m"] = h;
    j["load_factor"] = n;
    j["push_load_factor"] = np;
    j["stall_speed_mps"] = iv.lower_mps;
    j["min_speed"] = {{"pull_up", one(perf::pull_up(m, ctx.atm, v_up, h, ctx.weight_n, n))},
                      {"push_over", one(perf::push_over(m, ctx.atm, v_push, h, ctx.weight_n, np))},
                      {"pull_down", one(perf::pull_down(m, ctx.atm, v_up, h, ctx.weight_n, n))}};
    j["curve"] = {{"tas_mps", column(up, [](auto& x) { return x.tas_mps; })},
                  {"pull_up", pack(up)}, {"push_over", pack(push)}, {"pull_down", pack(down)}};
    emit(*c, "pullup", j, [&] {
      fmt::print("Vertical manoeuvres at {} m, W = {} N ({}): pull-up/pull-down n = {:.4g}, push-over n = {:.4g}\n\n", h,
                 ctx.weight_n, m.name, n, np);
      table({"tas_mps", "R_pullup_m", "w_pullup_dps", "R_push_m", "w_push_dps", "R_pulldn_m"},
            {j["curve"]["tas_mps"], j["curve"]["pull_up"]["radius_m"], j["curve"]["pull_up"]["rate_degps"],
             j["curve"]["push_over"]["radius_m"], j["curve"]["push_over"]["rate_degps"], j["curve"]["pull_down"]["radius_m"]});
      fmt::print("\n");
      for (const char* k : {"pull_up", "push_over", "pull_down"}) {
        const auto& x = j["min_speed"][k];
        line(fmt::format("{}: slowest speed (CL limit)", k), x["tas_mps"], "m/s");
        line("  radius / rate there", x["radius_m"], fmt::format("m / {:.4g} deg/s", double(x["rate_degps"])));
      }
    });
  });
}

// ---------------------------------------------------------------- V-n diagram

void vn_command(CLI::App* perf_app) {
  auto c = std::make_shared<Common>();
  auto* sub = perf_app->add_subcommand("vn", "V-n diagram: manoeuvre envelope and gust lines (14 CFR 23.341)");
  add_common(sub, *c, true);
  sub->callback([c] {
    Context ctx = load(*c);
    const double h = altitude(*c);
    const perf::VnDiagram d = perf::vn_diagram(ctx.model, ctx.atm, h, ctx.weight_n, c->points);
    auto pts = [](const std::vector<perf::VnPoint>& v) {
      return json{{"tas_mps", column(v, [](auto& x) { return x.tas_mps; })},
                  {"eas_mps", column(v, [](auto& x) { return x.eas_mps; })},
                  {"load_factor", column(v, [](auto& x) { return x.load_factor; })}};
    };
    const double sqrt_sigma = std::sqrt(d.density / perf::kSeaLevelDensity);
    json j = header("vn", ctx, *c);
    j["alt_m"] = h;
    j["density_kgpm3"] = d.density;
    j["speeds"] = {{"stall_speed_mps", d.stall_speed_mps}, {"negative_stall_speed_mps", d.negative_stall_speed_mps},
                   {"corner_speed_mps", d.corner_speed_mps}, {"negative_corner_speed_mps", d.negative_corner_speed_mps},
                   {"cruise_speed_mps", d.cruise_speed_mps}, {"dive_speed_mps", d.dive_speed_mps},
                   {"corner_speed_eas_mps", d.corner_speed_mps * sqrt_sigma}};
    j["limits"] = {{"positive", d.limit_positive}, {"negative", d.limit_negative}};
    j["upper"] = pts(d.upper);
    j["lower"] = pts(d.lower);
    j["gust"] = {{"regulation", "14 CFR 23.341(c) gust formula, 23.333(c) gust velocities"},
                 {"mean_chord_m", d.mean_chord_m}, {"lift_curve_slope_per_rad", d.lift_curve_slope_per_rad},
                 {"mass_ratio", d.mass_ratio}, {"alleviation_factor", d.alleviation_factor},
                 {"cruise", {{"ude_eas_mps", d.gust_cruise.ude_eas_mps}, {"tas_mps", d.gust_cruise.speed_tas_mps}, {"delta_n", d.gust_cruise.delta_n}}},
                 {"dive", {{"ude_eas_mps", d.gust_dive.ude_eas_mps}, {"tas_mps", d.gust_dive.speed_tas_mps}, {"delta_n", d.gust_dive.delta_n}}}};
    j["max_load_factor"] = d.max_load_factor;
    j["min_load_factor"] = d.min_load_factor;
    emit(*c, "vn", j, [&] {
      fmt::print("V-n diagram at {} m, W = {} N ({}), true airspeed\n\n", h, ctx.weight_n, ctx.model.name);
      line("1-g stall speed V_S1", d.stall_speed_mps, "m/s");
      line("-1-g stall speed (CLmin)", d.negative_stall_speed_mps, "m/s");
      line("corner speed V_A (stall line meets n_lim)", d.corner_speed_mps, "m/s");
      line("  as EAS", d.corner_speed_mps * sqrt_sigma, "m/s");
      line("negative corner (CLmin line meets n_neg)", d.negative_corner_speed_mps, "m/s");
      line("design cruise speed V_C", d.cruise_speed_mps, "m/s");
      line("design dive speed V_D", d.dive_speed_mps, "m/s");
      line("limit load factors", d.limit_positive, fmt::format("/ {:.4g}", d.limit_negative));
      line("gust: mean chord", d.mean_chord_m, "m");
      line("gust: lift-curve slope", d.lift_curve_slope_per_rad, "1/rad");
      line("gust: mass ratio mu", d.mass_ratio, "");
      line("gust: alleviation factor Kg", d.alleviation_factor, "");
      line(fmt::format("gust at V_C: Ude {:.4g} m/s EAS, n = 1 +-", d.gust_cruise.ude_eas_mps), d.gust_cruise.delta_n, "");
      line(fmt::format("gust at V_D: Ude {:.4g} m/s EAS, n = 1 +-", d.gust_dive.ude_eas_mps), d.gust_dive.delta_n, "");
      line("envelope max / min load factor", d.max_load_factor, fmt::format("/ {:.4g}", d.min_load_factor));
      fmt::print("\nBoundaries:\n");
      table({"tas_mps", "eas_mps", "n_upper", "n_lower"},
            {j["upper"]["tas_mps"], j["upper"]["eas_mps"], j["upper"]["load_factor"], j["lower"]["load_factor"]}, 15);
    });
  });
}

// ---------------------------------------------------------------- climb and ceilings

void climb_command(CLI::App* perf_app) {
  auto c = std::make_shared<Common>();
  auto* sub = perf_app->add_subcommand("climb", "rate of climb against speed, best-climb and best-angle speeds");
  add_common(sub, *c, true);
  sub->callback([c] {
    Context ctx = load(*c);
    const double h = altitude(*c);
    const perf::ClimbCurve cc = perf::climb_curve(ctx.model, ctx.atm, h, ctx.weight_n, c->points);
    const auto& s = cc.summary;
    const auto& p = cc.points;
    json j = header("climb", ctx, *c);
    j["alt_m"] = h;
    j["summary"] = {{"stall_speed_mps", s.stall_speed_mps}, {"best_climb_tas_mps", s.best_climb_tas_mps},
                    {"max_rate_of_climb_mps", s.max_rate_of_climb_mps}, {"best_angle_tas_mps", s.best_angle_tas_mps},
                    {"max_climb_angle_deg", to_deg(s.max_climb_angle_rad)}, {"rate_at_best_angle_mps", s.rate_at_best_angle_mps},
                    {"best_angle_at_stall", s.best_angle_at_stall}};
    j["curve"] = {{"tas_mps", column(p, [](auto& x) { return x.tas_mps; })},
                  {"rate_of_climb_mps", column(p, [](auto& x) { return x.rate_of_climb_mps; })},
                  {"climb_angle_deg", column(p, [](auto& x) { return to_deg(x.climb_angle_rad); })}};
    emit(*c, "climb", j, [&] {
      fmt::print("Climb at full thrust at {} m, W = {} N ({})\n\n", h, ctx.weight_n, ctx.model.name);
      table({"tas_mps", "roc_mps", "gamma_deg"}, {j["curve"]["tas_mps"], j["curve"]["rate_of_climb_mps"], j["curve"]["climb_angle_deg"]});
      fmt::print("\n");
      line("best climb speed V_y", s.best_climb_tas_mps, "m/s");
      line("  maximum rate of climb", s.max_rate_of_climb_mps, "m/s");
      line(std::string("best angle speed V_x") + (s.best_angle_at_stall ? " (at stall)" : ""), s.best_angle_tas_mps, "m/s");
      line("  maximum climb angle", to_deg(s.max_climb_angle_rad), "deg");
      line("  rate of climb there", s.rate_at_best_angle_mps, "m/s");
    });
  });
}

void ceiling_command(CLI::App* perf_app) {
  auto c = std::make_shared<Common>();
  auto* sub = perf_app->add_subcommand("ceiling", "absolute and service ceilings, time to climb");
  add_common(sub, *c, false);
  auto max_alt = std::make_shared<double>(30000.0);
  sub->add_option("--max-alt-m", *max_alt, "highest altitude searched, m")->capture_default_str();
  sub->callback([c, max_alt] {
    Context ctx = load(*c);
    if (!ctx.model.has_engine()) throw fdmkit::ModelError(ctx.model.source_file, 0, "engine", "ceilings need an engine");
    const perf::Ceilings cl = perf::ceilings(ctx.model, ctx.atm, ctx.weight_n, *max_alt);
    const auto& p = cl.profile;
    json j = header("ceiling", ctx, *c);
    j["ceilings"] = {{"absolute_found", cl.absolute_found}, {"absolute_m", cl.absolute_m},
                     {"service_found", cl.service_found}, {"service_m", cl.service_m},
                     {"service_rate_of_climb_mps", perf::kServiceCeilingClimbRate},
                     {"time_to_service_ceiling_s", cl.time_to_service_ceiling_s}};
    j["profile"] = {{"alt_m", column(p, [](auto& x) { return x.alt_m; })},
                    {"max_rate_of_climb_mps", column(p, [](auto& x) { return x.max_rate_of_climb_mps; })},
                    {"best_climb_tas_mps", column(p, [](auto& x) { return x.best_climb_tas_mps; })}};
    emit(*c, "ceiling", j, [&] {
      fmt::print("Ceilings, W = {} N ({})\n\n", ctx.weight_n, ctx.model.name);
      table({"alt_m", "roc_max_mps", "v_y_mps"}, {j["profile"]["alt_m"], j["profile"]["max_rate_of_climb_mps"], j["profile"]["best_climb_tas_mps"]});
      fmt::print("\n");
      if (cl.absolute_found) line("absolute ceiling (RC max = 0)", cl.absolute_m, "m");
      else fmt::print("  absolute ceiling not found below {} m\n", *max_alt);
      if (cl.service_found) {
        line("service ceiling (RC max = 0.508 m/s)", cl.service_m, "m");
        line("time to climb to it at V_y", cl.time_to_service_ceiling_s / 60, "min");
      } else {
        fmt::print("  service ceiling not found below {} m\n", *max_alt);
      }
    });
  });
}

// ---------------------------------------------------------------- point-mass simulation

void simulate_command(CLI::App* perf_app) {
  auto c = std::make_shared<Common>();
  auto* sub = perf_app->add_subcommand("simulate", "run a 2-D point-mass scenario (model = \"point_mass\", scenarios/perf/)");
  sub->add_option("scenario", c->params, "point-mass scenario (TOML), e.g. scenarios/perf/jet_climb.toml")->required();
  sub->add_flag("--json", c->json, "print one JSON object (summary and history) instead of tables");
  sub->add_option("--plot", c->plot, "write the time histories to this PNG file (matplotlib)");
  auto csv = std::make_shared<std::string>();
  sub->add_option("--csv", *csv, "write the history to this CSV file (default: the scenario's [output] csv)");
  sub->callback([c, csv] {
    const perf::PointMassScenario s = perf::load_point_mass_scenario(c->params);
    const perf::PointMassScenarioRun r = perf::run_point_mass_scenario(s);
    const std::string csv_path = csv->empty() ? s.csv : *csv;
    if (!csv_path.empty()) {
      std::ofstream f(csv_path);
      if (!f) throw fdmkit::RunError("perf simulate: cannot write " + csv_path);
      perf::write_point_mass_csv(r, f);
    }
    const auto& rec = r.records;
    const auto& last = rec.back();
    auto mm = [&](auto f) {
      double lo = f(rec.front()), hi = lo;
      for (const auto& x : rec) { lo = std::min(lo, f(x)); hi = std::max(hi, f(x)); }
      return std::pair{lo, hi};
    };
    const auto [v_lo, v_hi] = mm([](const auto& x) { return x.tas_mps; });
    const auto [h_lo, h_hi] = mm([](const auto& x) { return x.alt_m; });
    const auto [roc_lo, roc_hi] = mm([](const auto& x) { return x.rate_of_climb_mps; });
    // History for the plot: at most about 2000 rows (first and last kept).
    const size_t stride = rec.size() > 2000 ? (rec.size() + 1998) / 1999 : 1;
    std::vector<perf::PointMassRecord> h;
    for (size_t i = 0; i < rec.size(); i += stride) h.push_back(rec[i]);
    if (h.back().time_s != last.time_s) h.push_back(last);
    json j = {{"command", "perf simulate"},
              {"scenario", {{"file", c->params}, {"name", s.name}, {"duration_s", s.duration_s}, {"dt_s", s.dt_s}}},
              {"model", {{"name", s.model.name}, {"file", s.model_file}, {"engine", engine_name(s.model.propulsion.kind)}}},
              {"weight_n", s.initial.mass * fdmkit::units::kStandardGravity},
              {"temperature_offset_k", s.temperature_offset_k},
              {"csv", csv_path}};
    if (s.aircraft) j["model"]["from_aircraft"] = aircraft_json(*s.aircraft);
    auto state = [](const perf::PointMassRecord& x) {
      return json{{"time_s", x.time_s}, {"tas_mps", x.tas_mps}, {"gamma_deg", to_deg(x.gamma_rad)}, {"x_m", x.x_m},
                  {"alt_m", x.alt_m}, {"mass_kg", x.mass_kg}, {"thrust_n", x.thrust_n}, {"cl", x.cl}, {"cd", x.cd},
                  {"rate_of_climb_mps", x.rate_of_climb_mps}, {"load_factor", x.load_factor}, {"mach", x.mach}};
    };
    j["summary"] = {{"initial", state(rec.front())}, {"final", state(last)},
                    {"min_tas_mps", v_lo}, {"max_tas_mps", v_hi}, {"min_alt_m", h_lo}, {"max_alt_m", h_hi},
                    {"min_rate_of_climb_mps", roc_lo}, {"max_rate_of_climb_mps", roc_hi},
                    {"distance_m", last.x_m - rec.front().x_m}, {"fuel_burnt_kg", rec.front().mass_kg - last.mass_kg},
                    {"reached_stop_altitude", r.reached_stop_altitude}, {"ended_early", r.ended_early},
                    {"stalled", r.stalled}, {"records", rec.size()}};
    j["history"] = {{"time_s", column(h, [](auto& x) { return x.time_s; })},
                    {"tas_mps", column(h, [](auto& x) { return x.tas_mps; })},
                    {"gamma_deg", column(h, [](auto& x) { return to_deg(x.gamma_rad); })},
                    {"x_m", column(h, [](auto& x) { return x.x_m; })},
                    {"alt_m", column(h, [](auto& x) { return x.alt_m; })},
                    {"mass_kg", column(h, [](auto& x) { return x.mass_kg; })},
                    {"thrust_n", column(h, [](auto& x) { return x.thrust_n; })},
                    {"drag_n", column(h, [](auto& x) { return x.drag_n; })},
                    {"cl", column(h, [](auto& x) { return x.cl; })},
                    {"rate_of_climb_mps", column(h, [](auto& x) { return x.rate_of_climb_mps; })}};
    emit(*c, "simulate", j, [&] {
      fmt::print("Point-mass run {} ({}), {} s in steps of {} s\n\n", s.name, s.model.name, s.duration_s, s.dt_s);
      table({"time_s", "tas_mps", "gamma_deg", "x_m", "alt_m", "thrust_n", "cl", "roc_mps"},
            {j["history"]["time_s"], j["history"]["tas_mps"], j["history"]["gamma_deg"], j["history"]["x_m"],
             j["history"]["alt_m"], j["history"]["thrust_n"], j["history"]["cl"], j["history"]["rate_of_climb_mps"]});
      fmt::print("\n");
      line("final speed", last.tas_mps, "m/s");
      line("final flight-path angle", to_deg(last.gamma_rad), "deg");
      line("final altitude", last.alt_m, "m");
      line("distance", last.x_m - rec.front().x_m, "m");
      line("fuel burnt", rec.front().mass_kg - last.mass_kg, "kg");
      if (r.reached_stop_altitude) fmt::print("  stopped on reaching the stop altitude\n");
      if (r.ended_early) fmt::print("  warning: the speed fell to zero (tail slide), outside the point-mass model\n");
      if (r.stalled) fmt::print("  warning: CL above CLmax on part of the run\n");
      if (!csv_path.empty()) fmt::print("  history written to {}\n", csv_path);
    });
  });
}

fdmkit::cli::RegisterCommand reg{"perf", [](CLI::App& app) {
  auto* perf_app = app.add_subcommand("perf", "point-mass performance from a parameter set (aircraft/perf/*.toml) or an aircraft file");
  perf_app->require_subcommand(1);
  level_curve_command(perf_app, "thrust-curve", false);
  level_curve_command(perf_app, "power-curve", true);
  stall_command(perf_app);
  ld_command(perf_app);
  cruise_command(perf_app, "range");
  cruise_command(perf_app, "endurance");
  glide_command(perf_app);
  turn_command(perf_app);
  pullup_command(perf_app);
  vn_command(perf_app);
  climb_command(perf_app);
  ceiling_command(perf_app);
  simulate_command(perf_app);
}};

}  // namespace
