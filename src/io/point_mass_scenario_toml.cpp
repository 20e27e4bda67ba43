// Point-mass scenarios (`fdmkit perf simulate`): the TOML file read into a PointMassScenario.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/core.h>

#include "fdmkit/base/error.hpp"
#include "fdmkit/io/performance_toml.hpp"
#include "fdmkit/io/toml_reader.hpp"
#include "fdmkit/math/units.hpp"

namespace fdmkit::performance {
namespace {

constexpr double kG0 = units::kStandardGravity;

// A number or an array of numbers.
std::vector<double> channel(TomlSection& sec, const std::string& key) {
  const toml::node* n = sec.raw(key);
  if (!n) return {};
  if (n->is_array()) return *sec.numbers(key);
  return {sec.require_number(key)};
}

}  // namespace

bool is_point_mass_scenario(const toml::table& t) {
  const auto* m = t.get("model");
  return m && m->is_string() && m->value<std::string>() == "point_mass";
}

PointMassScenario load_point_mass_scenario(const std::string& path) {
  const toml::table t = parse_toml_file(path);
  TomlSection root(t, path, "");
  PointMassScenario s;
  s.file = path;
  const std::string model = root.require_string("model");
  if (model != "point_mass") root.fail("model", "expected \"point_mass\" for a point-mass scenario, got \"" + model + "\"");
  s.name = root.string("name").value_or(std::filesystem::path(path).stem().string());
  s.description = root.string("description").value_or("");
  const std::string params = root.require_string("parameters");
  const std::filesystem::path p(params);
  s.model_file = p.is_absolute() ? params : (std::filesystem::path(path).parent_path() / p).lexically_normal().string();
  if (!std::filesystem::exists(s.model_file))
    root.fail("parameters", "expected an existing parameter or aircraft file, '" + s.model_file + "' does not exist");

  if (auto env = root.section("environment")) {
    s.temperature_offset_k = env->quantity("temperature_offset", Dim::TemperatureDelta).value_or(0.0);
    env->reject_unknown();
  }
  PerformanceSource src = load_performance_source(s.model_file, s.temperature_offset_k);
  s.model = std::move(src.model);
  s.aircraft = std::move(src.aircraft);

  auto ini = root.section("initial");
  if (!ini) root.fail_missing("initial", "missing: give [initial] tas_mps, gamma_deg and alt_m");
  s.initial.v = ini->require_quantity("tas", Dim::Speed);
  s.initial.gamma = ini->require_quantity("gamma", Dim::Angle);
  s.initial.h = ini->require_quantity("alt", Dim::Length);
  s.initial.x = ini->quantity("x", Dim::Length).value_or(0.0);
  s.initial.mass = ini->quantity("mass", Dim::Mass).value_or(s.model.weight_n / kG0);
  if (!(s.initial.v > 0)) ini->fail(ini->quantity_key("tas", Dim::Speed), "expected a speed > 0");
  if (!Atmosphere::in_range(s.initial.h))  // the words of `fdmkit atmosphere`
    ini->fail(ini->quantity_key("alt", Dim::Length),
              fmt::format("altitude {} m is outside the standard's range -5 km to 86 km (geometric)", s.initial.h));
  if (!(std::abs(s.initial.gamma) < units::kPi / 2)) ini->fail(ini->quantity_key("gamma", Dim::Angle), "expected |gamma| < 90 deg");
  if (!(s.initial.mass > 0)) ini->fail(ini->quantity_key("mass", Dim::Mass), "expected a mass > 0");
  if (s.initial.mass * kG0 < s.model.zero_fuel_weight_n() * (1 - 1e-12))
    ini->fail(ini->quantity_key("mass", Dim::Mass), "expected a mass at or above the zero-fuel mass " +
                                                        fmt::format("{:.6g} kg", s.model.zero_fuel_weight_n() / kG0));
  ini->reject_unknown();

  auto ctl = root.section("controls");
  if (!ctl) root.fail_missing("controls", "missing: give [controls] thrust_frac and cl (or alpha_deg)");
  PointMassSchedule& sch = s.schedule;
  sch.time_s = channel(*ctl, "time_s");
  sch.thrust_frac = channel(*ctl, "thrust_frac");
  const bool has_cl = ctl->has("cl"), has_alpha = ctl->has("alpha_deg") || ctl->has("alpha_rad");
  if (has_cl == has_alpha) ctl->fail("cl", "give exactly one of cl and alpha_deg");
  if (has_cl) {
    sch.cl = channel(*ctl, "cl");
  } else {
    const std::string key = ctl->has("alpha_deg") ? "alpha_deg" : "alpha_rad";
    const double f = key == "alpha_deg" ? units::kDegToRad : 1.0;
    for (double a : channel(*ctl, key)) sch.alpha_rad.push_back(a * f);
    sch.alpha_zero_lift_rad = ctl->quantity("alpha_zero_lift", Dim::Angle).value_or(0.0);
  }
  if (sch.thrust_frac.empty()) ctl->fail_missing("thrust_frac", "missing: the fraction of the thrust available, 0 to 1");
  if (auto interp = ctl->string("interpolation")) {
    if (*interp == "step") sch.step = true;
    else if (*interp != "linear") ctl->fail("interpolation", "expected \"linear\" or \"step\"");
  }
  const std::size_t n = std::max(sch.time_s.size(), std::size_t{1});
  const std::string lift_key = has_cl ? "cl" : (ctl->has("alpha_deg") ? "alpha_deg" : "alpha_rad");
  const std::size_t lift_n = has_cl ? sch.cl.size() : sch.alpha_rad.size();
  if (sch.time_s.empty()) {
    if (sch.thrust_frac.size() != 1) ctl->fail("thrust_frac", "an array needs time_s");
    if (lift_n != 1) ctl->fail(lift_key, "an array needs time_s");
    sch.time_s = {0.0};
  } else {
    for (std::size_t i = 1; i < sch.time_s.size(); ++i)
      if (!(sch.time_s[i] > sch.time_s[i - 1])) ctl->fail("time_s", "expected strictly increasing times");
    if (sch.thrust_frac.size() != n && sch.thrust_frac.size() != 1)
      ctl->fail("thrust_frac", fmt::format("expected one value or {} (as many as time_s)", n));
    if (lift_n != n && lift_n != 1) ctl->fail(lift_key, fmt::format("expected one value or {} (as many as time_s)", n));
  }
  auto widen = [&](std::vector<double>& v) { if (v.size() == 1) v.assign(sch.time_s.size(), v[0]); };
  widen(sch.thrust_frac);
  widen(has_cl ? sch.cl : sch.alpha_rad);
  for (double f : sch.thrust_frac)
    if (!(f >= 0 && f <= 1)) ctl->fail("thrust_frac", "expected values in [0, 1]");
  if (sch.thrust_frac != std::vector<double>(sch.thrust_frac.size(), 0.0) && !s.model.has_engine())
    ctl->fail("thrust_frac", "the model has no engine: expected 0");
  for (double c : sch.cl)
    if (!std::isfinite(c)) ctl->fail("cl", "expected finite values");
  for (double a : sch.alpha_rad)
    if (!(std::abs(a) < units::kPi / 2)) ctl->fail(lift_key, "expected |alpha| < 90 deg");
  ctl->reject_unknown();

  auto sim = root.section("simulation");
  if (!sim) root.fail_missing("simulation", "missing: give [simulation] duration_s and dt_s");
  s.duration_s = sim->require_quantity("duration", Dim::Time);
  s.dt_s = sim->require_quantity("dt", Dim::Time);
  if (!(s.duration_s > 0)) sim->fail(sim->quantity_key("duration", Dim::Time), "expected a duration > 0");
  if (!(s.dt_s > 0 && s.dt_s <= s.duration_s)) sim->fail(sim->quantity_key("dt", Dim::Time), "expected 0 < dt <= duration");
  if (s.duration_s / s.dt_s > 1e8) sim->fail(sim->quantity_key("dt", Dim::Time), "expected at most 1e8 steps");
  if (auto r = sim->number("record_every")) {
    if (!(*r >= 1 && *r == std::floor(*r))) sim->fail("record_every", "expected an integer >= 1");
    s.record_every = static_cast<int>(*r);
  }
  s.stop_at_alt_m = sim->quantity("stop_at_alt", Dim::Length);
  sim->reject_unknown();

  if (auto out = root.section("output")) {
    s.csv = out->string("csv").value_or("");
    out->reject_unknown();
  }
  root.reject_unknown();
  return s;
}

}  // namespace fdmkit::performance
