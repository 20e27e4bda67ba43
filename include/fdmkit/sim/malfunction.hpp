#pragma once
// Latching a malfunction (sim/engine_failure.hpp) into a state, checking that it applies to an
// aircraft, and its between-step evolution (a surge's recovery, a runaway's travel). Pure
// functions of the model and the state; nothing here allocates.
#include "fdmkit/sim/engine_failure.hpp"

namespace fdmkit {

// Why `f` does not apply to `model` (a static message saying what was expected; *key the
// parameter at fault), or nullptr when it does.
const char* malfunction_mismatch(const MalfunctionSpec& f, const AircraftModel& model, FailureParameter* key = nullptr);

// Latches f into x. `surfaces` are the surfaces' positions now (a jam holds them there, a runaway
// starts there) and `throttle` the lever now (a stuck throttle holds it). A milder engine failure
// does not replace a more severe one. False when f does not apply to the model.
bool latch_malfunction(const AircraftModel& model, const MalfunctionSpec& f, const Controls& surfaces, double throttle,
                       State& x);

// Between steps, dt after the last: a surge's deficit decays by exp(-dt / recovery time), a runaway
// surface moves runaway_rate dt towards its stop.
void advance_malfunctions(const AircraftModel& model, double dt, State& x);

}  // namespace fdmkit
