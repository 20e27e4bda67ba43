// Point-mass scenarios: the control schedule and the run with its records (the TOML loader is
// io/point_mass_scenario_toml.cpp).
#include "fdmkit/analysis/performance/point_mass_scenario.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "fdmkit/math/units.hpp"

namespace fdmkit::performance {
namespace {

constexpr double kG0 = units::kStandardGravity;

// Value of one channel at t: linear between the points or held, constant outside.
double sample(const std::vector<double>& t, const std::vector<double>& v, double x, bool step) {
  if (v.size() == 1 || x <= t.front()) return v.front();
  if (x >= t.back()) return v.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin()) - 1;
  if (step) return v[i];
  const double w = (x - t[i]) / (t[i + 1] - t[i]);
  return v[i] + w * (v[i + 1] - v[i]);
}

}  // namespace

double PointMassSchedule::thrust_frac_at(double t) const { return sample(time_s, thrust_frac, t, step); }

double PointMassSchedule::cl_at(const PerformanceModel& m, double t) const {
  if (!cl.empty()) return sample(time_s, cl, t, step);
  return cl_from_alpha(m, sample(time_s, alpha_rad, t, step), alpha_zero_lift_rad);
}

PointMassControls PointMassSchedule::at(const PerformanceModel& m, const Atmosphere& atm, double t,
                                        const PointMassState& x) const {
  const double rho = atm.at_geometric(x.h).density;
  const double frac = thrust_frac_at(t);
  return {frac == 0 ? 0.0 : frac * m.thrust_available_n(x.v, x.h, rho), cl_at(m, t)};
}

PointMassScenarioRun run_point_mass_scenario(const PointMassScenario& s) {
  const Atmosphere atm(s.temperature_offset_k);
  const PerformanceModel& m = s.model;
  const PointMassSchedule& sch = s.schedule;
  const PointMassControlLaw law = [&](double t, const PointMassState& x) { return sch.at(m, atm, t, x); };
  const PointMassRun run = simulate_point_mass(m, atm, s.initial, law, s.dt_s, s.duration_s,
                                               s.stop_at_alt_m.value_or(-1e9), s.record_every);
  PointMassScenarioRun r;
  r.reached_stop_altitude = run.reached_ground;
  for (const PointMassSample& sample_at : run.samples) {
    // Outputs at the recorded state: the controls there (the run holds each step's controls
    // from its start), with no thrust once a fuel-burning engine has run dry.
    PointMassSample p = sample_at;
    p.u = sch.at(m, atm, p.t_s, p.x);
    if (m.has_fuel_consumption() && !(p.x.mass * kG0 > m.zero_fuel_weight_n())) p.u.thrust_n = 0;
    const AtmosphereSample a = atm.at_geometric(p.x.h);
    const double q = 0.5 * a.density * p.x.v * p.x.v, qs = q * m.wing_area_m2;
    const double cd = m.drag_coefficient(p.u.cl, p.x.v, p.x.h);
    const double w = p.x.mass * kG0;
    PointMassRecord rec{};
    rec.time_s = p.t_s;
    rec.tas_mps = p.x.v;
    rec.gamma_rad = p.x.gamma;
    rec.x_m = p.x.x;
    rec.alt_m = p.x.h;
    rec.mass_kg = p.x.mass;
    rec.thrust_frac = sch.thrust_frac_at(p.t_s);
    rec.thrust_n = p.u.thrust_n;
    rec.cl = p.u.cl;
    rec.cd = cd;
    rec.lift_n = qs * p.u.cl;
    rec.drag_n = qs * cd;
    rec.rate_of_climb_mps = p.x.v * std::sin(p.x.gamma);
    rec.load_factor = rec.lift_n / w;
    rec.mach = p.x.v / a.sound_speed;
    rec.eas_mps = p.x.v * std::sqrt(a.density / kSeaLevelDensity);
    if (p.u.cl > m.max_lift_coefficient(p.x.v, p.x.h) * (1 + 1e-12)) r.stalled = true;
    r.records.push_back(rec);
  }
  r.ended_early = !run.reached_ground && !r.records.empty() &&
                  r.records.back().time_s < s.duration_s - 0.5 * s.dt_s;
  return r;
}

void write_point_mass_csv(const PointMassScenarioRun& run, std::ostream& out) {
  out << "time_s,tas_mps,gamma_deg,x_m,alt_m,mass_kg,thrust_frac,thrust_n,cl,cd,lift_n,drag_n,"
         "rate_of_climb_mps,load_factor,mach,eas_mps\n";
  for (const PointMassRecord& r : run.records)
    out << fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n",
                       r.time_s, r.tas_mps, units::to_deg(r.gamma_rad), r.x_m, r.alt_m, r.mass_kg, r.thrust_frac,
                       r.thrust_n, r.cl, r.cd, r.lift_n, r.drag_n, r.rate_of_climb_mps, r.load_factor, r.mach,
                       r.eas_mps);
}

}  // namespace fdmkit::performance
