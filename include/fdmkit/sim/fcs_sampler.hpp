#pragma once
// Samples an aircraft's flight-control system once per step (between steps, like a DAVE-ML
// per-step law): the bound output channels and the pilot's controls into the signal array, one
// frame of the components, everything held in the state's discrete part. Built once per
// Simulation (the system prepared for its dt, the channels resolved); no allocation per sample.
#include <cstdint>
#include <vector>

#include "fdmkit/sim/output_channels.hpp"

namespace fdmkit {

class FcsSampler {
 public:
  FcsSampler(const AircraftModel& model, double dt);
  // The FCS's initial signals and states into x.
  void reset(State& x) const;
  // Sets every command to the pilot's control (before the first frame: what the engines and
  // actuators settle to at the start).
  void hold_pilot(const Controls& pilot, State& x) const;
  // One frame at the state ctx.x (ctx.ev evaluated there), with the pilot's controls; writes x.
  void sample(const OutputContext& ctx, const Controls& pilot, State& x, std::uint64_t step) const;

 private:
  const AircraftModel& model_;
  FcsSystem system_;
  std::vector<Channel> channels_;
  std::vector<int> slots_;
  double dt_;
};

}  // namespace fdmkit
