#pragma once
// Sub-states: the continuous states after the rigid body (actuator positions, engine states, the
// fuel in each tank, stall memory) and the discrete values (failure latches, held commands), at
// the offsets model.layout gives them (fdmkit/model/state_layout.hpp). Each subsystem owns its
// states and gives three pure functions; these entry points call them in a fixed order.
//   initialize  the value at the start of a run or an analysis (tanks: their initial fuel)
//   settle      the steady value for given commands and flight condition (an actuator at its
//               command, an engine spooled to its throttle); trim and runs start from it
//   rates       the time derivative, formed inside derivatives()
#include "fdmkit/dynamics/derivatives.hpp"

namespace fdmkit {

// Sizes x to the model's layout (keeping the rigid body; new values zero) and puts the fuel at its
// initial contents (tanks), everything else left as it is.
void initialize_substates(const AircraftModel& model, State& x);

// Actuators and engines to their steady values for `commands` at the state's flight condition.
void settle_substates(const AircraftModel& model, const Environment& env, double t,
                      const Controls& commands, State& x);

// Derivatives of every sub-state from the evaluation of the same instant.
void substate_rates(const AircraftModel& model, const State& x, const Controls& commands,
                    const Evaluation& ev, StateDerivative& xdot);

}  // namespace fdmkit
