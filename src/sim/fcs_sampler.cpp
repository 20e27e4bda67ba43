#include "fdmkit/sim/fcs_sampler.hpp"

#include "fdmkit/dynamics/fcs_run.hpp"

namespace fdmkit {

FcsSampler::FcsSampler(const AircraftModel& model, double dt) : model_(model), system_(model.fcs->system), dt_(dt) {
  fcs_prepare(system_, dt);
  std::vector<std::string> names;
  for (const FcsChannelSource& src : model.fcs->sources) {
    names.push_back(src.channel);
    slots_.push_back(src.slot);
  }
  if (!names.empty()) channels_ = resolve_channels(model, names, model.fcs->source_file);
}

void FcsSampler::reset(State& x) const {
  const StateLayout& l = model_.layout;
  fcs_reset(system_, x.d.data() + l.fcs_signals, x.d.data() + l.fcs_states);
}

void FcsSampler::hold_pilot(const Controls& pilot, State& x) const {
  double* s = x.d.data() + model_.layout.fcs_signals;
  for (const FcsControlBinding& b : model_.fcs->commands) s[b.slot] = pilot.u[static_cast<std::size_t>(b.control)] / b.scale;
}

void FcsSampler::sample(const OutputContext& ctx, const Controls& pilot, State& x, std::uint64_t step) const {
  const StateLayout& l = model_.layout;
  double* s = x.d.data() + l.fcs_signals;
  for (std::size_t k = 0; k < channels_.size(); ++k) s[slots_[k]] = channels_[k].value(ctx);
  for (const FcsControlBinding& b : model_.fcs->pilot) s[b.slot] = b.scale * pilot.u[static_cast<std::size_t>(b.control)];
  fcs_run(system_, s, x.d.data() + l.fcs_states, dt_, step);
}

}  // namespace fdmkit
