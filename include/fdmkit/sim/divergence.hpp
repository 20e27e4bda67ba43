#pragma once
// Why a run went non-finite: the last finite state, what went non-finite, and the model's fastest
// mode against the step's stability limit of the integrator (docs/errors.md, "A run that diverges").
#include <complex>
#include <string>

#include "fdmkit/sim/simulation.hpp"

namespace fdmkit {

// The eigenvalue of largest magnitude of J = d xdot / d x over the continuous states (central
// differences of derivatives(), steps 1e-6 max(1, |x_i|)) at x, u, t.
struct FastestMode {
  bool found = false;
  std::complex<double> lambda{};  // rad/s
  double magnitude = 0.0;         // |lambda|, rad/s
  int dominant_state = -1;        // the continuous state with the largest share of its eigenvector
};
FastestMode fastest_mode(const AircraftModel& model, const Environment& env, const State& x, const Controls& u,
                         double t);

// The largest h |lambda| inside the integrator's region of absolute stability on the negative real
// axis: Euler 2, AB2 1, AB3 6/11, RK4 2.785 (2.83 on the imaginary axis: "~2.8"); 0 for RK45,
// whose step adapts.
double stability_limit(IntegratorKind k);

struct DivergenceReport {
  double last_finite_time_s = 0.0;
  Geodetic last_position{};
  double last_tas_mps = 0.0;
  std::string non_finite;        // the states that were non-finite after the step, in layout order
  bool step_too_large = false;   // dt above the stability limit of the fastest mode
  double mode_time_s = 0.0;      // where the mode was estimated (a checkpoint)
  FastestMode mode;
  double suggested_dt_s = 0.0;   // half the stability limit, when step_too_large
  std::string message;           // all of it in a few sentences
};

// For a Simulation whose last step returned NonFiniteState. The fastest mode is estimated at the
// simulation's checkpoints, earliest first; the first at which dt exceeds the integrator's limit
// is the one reported (later states may be far into the divergence, where the Jacobian says
// little), else the last finite state's.
DivergenceReport diagnose_divergence(const Simulation& sim);

}  // namespace fdmkit
