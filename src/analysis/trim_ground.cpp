// Trim at rest on the ground: the height of the CG above the ground plane (the strut compressions),
// the pitch and the roll at which the gear carries the aircraft, with the controls as given
// (brakes, throttle, steering). The tyre friction is regularised (gear_wrench.cpp), so a thrust
// on the brakes has no equilibrium at exactly zero speed but a steady creep at
// v = v_eps atanh(F / sum mu N): that creep speed along body x is the fourth unknown, and the
// solution is then a true steady state of derivatives() (all six accelerations zero).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "bounded_lm.hpp"
#include "fdmkit/analysis/local_state.hpp"
#include "fdmkit/dynamics/substates.hpp"
#include "fdmkit/math/units.hpp"
#include "trim_problem.hpp"

namespace fdmkit::detail {
namespace {

constexpr const char* kNames[] = {"u_dot_mps2", "v_dot_mps2", "w_dot_mps2", "p_dot_radps2", "q_dot_radps2",
                                  "r_dot_radps2"};
enum Unknown { kHeight, kTheta, kPhi, kCreep, kUnknowns };

struct GroundProblem {
  const AircraftModel& model;
  Environment env;
  Controls u;
  double ground = 0.0, psi = 0.0;

  State assemble(const Eigen::VectorXd& z) const {
    LocalVector xl = LocalVector::Zero();
    xl[int(LocalIndex::U)] = z[kCreep];
    xl[int(LocalIndex::Theta)] = z[kTheta];
    xl[int(LocalIndex::Phi)] = z[kPhi];
    xl[int(LocalIndex::Psi)] = psi;
    xl[int(LocalIndex::Alt)] = ground + z[kHeight];
    State x = state_from_local(env.earth, xl);
    initialize_substates(model, x);
    settle_substates(model, env, 0.0, u, x);
    return x;
  }
  void residuals(const Eigen::VectorXd& z, Eigen::VectorXd& r, Evaluation* out = nullptr) const {
    const State x = assemble(z);
    Workspace ws;
    Evaluation ev;
    evaluate(model, env, x, u, 0.0, ws, ev);
    const Mat3 R_BI = ev.R_IB.transpose();
    const Vec3 v_B = R_BI * x.v_IB_I();
    r.resize(6);
    r.segment<3>(0) = R_BI * ev.a_IB_I - x.w_IB_B().cross(v_B);
    r.segment<3>(3) = ev.w_dot_B;
    if (out) *out = ev;
  }
};

}  // namespace

TrimResult solve_ground_trim(const AircraftModel& model, const Environment& scenario_env, const TrimRequest& req,
                             const TrimOptions& opt) {
  TrimResult res;
  res.request = req;
  const bool gear_down = req.controls[Control::Gear] >= 1.0 - 1e-9;
  std::vector<const GearContact*> active;
  for (const auto& g : model.gear)
    if (!g.retractable || gear_down) active.push_back(&g);
  if (model.gear.empty()) {
    res.failure = TrimFailure::NotSupported;
    res.reason = "kind on_ground needs landing gear: the aircraft has no [[gear]] contact points";
    return res;
  }
  if (active.empty()) {
    res.failure = TrimFailure::NotSupported;
    res.reason = fmt::format("kind on_ground: no landing gear is down (gear_frac = {:.3f}; retractable gear "
                             "touches the ground only at gear_frac = 1)",
                             req.controls[Control::Gear]);
    return res;
  }
  const double ground = scenario_env.ground_alt_msl;
  GroundProblem P{model, analysis_environment(scenario_env, Geodetic{req.lat_rad, req.lon_rad, ground}),
                  req.controls, ground, req.heading_rad.value_or(0.0)};
  P.env.ground_alt_msl = ground;
  res.env = P.env;

  // Start level with every active contact point pressed in by at least the static deflection.
  double stiffness = 0.0, lowest = 1e300;
  for (const GearContact* g : active) {
    stiffness += g->spring;
    lowest = std::min(lowest, g->position_B.z() - model.mass.cg_B.z());
  }
  const Vec3 x0_r = P.env.earth.position_I(Geodetic{req.lat_rad, req.lon_rad, P.ground}, 0.0);
  const double g0 = P.env.earth.gravitation_I(x0_r, 0.0, Geodetic{req.lat_rad, req.lon_rad, P.ground}).norm();
  const double weight = model.mass.mass * g0;
  Eigen::VectorXd z0 = Eigen::VectorXd::Zero(kUnknowns);
  z0[kHeight] = lowest - weight / stiffness;
  Eigen::VectorXd lo(kUnknowns), hi(kUnknowns);
  lo << lowest - 100.0 * weight / stiffness - 1.0, -units::kPi / 2.0 + 0.01, -units::kPi / 2.0 + 0.01, -2.0;
  hi << lowest + 1.0, units::kPi / 2.0 - 0.01, units::kPi / 2.0 - 0.01, 2.0;

  LmOptions lm;
  lm.max_iterations = opt.max_iterations;
  lm.tolerance = opt.tolerance;
  const auto f = [&](const Eigen::VectorXd& z, Eigen::VectorXd& r) { P.residuals(z, r); };
  const LmResult sol = bounded_levenberg_marquardt(f, z0, lo, hi, 6, lm);

  // The result.
  const Eigen::VectorXd& z = sol.z;
  Eigen::VectorXd r;
  Evaluation ev;
  P.residuals(z, r, &ev);
  const State x = P.assemble(z);
  res.state = x;
  res.controls = req.controls;
  res.iterations = sol.iterations;
  for (int i = 0; i < 6; ++i) res.residuals.push_back({kNames[i], r[i]});
  res.height_agl_m = z[kHeight];
  res.creep_speed_mps = z[kCreep];
  res.theta_rad = z[kTheta];
  res.phi_rad = z[kPhi];
  res.psi_rad = P.psi;
  res.alpha_rad = ev.air.alpha;
  res.beta_rad = ev.air.beta;
  res.tas_mps = ev.air.tas;
  res.mach = ev.air.mach;
  res.qbar_pa = ev.air.qbar;
  res.density_kgpm3 = ev.atmosphere.density;
  res.cas_mps = cas_from_tas(ev.air.tas, ev.atmosphere);
  res.eas_mps = eas_from_tas(ev.air.tas, ev.atmosphere);
  res.throttle_frac = req.controls[Control::Throttle];
  res.elevator_rad = req.controls[Control::Elevator];
  res.aileron_rad = req.controls[Control::Aileron];
  res.rudder_rad = req.controls[Control::Rudder];
  res.thrust_n = ev.f_thrust_B.norm();
  res.nz = -(ev.f_aero_B + ev.f_thrust_B).z() / weight;
  for (std::size_t i = 0; i < model.gear.size(); ++i)
    res.gear.push_back({model.gear[i].name, ev.gear.normal[i], ev.gear.compression[i]});
  res.initial.position = Geodetic{req.lat_rad, req.lon_rad, P.ground + z[kHeight]};
  res.initial.attitude_N = {z[kPhi], z[kTheta], P.psi};
  res.initial.v_EB_N = x.v_IB_I();
  res.initial.w_B = Vec3::Zero();
  res.initial.rates_frame = RatesFrame::Ned;
  if (sol.converged) {
    res.converged = true;
    return res;
  }
  // Why not: a thrust the tyres cannot hold, a contact point carrying nothing, or an equation.
  double grip = 0.0;
  for (std::size_t i = 0; i < model.gear.size(); ++i) {
    const GearContact& g = model.gear[i];
    const double b = brake_fraction(g, req.controls);
    grip += (g.rolling_friction + b * (g.brake_friction - g.rolling_friction)) * ev.gear.normal[i];
  }
  const double push = std::abs((ev.f_thrust_B + ev.f_aero_B).x());
  if (push >= grip) {
    res.failure = TrimFailure::ThrustExcessive;
    res.reason = fmt::format("the brakes cannot hold the aircraft: the horizontal force {:.1f} N (thrust {:.1f} N) "
                             "exceeds the tyres' longitudinal friction {:.1f} N",
                             push, res.thrust_n, grip);
    return res;
  }
  int worst = 0;
  for (int i = 1; i < 6; ++i)
    if (std::abs(r[i]) > std::abs(r[worst])) worst = i;
  res.failure = TrimFailure::NotZeroed;
  res.reason = fmt::format("equation {} could not be zeroed: residual {:.3g} ({} of {} contact points on the ground)",
                           kNames[worst], r[worst], ev.gear.on_ground, active.size());
  return res;
}

}  // namespace fdmkit::detail
