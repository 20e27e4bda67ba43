#include "fdmkit/analysis/stability_report.hpp"

#include <fmt/format.h>

#include <cmath>

#include "fdmkit/analysis/trim.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/math/units.hpp"

namespace fdmkit {

StabilityRun run_stability(const AircraftModel& m, double tas_mps, double alt_m, const StabilityOptions& opt) {
  Environment env;
  env.earth.shape = EarthShape::Flat;
  env.earth.rotating = false;
  env.earth.gravity = GravityModel::Constant;
  const AtmosphereSample atm = env.atmosphere.at_geometric(alt_m);
  StabilityRun run;
  run.alt_m = alt_m;
  run.tas_mps = tas_mps;
  run.speed_note = "given";
  if (std::isnan(tas_mps)) {
    double cl = 0.4;
    const StallEstimate st = estimate_cl_max(m, 30.0, alt_m, atm, Controls{});
    if (st.found && 0.6 * st.cl_max < cl) cl = 0.6 * st.cl_max;
    run.tas_mps = std::sqrt(2.0 * m.mass.mass * env.earth.constant_gravity / (atm.density * m.reference.area * cl));
    run.speed_note = fmt::format("level flight at CL {:.3f} (no --tas-mps given)", cl);
  }
  if (!(run.tas_mps > 0.0)) throw ModelError("", 0, "tas_mps", "expected an airspeed > 0");
  run.report = static_stability(m, env, run.tas_mps, alt_m, opt);
  return run;
}

nlohmann::json stability_json(const AircraftModel& m, const StabilityRun& run, const std::string& aircraft_file) {
  using nlohmann::json;
  const StabilityReport& r = run.report;
  json lines = json::array();
  for (const auto& l : r.lines) {
    json pts = json::array();
    for (const auto& p : l.points)
      pts.push_back({{"cl", p.cl}, {"tas_mps", p.tas_mps}, {"elevator_deg", units::to_deg(p.elevator_rad)},
                     {"alpha_deg", units::to_deg(p.alpha_rad)}});
    lines.push_back({{"cg_x_m", l.cg_x_m}, {"cg_shift_aft_frac_chord", l.cg_shift_chord},
                     {"slope_deg_per_cl", units::to_deg(l.slope_rad_per_cl)},
                     {"intercept_deg", units::to_deg(l.intercept_rad)}, {"points", pts}});
  }
  const auto& d = r.derivatives;
  return {{"command", "stability"}, {"aircraft_file", aircraft_file}, {"aircraft", m.name},
          {"tas_mps", run.tas_mps}, {"alt_m", run.alt_m}, {"speed", run.speed_note}, {"chord_m", m.reference.chord},
          {"cg_x_m", m.mass.cg_B.x()}, {"cl_reference", r.cl_reference},
          {"trim_alpha_deg", units::to_deg(r.trim_alpha_rad)},
          {"static", {{"cl_alpha_per_rad", d.cl_alpha}, {"cm_alpha_per_rad", d.cm_alpha}, {"cn_alpha_per_rad", d.cn_alpha},
                      {"valid", d.valid}, {"static_margin_frac_chord", d.static_margin},
                      {"neutral_point_x_m", d.neutral_point_x_m}}},
          {"flight_test", {{"valid", r.flight_test_valid}, {"neutral_point_x_m", r.neutral_point_x_m},
                           {"static_margin_frac_chord", r.static_margin}, {"lines", lines}}}};
}

}  // namespace fdmkit
