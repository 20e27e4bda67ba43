#pragma once
// Running a flight-control system (model/fcs.hpp) as a sampled-data system: once per frame every
// component reads its inputs from the signal array, writes its outputs into it and keeps its
// memory in `states` (the model's discrete state). No allocation, no strings; sensor noise comes
// from a counter-based generator of (seed, step index, component), so a run repeats bit for bit
// and a restored state continues identically.
#include <cstdint>

#include "fdmkit/model/fcs.hpp"

namespace fdmkit {

// Computes every coefficient that depends only on dt and constant slots (filter and lag
// coefficients), once, before a run; marks the others to be recomputed each frame.
void fcs_prepare(FcsSystem& fcs, double dt);

// Writes the initial signals and states (signal_defaults, state_defaults).
void fcs_reset(const FcsSystem& fcs, double* s, double* states);

// One frame. dt is the simulation step (a channel with exec_rate n runs with n dt); a dt other
// than the prepared one is handled (coefficients recomputed), only slower.
// trimming: JSBSim's trim status (FGFDMExec::GetTrimStatus), settled in one frame: actuators pass
// their input through (no lag, rate limit or hysteresis), kinematics reach their input, filters
// and sensor lags give their steady output (DC gain times the input) and take it as their memory,
// delays fill their history, integrators and PIDs hold their integral, drift stops, every
// channel runs whatever its exec rate.
void fcs_run(const FcsSystem& fcs, double* s, double* states, double dt, std::uint64_t step_index,
             bool trimming = false);

// The discrete coefficients (exposed for tests): Tustin's substitution s = 2/dt (z-1)/(z+1) of
// each filter, as JSBSim computes them (FGFilter::CalculateDynamicFilters).
std::array<double, 5> fcs_filter_coefficients(FcsKind kind, const double* c, double dt);

// A uniform number in [-1, 1) and a standard normal one, pure functions of their arguments.
double fcs_uniform(std::uint64_t seed, std::uint64_t step, std::uint64_t component, std::uint64_t draw);
double fcs_gaussian(std::uint64_t seed, std::uint64_t step, std::uint64_t component);

}  // namespace fdmkit
