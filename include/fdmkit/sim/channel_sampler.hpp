#pragma once
// The output channels of a running Simulation, measured from its start point exactly as
// run_scenario logs them (CSV), so the Python bindings and batch runs report the same numbers.
#include <vector>

#include "fdmkit/sim/output_channels.hpp"
#include "fdmkit/sim/simulation.hpp"

namespace fdmkit {

// The origin of the displacement channels (x_north_m, y_east_m): the start point.
struct StartPoint {
  Vec3 r_E0 = Vec3::Zero();         // ECEF (flat Earth: I = NED of the origin)
  Mat3 R_NE0 = Mat3::Identity();    // start point's NED from ECEF
};

// The start point at the simulation's current state.
StartPoint start_point(const Simulation& sim);

// Writes channels.size() values at the simulation's current time. Allocation-free.
// `channels` from resolve_channels() for the simulation's model.
void sample_channels(const std::vector<Channel>& channels, const Simulation& sim,
                     const StartPoint& start, double* out);

// The same for a state, controls and time not (or no longer) held by a Simulation, e.g. the
// state before the last step when a run ends at the ground.
void sample_channels_at(const std::vector<Channel>& channels, const AircraftModel& model,
                        const Environment& env, const State& x, const Controls& u, double t,
                        const StartPoint& start, double* out);

}  // namespace fdmkit
