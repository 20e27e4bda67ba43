#pragma once
// Trim: the state and controls at which the body-axis accelerations (u, v, w, p, q, r dot) vanish
// for a requested flight condition, solved by bounded Levenberg-Marquardt on derivatives().
// Trims are computed on the flat tangent Earth of the trim point (analysis_environment in
// local_state.hpp; Earth-rate terms left out). A failed trim says why (TrimResult::reason).
//
// Unknowns per kind (beta is given: 0, or beta_rad for steady_sideslip):
//   straight_level, climb, steady_sideslip: alpha, theta, phi, throttle, elevator, aileron, rudder
//   level_turn: as above with the turn rate instead of phi when the bank is given
//   pullup: as straight_level with the pitch rate (n - 1) g / V of a pull-up through level flight
// Equations: u_dot, v_dot, w_dot (m/s^2), p_dot, q_dot, r_dot (rad/s^2) of the body relative to
// the local frame, and the climb rate V sin(gamma) (m/s, air-relative flight path) unless the
// throttle is fixed, when the flight path is free (a glide at idle, for instance).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fdmkit/analysis/airspeed.hpp"
#include "fdmkit/analysis/trim_request.hpp"
#include "fdmkit/dynamics/derivatives.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/sim/scenario.hpp"

namespace fdmkit {

struct TrimResidual {
  std::string name;  // "u_dot_mps2", ..., "climb_rate_mps"
  double value = 0.0;
};

enum class TrimFailure {
  None,
  NotSupported,        // on_ground without a gear model
  BelowStall,          // requested speed below the stall speed
  ThrustInsufficient,  // throttle would have to exceed its maximum
  ThrustExcessive,     // throttle would have to go below its minimum
  ControlSaturated,    // a surface would have to pass its limit
  NotZeroed,           // an equation could not be zeroed
};

struct TrimResult {
  bool converged = false;
  TrimFailure failure = TrimFailure::None;
  std::string reason;                // why it failed (empty when converged)
  TrimRequest request;
  Environment env;                   // the flat analysis environment of `state`
  State state;                       // the trimmed state in `env`
  InitialCondition initial;          // the same point as a scenario initial condition (NED)
  Controls controls{};
  double tas_mps = 0, cas_mps = 0, eas_mps = 0, mach = 0, qbar_pa = 0, density_kgpm3 = 0;
  double alpha_rad = 0, beta_rad = 0, theta_rad = 0, phi_rad = 0, psi_rad = 0;
  double gamma_rad = 0;              // air-relative flight-path angle
  double turn_rate_radps = 0;        // psi dot
  double p_radps = 0, q_radps = 0, r_radps = 0;
  double throttle_frac = 0, elevator_rad = 0, aileron_rad = 0, rudder_rad = 0;
  double thrust_n = 0;               // total thrust
  double nz = 0;                     // normal load factor, -f_z / g (body axes)
  double cl = 0, cd = 0;             // lift and drag coefficients of the trimmed aerodynamics
  std::optional<double> stall_speed_tas_mps;  // at the trim load factor, when the model stalls
  std::vector<TrimResidual> residuals;
  int iterations = 0;
  std::vector<std::string> at_limits;  // controls ending at a limit, e.g. "elevator_rad at -0.5236"
};

class TrimError : public RunError {
 public:
  // `where` names what was being trimmed, e.g. "scenarios/cruise.toml: [trim]".
  explicit TrimError(TrimResult r, const std::string& where = "")
      : RunError((where.empty() ? "" : where + ": ") + "trim failed: " + r.reason), result_(std::move(r)) {}
  const TrimResult& result() const { return result_; }

 private:
  TrimResult result_;
};

struct TrimOptions {
  int max_iterations = 100;
  double tolerance = 1e-10;  // on every residual (m/s^2, rad/s^2, m/s)
};

// Maximum lift coefficient of the model at an airspeed, from a sweep of alpha with aero_wrench
// (rates zero, the given controls). found = false when CL rises to the end of the sweep.
struct StallEstimate {
  bool found = false;
  double cl_max = 0.0;
  double alpha_rad = 0.0;  // at CL max
};
StallEstimate estimate_cl_max(const AircraftModel& model, double tas_mps, double alt_m,
                              const AtmosphereSample& atm, const Controls& u);

// Solves; never throws for a trim that fails (converged = false, failure and reason set).
// Throws ModelError for an inconsistent request (a climb without a flight path ...).
TrimResult solve_trim(const AircraftModel& model, const Environment& env, const TrimRequest& req,
                      const TrimOptions& opt = {});
// As solve_trim, but a failed trim throws TrimError (a RunError) with the reason.
TrimResult trim(const AircraftModel& model, const Environment& env, const TrimRequest& req,
                const TrimOptions& opt = {});

// Straight and level at the scenario's initial airspeed (TAS), altitude and heading.
TrimRequest default_trim_request(const Scenario& s);
// Trims the scenario's aircraft in its environment; unset altitude and heading, and the position,
// come from the scenario's initial condition, and the request's controls are the scenario's
// base controls (the channels not solved for, and the fixed ones). Throws TrimError on failure.
TrimResult trim_scenario(const Scenario& s, const TrimRequest& req, const TrimOptions& opt = {});

}  // namespace fdmkit
