#pragma once
// Parse, compile, prepare: the step between loading a scenario and flying it. A reader (io)
// compiles what the file says and keeps a [trim] section as a request (Scenario::trim_request);
// prepare() solves it and starts the scenario from that trim. Every front end (fdmkit run, real
// time, dead reckoning, Python's load_scenario, hence batch, Monte Carlo and VecEnv) calls it, so
// they all start from the one trim. It sits in analysis because the trim solver does: a loader
// in io that solved the trim would make the readers depend on the solver.
#include "fdmkit/analysis/trim.hpp"
#include "fdmkit/sim/scenario.hpp"

namespace fdmkit {

// Solves the scenario's trim request, if it has one not yet solved, and sets the initial
// condition and base controls from it (Scenario::trim records the result). A scenario without a
// request, or one already prepared, is returned as it is. A failed trim throws TrimError naming
// the scenario's file and its [trim] section.
Scenario prepare(Scenario s);

// Sets the scenario's initial condition (attitude, velocity, rates, altitude; latitude and
// longitude stay) and base controls from a trim.
void apply_trim(Scenario& s, const TrimResult& trim);

}  // namespace fdmkit
