// JSBSim's trim modes (FGTrim::SetMode) solved jointly: analysis/jsbsim_trim.hpp.
#include "fdmkit/analysis/jsbsim_trim.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "bounded_lm.hpp"
#include "fdmkit/base/error.hpp"
#include "fdmkit/dynamics/jsbsim_eval.hpp"
#include "fdmkit/model/jsbsim_model.hpp"

namespace fdmkit {
namespace {

constexpr double kFt = 0.3048;
constexpr double kDeg = M_PI / 180.0;
constexpr double kG0 = 9.80665;  // JSBSim's slugtolb, in SI

// The unknowns (FGTrimAxis's controls) and the equations (its states).
enum class Var : int { Alpha, Beta, Phi, Theta, Alt, Throttle, Pitch, Aileron, Rudder };
constexpr int kVarCount = 9;
enum class Eq : int { Udot, Vdot, Wdot, Pdot, Qdot, Rdot, Nlf, Hmgt };
constexpr int kEqCount = 8;

const char* var_name(Var v) {
  static constexpr std::array<const char*, kVarCount> n{"alpha", "beta", "phi", "theta", "altitude", "throttle",
                                                         "pitch trim", "aileron", "rudder"};
  return n[static_cast<std::size_t>(v)];
}
const char* eq_name(Eq e) {
  static constexpr std::array<const char*, kEqCount> n{"udot", "vdot", "wdot", "pdot", "qdot", "rdot", "nlf", "hmgt"};
  return n[static_cast<std::size_t>(e)];
}
const char* eq_unit(Eq e) {
  switch (e) {
    case Eq::Udot: case Eq::Vdot: case Eq::Wdot: return " ft/s^2";
    case Eq::Pdot: case Eq::Qdot: case Eq::Rdot: return " rad/s^2";
    case Eq::Hmgt: return " rad";
    case Eq::Nlf: return "";
  }
  return "";
}
// FGTrimAxis's tolerances: DEFAULT_TOLERANCE 0.001 on udot, vdot, wdot (ft/s^2), a tenth of it on
// pdot, qdot, rdot (rad/s^2), 1e-5 on the load factor, 0.01 on heading minus ground track.
double eq_tolerance(Eq e) {
  switch (e) {
    case Eq::Udot: case Eq::Vdot: case Eq::Wdot: return 1e-3;
    case Eq::Pdot: case Eq::Qdot: case Eq::Rdot: return 1e-4;
    case Eq::Nlf: return 1e-5;
    case Eq::Hmgt: return 0.01;
  }
  return 1e-3;
}

struct Axes {
  std::vector<Var> vars;
  std::vector<Eq> eqs;
};

// FGTrim::SetMode: each axis pairs an equation with a control; here they are solved together.
Axes axes_of(int mode) {
  using V = Var;
  using E = Eq;
  switch (static_cast<JsbsimTrimMode>(mode)) {
    case JsbsimTrimMode::Longitudinal: return {{V::Alpha, V::Throttle, V::Pitch}, {E::Wdot, E::Udot, E::Qdot}};
    case JsbsimTrimMode::Full:
      return {{V::Alpha, V::Throttle, V::Pitch, V::Phi, V::Aileron, V::Rudder},
              {E::Wdot, E::Udot, E::Qdot, E::Vdot, E::Pdot, E::Rdot}};
    case JsbsimTrimMode::Ground: return {{V::Alt, V::Theta, V::Phi}, {E::Wdot, E::Qdot, E::Pdot}};
    case JsbsimTrimMode::Pullup:
      return {{V::Alpha, V::Throttle, V::Pitch, V::Beta, V::Phi, V::Aileron, V::Rudder},
              {E::Nlf, E::Udot, E::Qdot, E::Hmgt, E::Vdot, E::Pdot, E::Rdot}};
    case JsbsimTrimMode::Turn:
      return {{V::Alpha, V::Throttle, V::Pitch, V::Beta, V::Aileron, V::Rudder},
              {E::Wdot, E::Udot, E::Qdot, E::Vdot, E::Pdot, E::Rdot}};
    case JsbsimTrimMode::Custom:
    case JsbsimTrimMode::None: break;
  }
  return {};
}

double wrap_pi(double a) {
  while (a > M_PI) a -= 2.0 * M_PI;
  while (a < -M_PI) a += 2.0 * M_PI;
  return a;
}

// The property slots the trim writes (FGFCS's commands; every engine's throttle).
struct Slots {
  std::vector<int> throttle;
  int pitch = -1, aileron = -1, rudder = -1, trim_completed = -1;
  bool pitch_is_trim = false;
};

Slots slots_of(const JsbsimModel& jm) {
  Slots s;
  for (std::size_t i = 0; i < jm.names.size(); ++i) {
    const std::string& n = jm.names[i];
    if (n == "fcs/throttle-cmd-norm" || (n.rfind("fcs/throttle-cmd-norm[", 0) == 0 && n.back() == ']'))
      s.throttle.push_back(static_cast<int>(i));
  }
  s.pitch = jm.slot_of("fcs/pitch-trim-cmd-norm");
  s.pitch_is_trim = s.pitch >= 0;
  if (s.pitch < 0) s.pitch = jm.slot_of("fcs/elevator-cmd-norm");
  s.aileron = jm.slot_of("fcs/aileron-cmd-norm");
  s.rudder = jm.slot_of("fcs/rudder-cmd-norm");
  s.trim_completed = jm.slot_of("simulation/trim-completed");
  return s;
}

// 3-2-1 Euler angles of the body from the wind angles, the bank and the flight-path angle: theta
// such that the velocity climbs at gamma (FGInitialCondition::calcThetaBeta's relation),
//   sin(gamma) = cos(a) cos(b) sin(theta) - (sin(phi) sin(b) + cos(phi) sin(a) cos(b)) cos(theta).
double theta_for_gamma(double alpha, double beta, double phi, double gamma) {
  const double a = std::cos(alpha) * std::cos(beta);
  const double b = std::sin(phi) * std::sin(beta) + std::cos(phi) * std::sin(alpha) * std::cos(beta);
  const double r = std::hypot(a, b);
  return std::atan2(b, a) + std::asin(std::clamp(std::sin(gamma) / r, -1.0, 1.0));
}

class Problem {
 public:
  Problem(const AircraftModel& model, const Environment& env, const Controls& u, const State& x, double t,
          const JsbsimTrimPoint& p, int mode)
      : model_(model), jm_(*model.jsbsim), env_(env), u_(u), base_(x), t_(t), p_(p), mode_(mode),
        axes_(axes_of(mode)), slots_(slots_of(jm_)), ws_(model), ground_theta_start_(p.theta_rad),
        ground_phi_start_(p.phi_rad) {
    ws_.contacts.trimming = true;  // FGTrim: no compression speed, the friction holds the accelerations alone
    // The values of every variable; the unknowns' are overwritten by the solver.
    const double* v = jsbsim_properties(model, x);
    values_ = {p.alpha_rad, p.beta_rad, p.phi_rad, p.theta_rad, p.position.alt,
               slots_.throttle.empty() ? 0.0 : v[slots_.throttle[0]],
               slots_.pitch >= 0 ? v[slots_.pitch] : 0.0, slots_.aileron >= 0 ? v[slots_.aileron] : 0.0,
               slots_.rudder >= 0 ? v[slots_.rudder] : 0.0};
    // The local gravity and the wind at the point.
    Evaluation& ev = ws_.scratch;
    State s = assemble(values_);
    evaluate(model, env, s, u, t, ws_, ev);
    gravity_ = ev.gravitation_I.norm();
    wind_N_ = ev.wind_N;
  }

  const Axes& axes() const { return axes_; }
  const Slots& slots() const { return slots_; }
  std::array<double, kVarCount>& values() { return values_; }

  // FGTrimAxis's control limits (alpha: FGAerodynamics's alphaclmin/max when the file has them,
  // -5 .. 20 deg otherwise; fdmkit does not read those, so always the latter).
  void bounds(double& lo, double& hi, Var v) const {
    switch (v) {
      case Var::Alpha: lo = -5.0 * kDeg; hi = 20.0 * kDeg; break;
      case Var::Beta: lo = -30.0 * kDeg; hi = 30.0 * kDeg; break;
      case Var::Phi: lo = ground_phi_start_ - 30.0 * kDeg; hi = ground_phi_start_ + 30.0 * kDeg; break;
      case Var::Theta: lo = ground_theta_start_ - 5.0 * kDeg; hi = ground_theta_start_ + 5.0 * kDeg; break;
      case Var::Alt: lo = ground_alt_start_ - 30.0 * kFt; hi = ground_alt_start_ + 30.0 * kFt; break;
      case Var::Throttle: lo = 0.0; hi = 1.0; break;
      case Var::Pitch: case Var::Aileron: case Var::Rudder: lo = -1.0; hi = 1.0; break;
    }
  }

  // The ground trim's start, FGTrim::trimOnGround's result in one step: the attitude that puts
  // the legs' contact points (those within 0.5 m of the lowest, below the CG) on one level plane,
  // fitted by least squares (three points: exactly), and the CG height at which they touch less
  // the static compression of the springs under the weight. Fewer than three legs not in a line:
  // the point's attitude. The limits then centre on it (theta +-5 deg, phi +-30 deg), as
  // FGTrim::DoTrim narrows them after trimOnGround.
  void start_on_ground() {
    double phi = p_.phi_rad, theta = p_.theta_rad;
    double deepest = -1e30;
    for (const GearContact& g : model_.gear) deepest = std::max(deepest, (g.position_B - model_.mass.cg_B).z());
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    int legs = 0;
    for (const GearContact& g : model_.gear) {
      const Vec3 r = g.position_B - model_.mass.cg_B;
      if (r.z() < deepest - 0.5) continue;
      const Eigen::Vector3d row(r.x(), r.y(), 1.0);
      A += row * row.transpose();
      b += row * r.z();
      ++legs;
    }
    if (legs >= 3 && std::abs(A.determinant()) > 1e-9 * std::pow(A.trace(), 3)) {
      const Eigen::Vector3d plane = A.ldlt().solve(b);  // z = a x + b y + c
      phi = std::atan(-plane.y());
      theta = std::atan(std::cos(phi) * plane.x());
    }
    const Mat3 R_NB = quat_from_euler({phi, theta, p_.psi_rad}).toRotationMatrix();
    double lowest = -1e30, springs = 0.0;
    for (const GearContact& g : model_.gear) {
      lowest = std::max(lowest, (R_NB * (g.position_B - model_.mass.cg_B)).z());
      springs += g.spring;
    }
    double h = env_.ground_alt_msl + (model_.gear.empty() ? 0.0 : lowest);
    if (springs > 0.0) h -= model_.mass.mass * gravity_ / springs;
    ground_alt_start_ = h;
    ground_theta_start_ = theta;
    ground_phi_start_ = phi;
    values_[static_cast<int>(Var::Alt)] = h;
    values_[static_cast<int>(Var::Theta)] = theta;
    values_[static_cast<int>(Var::Phi)] = phi;
  }

  // The state of the variables: the continuous state at the point, the commands in the property
  // array, then the trimming frames (FGTrimAxis::Run: Initialize, then Run until steady; here
  // the flight-control system settles in one frame, the second carries chains that read a
  // value written later in the frame, and leaves the settled memory as the frame's start).
  State assemble(const std::array<double, kVarCount>& val) const {
    auto at = [&](Var v) { return val[static_cast<std::size_t>(v)]; };
    const bool ground = mode_ == static_cast<int>(JsbsimTrimMode::Ground);
    const double alpha = at(Var::Alpha), beta = at(Var::Beta), phi = at(Var::Phi);
    const double theta = ground ? at(Var::Theta) : theta_for_gamma(alpha, beta, phi, p_.gamma_rad);
    Geodetic pos = p_.position;
    if (ground) pos.alt = at(Var::Alt);
    const EulerAngles e{phi, theta, p_.psi_rad};
    const Mat3 R_NB = quat_from_euler(e).toRotationMatrix();
    Vec3 v_EB_N = p_.v_EB_N;
    if (!ground) {
      const Vec3 v_AB_B = p_.tas_mps * Vec3(std::cos(alpha) * std::cos(beta), std::sin(beta), std::sin(alpha) * std::cos(beta));
      v_EB_N = R_NB * v_AB_B + wind_N_;
    }
    // Body rates relative to the Earth: FGTrim::updateRates (a level turn's, a pull-up's).
    Vec3 w_EB_B = Vec3::Zero();
    const double V = p_.tas_mps;
    if (mode_ == static_cast<int>(JsbsimTrimMode::Turn) && std::abs(phi) > 0.001 && std::abs(phi) < 1.56 && V > 0.0) {
      const double psidot = gravity_ * std::tan(phi) / V;
      w_EB_B = Vec3(-psidot * std::sin(theta), psidot * std::cos(theta) * std::sin(phi), psidot * std::cos(theta) * std::cos(phi));
    } else if (mode_ == static_cast<int>(JsbsimTrimMode::Pullup) && std::abs(p_.target_nlf - 1.0) > 0.01 && V > 0.0) {
      w_EB_B.y() = gravity_ * (p_.target_nlf - std::cos(p_.gamma_rad)) / V;
    }
    State x = base_;
    const EarthModel& earth = env_.earth;
    const Vec3 r_I = earth.position_I(pos, t_);
    const Mat3 R_IN = earth.R_IN(pos, t_);
    const Quat q_IB = (Quat(R_IN) * quat_from_euler(e)).normalized();
    const Vec3 omega = earth.omega_IE_I();
    x.r_I() = r_I;
    x.v_IB_I() = R_IN * v_EB_N + omega.cross(r_I);
    x.set_q_IB(q_IB);
    x.normalize_attitude();
    x.w_IB_B() = w_EB_B + q_IB.toRotationMatrix().transpose() * omega;
    double* v = jsbsim_properties(model_, x);
    for (int s : slots_.throttle) v[s] = at(Var::Throttle);
    if (slots_.pitch >= 0) v[slots_.pitch] = at(Var::Pitch);
    if (slots_.aileron >= 0) v[slots_.aileron] = at(Var::Aileron);
    if (slots_.rudder >= 0) v[slots_.rudder] = at(Var::Rudder);
    jsbsim_sample(model_, env_, u_, t_, ws_, x, false, true);
    jsbsim_sample(model_, env_, u_, t_, ws_, x, false, true);
    return x;
  }

  // Every equation's value in JSBSim's unit (FGTrimAxis::getState).
  std::array<double, kEqCount> equations(const State& x) const {
    Evaluation& ev = ws_.scratch;
    evaluate(model_, env_, x, u_, t_, ws_, ev);
    // FGAccelerations: the body-axes rate of the Earth-relative velocity (Coriolis and
    // centripetal terms out of the inertial acceleration), and of the Earth-relative rates.
    const JsbAccelerations acc = jsbsim_accelerations(model_, env_.earth, x, ev);
    const Vec3& uvw_dot = acc.uvw_dot_B;
    const Vec3& pqr_dot = acc.pqr_dot_B;
    // FGAuxiliary::GetNlf: minus the non-gravitational force along wind z over the weight.
    const Vec3 f = ev.f_aero_B + ev.f_thrust_B + ev.gear.f_B;
    const double m = ev.mass.mass > 0.0 ? ev.mass.mass : model_.mass.mass;
    const double fz_W = -std::sin(ev.air.alpha) * f.x() + std::cos(ev.air.alpha) * f.z();
    const double track = std::atan2(ev.v_EB_N.y(), ev.v_EB_N.x());
    const double psi = euler_from_rotation(ev.R_IN.transpose() * ev.R_IB).psi;
    return {uvw_dot.x() / kFt, uvw_dot.y() / kFt, uvw_dot.z() / kFt, pqr_dot.x(), pqr_dot.y(), pqr_dot.z(),
            -fz_W / (m * kG0) - p_.target_nlf, wrap_pi(psi - track)};
  }

 private:
  const AircraftModel& model_;
  const JsbsimModel& jm_;
  const Environment& env_;
  Controls u_;
  const State& base_;
  double t_;
  JsbsimTrimPoint p_;
  int mode_;
  Axes axes_;
  Slots slots_;
  mutable Workspace ws_;
  std::array<double, kVarCount> values_{};
  double gravity_ = kG0;
  double ground_theta_start_ = 0.0, ground_phi_start_ = 0.0;  // the centres of their limits
  double ground_alt_start_ = 0.0;
  Vec3 wind_N_ = Vec3::Zero();
};

std::string show(Var v, double x) {
  switch (v) {
    case Var::Alpha: case Var::Beta: case Var::Phi: case Var::Theta: return fmt::format("{:.4g} deg", x / kDeg);
    case Var::Alt: return fmt::format("{:.2f} ft", x / kFt);
    default: return fmt::format("{:.4g}", x);
  }
}

}  // namespace

const char* jsbsim_trim_mode_name(int mode) {
  switch (mode) {
    case 0: return "longitudinal";
    case 1: return "full";
    case 2: return "ground";
    case 3: return "pull-up";
    case 4: return "custom";
    case 5: return "turn";
    case 6: return "none";
    default: return "illegal";
  }
}

JsbsimTrimPoint jsbsim_trim_point(const InitialCondition& ic, const Vec3& wind_N) {
  JsbsimTrimPoint p;
  p.position = ic.position;
  p.psi_rad = ic.attitude_N.psi;
  p.phi_rad = ic.attitude_N.phi;
  p.theta_rad = ic.attitude_N.theta;
  p.v_EB_N = ic.v_EB_N;
  const Vec3 v_AB_N = ic.v_EB_N - wind_N;
  p.tas_mps = v_AB_N.norm();
  p.gamma_rad = p.tas_mps > 0.0 ? std::atan2(-v_AB_N.z(), std::hypot(v_AB_N.x(), v_AB_N.y())) : 0.0;
  const Vec3 v_B = quat_from_euler(ic.attitude_N).toRotationMatrix().transpose() * v_AB_N;
  if (p.tas_mps > 0.0) {
    p.alpha_rad = std::atan2(v_B.z(), v_B.x());
    p.beta_rad = std::asin(std::clamp(v_B.y() / p.tas_mps, -1.0, 1.0));
  }
  return p;
}

JsbsimTrimPoint jsbsim_trim_point(const AircraftModel& model, const Environment& env, const State& x, double t) {
  Workspace ws(model);
  Evaluation& ev = ws.scratch;
  evaluate(model, env, x, Controls{}, t, ws, ev);
  InitialCondition ic;
  ic.position = ev.geodetic;
  ic.attitude_N = euler_from_rotation(ev.R_IN.transpose() * ev.R_IB);
  ic.v_EB_N = ev.v_EB_N;
  return jsbsim_trim_point(ic, ev.wind_N);
}

JsbsimTrimResult jsbsim_trim(const AircraftModel& model, const Environment& env, const Controls& u, const State& x,
                             double t, const JsbsimTrimPoint& point, int mode) {
  if (!model.jsbsim) throw RunError("do_simple_trim: the aircraft is not a JSBSim aircraft");
  if (mode < 0 || mode > 6) throw RunError(fmt::format("do_simple_trim: illegal trimming mode {} (JSBSim accepts 0 to 6)", mode));
  JsbsimTrimResult res;
  res.mode = mode;
  res.state = x;
  Problem pb(model, env, u, x, t, point, mode);
  const Axes& axes = pb.axes();
  if (axes.vars.empty()) {  // custom without axes, none: JSBSim's loop ends at once, successful
    res.converged = true;
    return res;
  }
  if (mode == static_cast<int>(JsbsimTrimMode::Ground)) pb.start_on_ground();
  const int n = static_cast<int>(axes.vars.size());
  const int m = static_cast<int>(axes.eqs.size());
  Eigen::VectorXd z0(n), lo(n), hi(n);
  for (int i = 0; i < n; ++i) {
    const Var v = axes.vars[static_cast<std::size_t>(i)];
    pb.bounds(lo[i], hi[i], v);
    z0[i] = pb.values()[static_cast<std::size_t>(v)];
    // FGTrim::DoTrim starts each control at the middle of its range (the surfaces at 0, the
    // throttle at 0.5); the attitude and the wind angles start where the point has them.
    if (v == Var::Throttle) z0[i] = 0.5;
    if (v == Var::Pitch || v == Var::Aileron || v == Var::Rudder) z0[i] = 0.0;
  }
  auto values_of = [&](const Eigen::VectorXd& z) {
    std::array<double, kVarCount> val = pb.values();
    for (int i = 0; i < n; ++i) val[static_cast<std::size_t>(axes.vars[static_cast<std::size_t>(i)])] = z[i];
    return val;
  };
  // Residuals over JSBSim's tolerance: one means "just in tolerance" on every axis alike.
  auto residuals = [&](const Eigen::VectorXd& z, Eigen::VectorXd& r) {
    const std::array<double, kEqCount> e = pb.equations(pb.assemble(values_of(z)));
    for (int i = 0; i < m; ++i) {
      const Eq q = axes.eqs[static_cast<std::size_t>(i)];
      r[i] = e[static_cast<std::size_t>(q)] / eq_tolerance(q);
    }
  };
  detail::LmOptions opt;
  opt.max_iterations = 100;
  opt.tolerance = 1e-3;  // a thousandth of JSBSim's tolerances
  // Central differences 1e-5 wide: the engines' steady state (a fixed-point iteration that stops
  // within 1e-4 lbs) is noise below that, and 1e-7 made the throttle's column of the Jacobian noise.
  opt.fd_step = 1e-5;
  detail::LmResult lm = detail::bounded_levenberg_marquardt(residuals, z0, lo, hi, m, opt);
  res.iterations = lm.iterations;
  // The first Newton step from alpha 0 can throw the throttle where the thrust no longer grows
  // with it (a piston engine's manifold pressure is capped by the ambient one): the gradient
  // vanishes there and the solve stalls at the limit. Once more from the attitude it reached, the
  // controls back at FGTrim's start, and the better of the two kept.
  auto worst = [](const detail::LmResult& l) { return l.r.allFinite() ? l.r.lpNorm<Eigen::Infinity>() : HUGE_VAL; };
  if (!(worst(lm) <= 1.0)) {
    Eigen::VectorXd z1 = lm.z;
    for (int i = 0; i < n; ++i) {
      const Var v = axes.vars[static_cast<std::size_t>(i)];
      if (v == Var::Throttle || v == Var::Pitch || v == Var::Aileron || v == Var::Rudder) z1[i] = z0[i];
    }
    const detail::LmResult again = detail::bounded_levenberg_marquardt(residuals, z1, lo, hi, m, opt);
    res.iterations += again.iterations;
    if (worst(again) < worst(lm)) lm = again;
  }

  const std::array<double, kVarCount> val = values_of(lm.z);
  const State xs = pb.assemble(val);
  const std::array<double, kEqCount> e = pb.equations(xs);
  bool within = lm.r.allFinite();
  std::vector<std::string> out_of_tolerance;
  for (int i = 0; i < m; ++i) {
    const Eq q = axes.eqs[static_cast<std::size_t>(i)];
    const double value = e[static_cast<std::size_t>(q)], tol = eq_tolerance(q);
    res.residuals.push_back({eq_name(q), value, tol});
    if (!(std::abs(value) <= tol)) {
      within = false;
      out_of_tolerance.push_back(fmt::format("{} stays at {:.4g}{} (tolerance {:g})", eq_name(q), value, eq_unit(q), tol));
    }
  }
  std::vector<std::string> at_limits;
  for (int i = 0; i < n; ++i) {
    const Var v = axes.vars[static_cast<std::size_t>(i)];
    res.unknowns.push_back(fmt::format("{} = {}", var_name(v), show(v, lm.z[i])));
    const double span = hi[i] - lo[i];
    if (lm.z[i] <= lo[i] + 1e-9 * span) at_limits.push_back(fmt::format("{} at its lower limit {}", var_name(v), show(v, lo[i])));
    if (lm.z[i] >= hi[i] - 1e-9 * span) at_limits.push_back(fmt::format("{} at its upper limit {}", var_name(v), show(v, hi[i])));
  }
  const Slots& sl = pb.slots();
  if (within) {
    res.converged = true;
    res.state = xs;
    if (sl.trim_completed >= 0) jsbsim_properties(model, res.state)[sl.trim_completed] = 1.0;
  } else {
    std::string why;
    for (std::size_t k = 0; k < out_of_tolerance.size(); ++k) why += (k ? "; " : "") + out_of_tolerance[k];
    if (why.empty()) why = "the residuals are not finite";
    if (!at_limits.empty()) {
      why += " with ";
      for (std::size_t k = 0; k < at_limits.size(); ++k) why += (k ? ", " : "") + at_limits[k];
    }
    if (sl.throttle.empty()) why += " (the aircraft has no fcs/throttle-cmd-norm)";
    if (sl.pitch < 0) why += " (the aircraft has no fcs/pitch-trim-cmd-norm or fcs/elevator-cmd-norm)";
    res.reason = fmt::format("{} trim (mode {}) failed after {} iterations: {}", jsbsim_trim_mode_name(mode), mode,
                             lm.iterations, why);
  }
  res.alpha_rad = val[static_cast<std::size_t>(Var::Alpha)];
  res.beta_rad = val[static_cast<std::size_t>(Var::Beta)];
  res.phi_rad = val[static_cast<std::size_t>(Var::Phi)];
  {
    Workspace ws(model);
    Evaluation& ev = ws.scratch;
    evaluate(model, env, xs, u, t, ws, ev);
    const EulerAngles a = euler_from_rotation(ev.R_IN.transpose() * ev.R_IB);
    res.theta_rad = a.theta;
    res.psi_rad = a.psi;
    res.alt_m = ev.geodetic.alt;
  }
  res.throttle = val[static_cast<std::size_t>(Var::Throttle)];
  res.pitch_trim = val[static_cast<std::size_t>(Var::Pitch)];
  res.aileron = val[static_cast<std::size_t>(Var::Aileron)];
  res.rudder = val[static_cast<std::size_t>(Var::Rudder)];
  return res;
}

}  // namespace fdmkit
