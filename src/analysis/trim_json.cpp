// A trim result as JSON, with unit-suffixed keys: `fdmkit trim --json`, the run's sidecar and the
// Python bindings all write this one form.
#include "fdmkit/analysis/trim_json.hpp"

#include "fdmkit/math/units.hpp"

namespace fdmkit {

std::string airspeed_kind_name(AirspeedKind k) {
  switch (k) {
    case AirspeedKind::Tas: return "tas_mps";
    case AirspeedKind::Cas: return "cas_mps";
    case AirspeedKind::Eas: return "eas_mps";
    case AirspeedKind::Mach: return "mach";
  }
  return "?";
}

nlohmann::json trim_to_json(const TrimResult& t) {
  using units::to_deg;
  nlohmann::json j;
  j["converged"] = t.converged;
  if (!t.converged) j["reason"] = t.reason;
  const TrimRequest& r = t.request;
  nlohmann::json req = {{"kind", std::string(trim_kind_name(r.kind))}, {airspeed_kind_name(r.airspeed_kind), r.airspeed}};
  if (r.alt_msl_m) req["alt_msl_m"] = *r.alt_msl_m;
  if (r.heading_rad) req["heading_deg"] = to_deg(*r.heading_rad);
  if (r.flight_path_rad) req["flight_path_deg"] = to_deg(*r.flight_path_rad);
  if (r.climb_rate_mps) req["climb_rate_mps"] = *r.climb_rate_mps;
  if (r.bank_rad) req["bank_deg"] = to_deg(*r.bank_rad);
  if (r.turn_rate_radps) req["turn_rate_degps"] = to_deg(*r.turn_rate_radps);
  if (r.kind == TrimKind::Pullup) req["load_factor"] = r.load_factor;
  if (r.kind == TrimKind::SteadySideslip) req["beta_deg"] = to_deg(r.beta_rad);
  j["request"] = req;
  j["air"] = {{"tas_mps", t.tas_mps}, {"cas_mps", t.cas_mps}, {"eas_mps", t.eas_mps}, {"mach", t.mach},
              {"qbar_pa", t.qbar_pa}, {"density_kgpm3", t.density_kgpm3}, {"alt_msl_m", t.initial.position.alt}};
  j["attitude"] = {{"alpha_deg", to_deg(t.alpha_rad)}, {"beta_deg", to_deg(t.beta_rad)},
                   {"theta_deg", to_deg(t.theta_rad)}, {"phi_deg", to_deg(t.phi_rad)},
                   {"psi_deg", to_deg(t.psi_rad)}, {"gamma_deg", to_deg(t.gamma_rad)},
                   {"turn_rate_degps", to_deg(t.turn_rate_radps)}, {"p_radps", t.p_radps},
                   {"q_radps", t.q_radps}, {"r_radps", t.r_radps}};
  j["controls"] = {{"throttle_frac", t.throttle_frac}, {"elevator_deg", to_deg(t.elevator_rad)},
                   {"aileron_deg", to_deg(t.aileron_rad)}, {"rudder_deg", to_deg(t.rudder_rad)},
                   {"elevator_rad", t.elevator_rad}, {"aileron_rad", t.aileron_rad}, {"rudder_rad", t.rudder_rad}};
  j["thrust_n"] = t.thrust_n;
  j["nz"] = t.nz;
  j["cl"] = t.cl;
  j["cd"] = t.cd;
  if (t.stall_speed_tas_mps) j["stall_speed_tas_mps"] = *t.stall_speed_tas_mps;
  nlohmann::json res = nlohmann::json::object();
  for (const auto& r2 : t.residuals) res[r2.name] = r2.value;
  j["residuals"] = res;
  j["iterations"] = t.iterations;
  j["at_limits"] = t.at_limits;
  const auto& ic = t.initial;
  j["initial"] = {{"alt_msl_m", ic.position.alt},
                  {"phi_deg", to_deg(ic.attitude_N.phi)}, {"theta_deg", to_deg(ic.attitude_N.theta)},
                  {"psi_deg", to_deg(ic.attitude_N.psi)},
                  {"v_ned_mps", {ic.v_EB_N.x(), ic.v_EB_N.y(), ic.v_EB_N.z()}},
                  {"body_rates_wrt_ned_radps", {ic.w_B.x(), ic.w_B.y(), ic.w_B.z()}}};
  return j;
}

}  // namespace fdmkit
