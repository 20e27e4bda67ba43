// Trim: set-up of the unknowns and equations per kind, the bounded solve, and the result.
// The failure diagnosis (stall, thrust, saturation, equations) is in trim_diagnosis.cpp.
#include "fdmkit/analysis/trim.hpp"

#include <algorithm>
#include <cmath>

#include "fdmkit/dynamics/actuators.hpp"
#include "fdmkit/analysis/local_state.hpp"
#include "fdmkit/dynamics/substates.hpp"
#include "fdmkit/math/units.hpp"
#include "fdmkit/sim/simulation.hpp"
#include "trim_problem.hpp"

namespace fdmkit {
namespace detail {
namespace {

constexpr double kHalfPi = units::kPi / 2.0;

const char* kResidualNames[] = {"u_dot_mps2", "v_dot_mps2", "w_dot_mps2", "p_dot_radps2",
                                "q_dot_radps2", "r_dot_radps2", "climb_rate_mps"};

bool is_fixed(const TrimRequest& req, Control c) {
  return std::find(req.fixed.begin(), req.fixed.end(), c) != req.fixed.end();
}

}  // namespace

const char* trim_var_name(TrimVar v) {
  switch (v) {
    case TrimVar::Alpha: return "alpha_rad";
    case TrimVar::Theta: return "theta_rad";
    case TrimVar::Phi: return "phi_rad";
    case TrimVar::TurnRate: return "turn_rate_radps";
    case TrimVar::Throttle: return "throttle_frac";
    case TrimVar::Elevator: return "elevator_rad";
    case TrimVar::Aileron: return "aileron_rad";
    case TrimVar::Rudder: return "rudder_rad";
  }
  return "?";
}

std::optional<Control> trim_var_control(TrimVar v) {
  switch (v) {
    case TrimVar::Throttle: return Control::Throttle;
    case TrimVar::Elevator: return Control::Elevator;
    case TrimVar::Aileron: return Control::Aileron;
    case TrimVar::Rudder: return Control::Rudder;
    default: return std::nullopt;
  }
}

TrimProblem::TrimProblem(const AircraftModel& m, const Environment& scenario_env, const TrimRequest& r)
    : model(m), req(r) {
  alt = r.alt_msl_m.value_or(0.0);
  psi = r.heading_rad.value_or(0.0);
  beta = r.kind == TrimKind::SteadySideslip ? r.beta_rad : 0.0;
  env = analysis_environment(scenario_env, Geodetic{r.lat_rad, r.lon_rad, alt});
  earth_env = scenario_env;
  round_earth = scenario_env.earth.shape != EarthShape::Flat;
  atm = env.atmosphere.at_geometric(alt);
  V = true_airspeed(r.airspeed_kind, r.airspeed, atm);
  const State x0 = state_from_local(env.earth, [&] {
    LocalVector xl = LocalVector::Zero();
    xl[static_cast<int>(LocalIndex::Alt)] = alt;
    return xl;
  }());
  const Geodetic g0 = env.earth.geodetic(x0.r_I(), 0.0);
  gravity = env.earth.gravitation_I(x0.r_I(), 0.0, g0).norm();

  auto bad = [](const std::string& key, const std::string& what) { throw ModelError("", 0, key, what); };
  if (!std::isfinite(r.airspeed) || !(V > 0.0)) bad("trim.airspeed", "expected an airspeed > 0");
  if (!std::isfinite(alt)) bad("trim.alt_msl_m", "expected a finite altitude");

  // Flight path.
  const bool has_gamma = r.flight_path_rad.has_value(), has_rate = r.climb_rate_mps.has_value();
  if (r.kind == TrimKind::Climb) {
    if (has_gamma == has_rate) bad("trim.flight_path_deg", "a climb needs exactly one of flight_path_deg or climb_rate_mps");
    if (has_rate && !(std::abs(*r.climb_rate_mps) < V)) bad("trim.climb_rate_mps", "expected |climb rate| < airspeed");
    gamma = has_gamma ? *r.flight_path_rad : std::asin(*r.climb_rate_mps / V);
    if (!(std::abs(gamma) < kHalfPi)) bad("trim.flight_path_deg", "expected |flight path| < 90 deg");
  } else if (has_gamma || has_rate) {
    bad("trim.flight_path_deg", "a flight path or climb rate is only for kind = \"climb\"");
  }
  // Turn.
  const bool has_bank = r.bank_rad.has_value(), has_turn = r.turn_rate_radps.has_value();
  if (r.kind == TrimKind::LevelTurn) {
    if (has_bank == has_turn) bad("trim.bank_deg", "a level turn needs exactly one of bank_deg or turn_rate_degps");
    if (has_bank && !(std::abs(*r.bank_rad) < units::deg(89.0)))
      bad("trim.bank_deg", "expected |bank| < 89 deg");
  } else if (has_bank || has_turn) {
    bad("trim.bank_deg", "a bank angle or turn rate is only for kind = \"level_turn\"");
  }
  if (r.kind == TrimKind::Pullup) {
    if (!std::isfinite(r.load_factor)) bad("trim.load_factor", "expected a finite load factor");
    pitch_rate = (r.load_factor - 1.0) * gravity / V;
  }
  if (r.kind == TrimKind::SteadySideslip && !(std::abs(beta) < kHalfPi)) bad("trim.beta_deg", "expected |beta| < 90 deg");

  // Unknowns and fixed values.
  values.fill(0.0);
  values[int(TrimVar::Phi)] = has_bank ? *r.bank_rad : 0.0;
  values[int(TrimVar::TurnRate)] = has_turn ? *r.turn_rate_radps : 0.0;
  for (TrimVar v : {TrimVar::Throttle, TrimVar::Elevator, TrimVar::Aileron, TrimVar::Rudder})
    values[int(v)] = r.controls[*trim_var_control(v)];
  gamma_constrained = !is_fixed(r, Control::Throttle);
  unknowns = {TrimVar::Alpha, TrimVar::Theta};
  if (r.longitudinal_only) {
    if (r.kind != TrimKind::StraightLevel && r.kind != TrimKind::Climb && r.kind != TrimKind::Pullup)
      bad("trim.axes", "a longitudinal-only trim is for straight_level, climb or pullup");
    for (TrimVar v : {TrimVar::Throttle, TrimVar::Elevator})
      if (!is_fixed(r, *trim_var_control(v))) unknowns.push_back(v);
    equations = {0, 2, 4};
  } else {
    unknowns.push_back(r.kind == TrimKind::LevelTurn && has_bank ? TrimVar::TurnRate : TrimVar::Phi);
    for (TrimVar v : {TrimVar::Throttle, TrimVar::Elevator, TrimVar::Aileron, TrimVar::Rudder})
      if (!is_fixed(r, *trim_var_control(v))) unknowns.push_back(v);
    equations = {0, 1, 2, 3, 4, 5};
  }
  if (gamma_constrained) equations.push_back(6);
}

int TrimProblem::residual_count() const { return static_cast<int>(equations.size()); }

const char* TrimProblem::residual_name(int i) const { return kResidualNames[equations[i]]; }

void TrimProblem::assemble(const VarArray& v, State& x, Controls& u, Vec3& v_AB_B) const {
  const double a = v[int(TrimVar::Alpha)], th = v[int(TrimVar::Theta)], ph = v[int(TrimVar::Phi)];
  const double w_turn = v[int(TrimVar::TurnRate)];
  v_AB_B = V * Vec3(std::cos(a) * std::cos(beta), std::sin(beta), std::sin(a) * std::cos(beta));
  const Mat3 R_NB = quat_from_euler({ph, th, psi}).toRotationMatrix();
  const Vec3 wind_N = env.wind.at(0.0, alt);
  LocalVector xl = LocalVector::Zero();
  xl.segment<3>(0) = v_AB_B + R_NB.transpose() * wind_N;
  // Body rates of constant Euler angles turning at psi-dot = w_turn and pitching at theta-dot.
  const double sp = std::sin(ph), cp = std::cos(ph), st = std::sin(th), ct = std::cos(th);
  xl[int(LocalIndex::P)] = -w_turn * st;
  xl[int(LocalIndex::Q)] = pitch_rate * cp + w_turn * sp * ct;
  xl[int(LocalIndex::R)] = -pitch_rate * sp + w_turn * cp * ct;
  xl[int(LocalIndex::Phi)] = ph;
  xl[int(LocalIndex::Theta)] = th;
  xl[int(LocalIndex::Psi)] = psi;
  xl[int(LocalIndex::Alt)] = alt;
  x = state_from_local(env.earth, xl);
  u = req.controls;
  for (TrimVar c : {TrimVar::Throttle, TrimVar::Elevator, TrimVar::Aileron, TrimVar::Rudder})
    u[*trim_var_control(c)] = v[int(c)];
  // Actuators at their commands, engines spooled to the throttle: a trim is a steady state.
  initialize_substates(model, x);
  settle_substates(model, env, 0.0, u, x);
}

State TrimProblem::on_round_earth(const State& x) const {
  const LocalVector xl = local_from_state(env.earth, x, 0.0);
  InitialCondition ic;
  ic.position = Geodetic{req.lat_rad, req.lon_rad, alt};
  ic.attitude_N = {xl[int(LocalIndex::Phi)], xl[int(LocalIndex::Theta)], xl[int(LocalIndex::Psi)]};
  ic.v_EB_N = x.v_IB_I();  // a flat Earth's inertial frame is the local NED
  ic.w_B = x.w_IB_B();
  ic.rates_frame = RatesFrame::Ned;
  State xr = initial_state(earth_env.earth, ic);
  // Engine, law and other sub-states, and the discrete values, as the flat-Earth state has them.
  xr.x.resize(x.x.size());
  for (std::size_t i = State::kRigid; i < x.x.size(); ++i) xr.x[i] = x.x[i];
  xr.d = x.d;
  return xr;
}

void TrimProblem::residuals(const VarArray& v, Eigen::VectorXd& r, Evaluation* out) const {
  State x;
  Controls u;
  Vec3 v_AB_B;
  assemble(v, x, u, v_AB_B);
  Workspace ws;
  Evaluation ev;
  const Vec3 w_NB_B = x.w_IB_B();  // flat: the inertial frame is N
  const Vec3 v_EB_N = x.v_IB_I();
  const double hdot = -v_EB_N.z();
  const double dh = 1.0;
  const Vec3 wind_dot_N = (env.wind.at(0.0, alt + dh) - env.wind.at(0.0, alt - dh)) / (2.0 * dh) * hdot;
  Vec3 vdot, wdot;
  if (!round_earth) {
    evaluate(model, env, x, u, 0.0, ws, ev);
    // Accelerations of the velocity relative to the air mass (equal to the Earth-relative ones
    // in still air): d/dt v_AB_B = R_BI (a_IB_I - wind_dot_I) - w_IB_B x v_AB_B.
    vdot = ev.R_IB.transpose() * (ev.a_IB_I - wind_dot_N) - w_NB_B.cross(v_AB_B);
    wdot = ev.w_dot_B;
  } else {
    // Steady on a round, rotating Earth: velocity constant in the local NED frame that travels
    // with the aircraft and body rates constant relative to it. The NED-frame acceleration is a
    // central difference of the NED velocity along the state derivative (the NED frame's own
    // turn, Coriolis and centripetal terms come in without being written out).
    const State xr = on_round_earth(x);
    StateDerivative xd;
    derivatives(model, earth_env, xr, u, 0.0, ws, xd);
    constexpr double h = 1e-3;  // s
    State xp = xr, xm = xr;
    for (int i = 0; i < State::kRigid; ++i) {
      xp.x[i] += h * xd.x[i];
      xm.x[i] -= h * xd.x[i];
    }
    xp.normalize_attitude();
    xm.normalize_attitude();
    Evaluation ep, em;
    evaluate(model, earth_env, xp, u, h, ws, ep);
    evaluate(model, earth_env, xm, u, -h, ws, em);
    evaluate(model, earth_env, xr, u, 0.0, ws, ev);
    const Vec3 a_EB_N = (ep.v_EB_N - em.v_EB_N) / (2.0 * h);
    const Mat3 R_BN = (ev.R_IN.transpose() * ev.R_IB).transpose();
    vdot = R_BN * (a_EB_N - wind_dot_N) - w_NB_B.cross(v_AB_B);
    // d/dt (w_NB_B) seen in B = w_dot_IB_B + w_NB_B x w_IN_B (the NED frame's rate held).
    const Vec3 w_IN_B = xr.w_IB_B() - w_NB_B;
    wdot = ev.w_dot_B + w_NB_B.cross(w_IN_B);
  }
  const double climb_air = -(quat_from_euler({v[int(TrimVar::Phi)], v[int(TrimVar::Theta)], psi})
                                 .toRotationMatrix() * v_AB_B).z();
  const double all[7] = {vdot.x(), vdot.y(), vdot.z(), wdot.x(), wdot.y(), wdot.z(), climb_air - V * std::sin(gamma)};
  r.resize(residual_count());
  for (int i = 0; i < r.size(); ++i) r[i] = all[equations[i]];
  if (out) *out = ev;
}

Eigen::VectorXd TrimProblem::pack(const VarArray& v) const {
  Eigen::VectorXd z(unknowns.size());
  for (std::size_t i = 0; i < unknowns.size(); ++i) z[i] = v[int(unknowns[i])];
  return z;
}

TrimProblem::VarArray TrimProblem::unpack(const Eigen::VectorXd& z) const {
  VarArray v = values;
  for (std::size_t i = 0; i < unknowns.size(); ++i) v[int(unknowns[i])] = z[i];
  return v;
}

void TrimProblem::bounds(bool relaxed, double alpha_max, Eigen::VectorXd& lo, Eigen::VectorXd& hi) const {
  const std::size_t n = unknowns.size();
  lo.resize(n);
  hi.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const TrimVar v = unknowns[i];
    double l = 0, h = 0;
    switch (v) {
      case TrimVar::Alpha: l = -0.5; h = alpha_max; break;
      case TrimVar::Theta:
      case TrimVar::Phi: l = -kHalfPi + 0.01; h = kHalfPi - 0.01; break;
      case TrimVar::TurnRate: l = -10.0; h = 10.0; break;
      default: {
        const int c = static_cast<int>(*trim_var_control(v));
        l = model.limits.lo[c];
        h = model.limits.hi[c];
        const bool lever = v == TrimVar::Throttle;
        if (relaxed) {
          const double span = lever ? std::max(h - l, 1.0) : 0.0;
          l = lever ? l - 20.0 * span : -units::kPi;
          h = lever ? h + 20.0 * span : units::kPi;
        } else if (!lever) {
          l = std::max(l, -kHalfPi);
          h = std::min(h, kHalfPi);
        }
      }
    }
    lo[i] = l;
    hi[i] = h;
  }
}

double TrimProblem::required_load_factor(double speed) const {
  switch (req.kind) {
    case TrimKind::Climb: return std::cos(gamma);
    case TrimKind::LevelTurn:
      if (req.bank_rad) return 1.0 / std::cos(*req.bank_rad);
      return std::hypot(1.0, *req.turn_rate_radps * speed / gravity);
    case TrimKind::Pullup: return req.load_factor;
    default: return 1.0;
  }
}

TrimProblem::VarArray TrimProblem::initial_guess(const StallEstimate& stall) const {
  VarArray v = values;
  const double qS = 0.5 * atm.density * V * V * model.reference.area;
  const double cl_req = required_load_factor(V) * model.mass.mass * gravity / qS;
  // alpha from the CL needed: bisection on the rising branch of the lift curve.
  const double a_hi0 = stall.found ? stall.alpha_rad : 0.8;
  double lo = -0.5, hi = a_hi0;
  auto cl_at = [&](double a) { return lift_coefficient(model, V, alt, atm, a, req.controls); };
  if (cl_at(hi) <= cl_req) {
    lo = hi;
  } else if (cl_at(lo) >= cl_req) {
    hi = lo;
  } else {
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (cl_at(mid) < cl_req ? lo : hi) = mid;
    }
  }
  const double alpha = 0.5 * (lo + hi);
  v[int(TrimVar::Alpha)] = alpha;
  if (req.kind == TrimKind::LevelTurn && req.turn_rate_radps)
    v[int(TrimVar::Phi)] = std::atan(*req.turn_rate_radps * V / gravity);
  if (req.kind == TrimKind::LevelTurn && req.bank_rad) v[int(TrimVar::TurnRate)] = gravity * std::tan(*req.bank_rad) / V;
  v[int(TrimVar::Theta)] = gamma + alpha * std::cos(v[int(TrimVar::Phi)]);
  const auto set_if_free = [&](TrimVar var, double value) {
    if (std::find(unknowns.begin(), unknowns.end(), var) != unknowns.end()) v[int(var)] = value;
  };
  const int th = int(Control::Throttle);
  set_if_free(TrimVar::Throttle, 0.5 * (model.limits.lo[th] + model.limits.hi[th]));
  set_if_free(TrimVar::Elevator, elevator_for_zero_pitching_moment(model, V, alt, atm, alpha, req.controls));
  set_if_free(TrimVar::Aileron, 0.0);
  set_if_free(TrimVar::Rudder, 0.0);
  return v;
}

// ---------------------------------------------------------------- aerodynamics at rates zero

namespace {
void aero_at(const AircraftModel& m, double V, double alt, const AtmosphereSample& atm, double alpha,
             const Controls& u, Evaluation& ev) {
  AirData air;
  air.tas = V;
  air.alpha = alpha;
  air.mach = V / atm.sound_speed;
  air.qbar = 0.5 * atm.density * V * V;
  air.v_AB_B = V * Vec3(std::cos(alpha), 0.0, std::sin(alpha));
  Workspace ws;
  aero_wrench(m, air, alt, atm.density, 0.0, settled_surfaces(m, u), ws, ev);
}
}  // namespace

double lift_coefficient(const AircraftModel& m, double V, double alt, const AtmosphereSample& atm,
                        double alpha, const Controls& u) {
  Evaluation ev;
  aero_at(m, V, alt, atm, alpha, u, ev);
  const double qS = 0.5 * atm.density * V * V * m.reference.area;
  const Vec3& F = ev.f_aero_B;
  return (F.x() * std::sin(alpha) - F.z() * std::cos(alpha)) / qS;
}

double elevator_for_zero_pitching_moment(const AircraftModel& m, double V, double alt,
                                         const AtmosphereSample& atm, double alpha, Controls u) {
  const double lo = std::max(m.limits.lo[int(Control::Elevator)], -kHalfPi);
  const double hi = std::min(m.limits.hi[int(Control::Elevator)], kHalfPi);
  Evaluation ev;
  u[Control::Elevator] = 0.0;
  aero_at(m, V, alt, atm, alpha, u, ev);
  const double m0 = ev.m_aero_B.y();
  const double d = 0.01;
  u[Control::Elevator] = d;
  aero_at(m, V, alt, atm, alpha, u, ev);
  const double slope = (ev.m_aero_B.y() - m0) / d;
  if (!(std::abs(slope) > 0.0)) return std::clamp(0.0, lo, hi);
  return std::clamp(-m0 / slope, lo, hi);
}

}  // namespace detail

// ---------------------------------------------------------------- public functions

std::string_view trim_kind_name(TrimKind k) {
  switch (k) {
    case TrimKind::StraightLevel: return "straight_level";
    case TrimKind::Climb: return "climb";
    case TrimKind::LevelTurn: return "level_turn";
    case TrimKind::Pullup: return "pullup";
    case TrimKind::SteadySideslip: return "steady_sideslip";
    case TrimKind::OnGround: return "on_ground";
  }
  return "?";
}

std::optional<TrimKind> trim_kind_from_name(std::string_view name) {
  for (TrimKind k : {TrimKind::StraightLevel, TrimKind::Climb, TrimKind::LevelTurn, TrimKind::Pullup,
                     TrimKind::SteadySideslip, TrimKind::OnGround})
    if (trim_kind_name(k) == name) return k;
  return std::nullopt;
}

StallEstimate estimate_cl_max(const AircraftModel& model, double tas, double alt, const AtmosphereSample& atm,
                              const Controls& u) {
  // Sweep -20 .. 60 deg in 0.25 deg steps, then a parabola through the best three points.
  constexpr int kN = 321;
  const double a0 = units::deg(-20.0), da = units::deg(0.25);
  int best = 0;
  double best_cl = -1e300, prev = 0, next = 0;
  std::array<double, kN> cl{};
  for (int i = 0; i < kN; ++i) {
    cl[i] = detail::lift_coefficient(model, tas, alt, atm, a0 + i * da, u);
    if (cl[i] > best_cl) {
      best_cl = cl[i];
      best = i;
    }
  }
  StallEstimate s;
  if (best == 0 || best == kN - 1) return s;  // no interior maximum: the model does not stall here
  prev = cl[best - 1];
  next = cl[best + 1];
  const double den = prev - 2.0 * best_cl + next;
  const double off = den < 0.0 ? 0.5 * (prev - next) / den : 0.0;
  s.found = true;
  s.alpha_rad = a0 + (best + off) * da;
  s.cl_max = std::max(best_cl, detail::lift_coefficient(model, tas, alt, atm, s.alpha_rad, u));
  return s;
}

TrimResult trim(const AircraftModel& model, const Environment& env, const TrimRequest& req, const TrimOptions& opt) {
  TrimResult r = solve_trim(model, env, req, opt);
  if (!r.converged) throw TrimError(std::move(r));
  return r;
}

TrimRequest default_trim_request(const Scenario& s) {
  TrimRequest req;
  req.kind = TrimKind::StraightLevel;
  req.airspeed_kind = AirspeedKind::Tas;
  const Vec3 wind_N = s.env.wind.at(0.0, s.initial.position.alt);
  req.airspeed = (s.initial.v_EB_N - wind_N).norm();
  req.alt_msl_m = s.initial.position.alt;
  req.heading_rad = s.initial.attitude_N.psi;
  req.controls = s.base_controls;
  return req;
}

TrimResult trim_scenario(const Scenario& s, const TrimRequest& in, const TrimOptions& opt) {
  TrimRequest req = in;
  if (!req.alt_msl_m) req.alt_msl_m = s.initial.position.alt;
  if (!req.heading_rad) req.heading_rad = s.initial.attitude_N.psi;
  req.lat_rad = s.initial.position.lat;
  req.lon_rad = s.initial.position.lon;
  req.controls = s.base_controls;
  Environment env = s.env;
  env.ground_alt_msl = s.ground_alt_msl;  // the Scenario's ground is authoritative (as in Simulation)
  return trim(*s.aircraft, env, req, opt);
}

}  // namespace fdmkit
