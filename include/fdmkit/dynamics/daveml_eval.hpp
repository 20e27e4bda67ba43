#pragma once
// Evaluation of an aircraft's DAVE-ML blocks inside the step (model/daveml_model.hpp). Each call
// runs one compiled tape on a stack array; no allocation, no strings.
#include "fdmkit/dynamics/derivatives.hpp"

namespace fdmkit {

// The control law's commands: u_out is u with the channels the law commands replaced, either by
// the values held in x's discrete state (sampled once per step) or, for a continuously evaluated law, by
// evaluating it from `ev` (air data, geodetic, R_IN and R_IB must be set). Without a control
// block u_out = u.
void daveml_control_law(const AircraftModel& model, const State& x, const Evaluation& ev,
                        const Controls& u, double t, Workspace& ws, Controls& u_out);

// Samples what a DAVE-ML control law holds over the next step, at the state x and time t: the
// scenario's scheduled commands (continuous law) or the law's outputs (per-step law), stored in
// x's discrete state. Called by the Simulation after every step and for the initial state; does
// nothing for a model without such values. `ws` is scratch (its `scratch` evaluation is used).
void daveml_sample_control_law(const AircraftModel& model, const Environment& env, const Controls& u,
                               double t, Workspace& ws, State& x);

// The aerodynamic block: coefficients (also stored in ev.coefficients for CX..Cn), force and
// moment about the centre of mass into ev.f_aero_B, ev.m_aero_B.
void daveml_aero_wrench(const AircraftModel& model, const AirData& air, double alt_m, double rho,
                        const Controls& u, Workspace& ws, Evaluation& ev);

// The propulsion block: adds its force and its moment about the centre of mass.
void daveml_thrust_wrench(const AircraftModel& model, const AirData& air, double alt_m, double rho,
                          const Controls& u, Workspace& ws, const Evaluation& ev, Vec3& force_B,
                          Vec3& moment_B);

}  // namespace fdmkit
