#pragma once
// JSBSim's trim (simulation/do_simple_trim, FGTrim) for a JSBSim aircraft: the same modes, the
// same unknowns, the same equations and JSBSim's own tolerances, at the point JSBSim keeps fixed
// (its initial condition: position, true airspeed, flight-path angle, heading). Every unknown is
// solved at once by a bounded Levenberg-Marquardt on the residuals (JSBSim adjusts one axis at a
// time, each with its own control, and iterates over the axes; a joint solve converges where the
// axes couple strongly, e.g. thrust and pitching moment). Each residual evaluation sets the state
// from the unknowns, runs one trimming frame of the aircraft (jsbsim_sample with trimming: the
// flight-control system settles, the engines go to steady state) and evaluates the
// accelerations, as JSBSim's FGTrimAxis::Run does with Initialize and Run. docs/jsbsim.md, "Trim".
#include <string>
#include <vector>

#include "fdmkit/dynamics/derivatives.hpp"
#include "fdmkit/sim/scenario.hpp"

namespace fdmkit {

// do_simple_trim's values (JSBSim's TrimMode).
enum class JsbsimTrimMode : int { Longitudinal = 0, Full = 1, Ground = 2, Pullup = 3, Custom = 4, Turn = 5, None = 6 };
const char* jsbsim_trim_mode_name(int mode);  // "longitudinal", ...; "illegal" outside 0..6

// What a trim holds fixed and where it starts (JSBSim's FGInitialCondition as FGTrim uses it).
struct JsbsimTrimPoint {
  Geodetic position{};          // lat, lon, altitude of the CG (altitude: the ground trim's start)
  double tas_mps = 0.0;         // true airspeed
  double gamma_rad = 0.0;       // flight-path angle (of the air-relative velocity; zero wind: the Earth's)
  double psi_rad = 0.0;         // heading (body yaw)
  double phi_rad = 0.0;         // bank: fixed in modes 0 and 5, the start of 1 and 3
  double beta_rad = 0.0;        // sideslip: fixed in modes 0 and 1, the start of 3 and 5
  double alpha_rad = 0.0;       // start
  double theta_rad = 0.0;       // the ground trim's start
  Vec3 v_EB_N = Vec3::Zero();   // the ground trim's velocity (JSBSim: usually at rest)
  double target_nlf = 1.0;      // the pull-up's load factor (FGInitialCondition::targetNlfIC)
};

// The point of an initial condition (the trim of a script trims there, as JSBSim's does),
// and of a state at time t.
JsbsimTrimPoint jsbsim_trim_point(const InitialCondition& ic, const Vec3& wind_N = Vec3::Zero());
JsbsimTrimPoint jsbsim_trim_point(const AircraftModel& model, const Environment& env, const State& x, double t);

// One equation of the trim: its value at the end (JSBSim's unit) against JSBSim's tolerance.
struct JsbsimTrimResidual {
  std::string name;             // udot, vdot, wdot (ft/s^2), pdot, qdot, rdot (rad/s^2), nlf, hmgt (rad)
  double value = 0.0;
  double tolerance = 0.0;
};

struct JsbsimTrimResult {
  bool converged = false;
  int mode = 0;
  int iterations = 0;
  std::string reason;           // why it failed: the residuals out of tolerance, the unknowns at a limit
  std::vector<JsbsimTrimResidual> residuals;
  std::vector<std::string> unknowns;  // as solved, with values: "alpha = 2.31 deg"
  // The trimmed values (the fixed ones as held).
  double alpha_rad = 0.0, beta_rad = 0.0, phi_rad = 0.0, theta_rad = 0.0, psi_rad = 0.0, alt_m = 0.0;
  double throttle = 0.0, pitch_trim = 0.0, aileron = 0.0, rudder = 0.0;
  // The trimmed state: the continuous state at the point and time, its property array carrying
  // the trimmed commands and the settled flight-control system (its memory the settled one). On
  // failure: the state given, unchanged (JSBSim restores its controls and its initial condition).
  State state;
};

// The trim of `mode` (0..6) at `point` and time t. `x` gives the property array and the
// flight-control memory to start from (its continuous state is replaced). Modes 4 (custom, no
// axes given) and 6 (none) change nothing and succeed, as in JSBSim; a mode outside 0..6 is a
// RunError ("Illegal trimming mode", JSBSim's TrimFailureException).
JsbsimTrimResult jsbsim_trim(const AircraftModel& model, const Environment& env, const Controls& u, const State& x,
                             double t, const JsbsimTrimPoint& point, int mode);

}  // namespace fdmkit
