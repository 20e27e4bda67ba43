#include "fdmkit/sim/channel_sampler.hpp"

namespace fdmkit {

// Mirrors the start-point references of run_scenario (src/sim/run.cpp).
StartPoint start_point(const Simulation& sim) {
  const EarthModel& earth = sim.environment().earth;
  const State& x = sim.state();
  StartPoint p;
  if (earth.shape == EarthShape::Flat) {
    p.r_E0 = x.r_I();
  } else {
    const Evaluation& ev = sim.evaluation_now();
    p.r_E0 = earth.R_IE(sim.time()).transpose() * x.r_I();
    p.R_NE0 = R_EN(ev.geodetic.lat, ev.geodetic.lon).transpose();
  }
  return p;
}

void sample_channels(const std::vector<Channel>& channels, const Simulation& sim,
                     const StartPoint& start, double* out) {
  const Evaluation& ev = sim.evaluation_now();
  const Controls u = sim.controls();
  const OutputContext ctx{sim.model(), sim.state(), ev, u, sim.time(), sim.environment().earth, start.r_E0,
                          start.R_NE0};
  for (std::size_t i = 0; i < channels.size(); ++i) out[i] = channels[i].value(ctx);
}

// Same evaluation as Simulation::evaluate_now (a fresh workspace), so the numbers agree.
void sample_channels_at(const std::vector<Channel>& channels, const AircraftModel& model,
                        const Environment& env, const State& x, const Controls& u, double t,
                        const StartPoint& start, double* out) {
  Evaluation ev;
  Workspace scratch;
  evaluate(model, env, x, u, t, scratch, ev);
  const OutputContext ctx{model, x, ev, u, t, env.earth, start.r_E0, start.R_NE0};
  for (std::size_t i = 0; i < channels.size(); ++i) out[i] = channels[i].value(ctx);
}

}  // namespace fdmkit
