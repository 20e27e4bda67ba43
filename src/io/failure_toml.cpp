// [[failure]]: an engine failure and its trigger (docs/scenario-format.md).
#include "failure_toml.hpp"

#include "fdmkit/sim/output_channels.hpp"

namespace fdmkit {
namespace {

EngineFailureSpec parse_failure(TomlSection& sec, const AircraftModel& m) {
  EngineFailureSpec f;
  const int n = static_cast<int>(m.engines.size());
  if (sec.has("engine_name")) {
    const std::string name = sec.require_string("engine_name");
    f.engine = -1;
    for (int i = 0; i < n; ++i)
      if (m.engines[static_cast<std::size_t>(i)].name == name) f.engine = i;
    if (f.engine < 0) sec.fail("engine_name", "no [[engine]] named '" + name + "' in the aircraft");
    if (sec.has("engine")) sec.fail("engine", "give the engine by index or by engine_name, not both");
  } else {
    const auto idx = sec.number("engine");
    if (!idx) sec.fail_missing("engine", "missing required key (the engine's index, 0 = the first [[engine]], or engine_name)");
    if (!(*idx >= 0 && *idx < n && *idx == static_cast<double>(static_cast<int>(*idx))))
      sec.fail("engine", "expected an engine index 0 .. " + std::to_string(n - 1) + " (the aircraft has " +
                             std::to_string(n) + " engines)");
    f.engine = static_cast<int>(*idx);
  }
  const std::string kind = sec.require_string("kind");
  if (kind == "engine_out") f.kind = EngineFailure::EngineOut;
  else if (kind == "flameout") f.kind = EngineFailure::Flameout;
  else if (kind == "stuck_throttle") f.kind = EngineFailure::StuckThrottle;
  else sec.fail("kind", "unknown failure '" + kind + "'; expected engine_out, flameout or stuck_throttle");
  const bool at = sec.has_quantity("at_time"), when = sec.has("when");
  if (at == when) sec.fail(at ? "when" : "at_time_s", "give exactly one trigger: at_time_s, or when with above or below");
  if (at) {
    f.trigger = FailureTrigger::AtTime;
    f.time = sec.require_quantity("at_time", Dim::Time);
    if (!(f.time >= 0.0)) sec.fail(sec.quantity_key("at_time", Dim::Time), "expected a time >= 0");
  } else {
    f.channel_name = sec.require_string("when");
    bool found = false;
    for (const Channel& c : model_channels(m))
      if (c.name == f.channel_name) {
        f.channel = c;
        found = true;
      }
    if (!found) sec.fail("when", "unknown output channel '" + f.channel_name + "' for this aircraft (docs/scenario-format.md lists them)");
    const bool above = sec.has("above"), below = sec.has("below");
    if (above == below) sec.fail("above", "a 'when' trigger needs exactly one of above = <value> or below = <value>");
    f.trigger = above ? FailureTrigger::Above : FailureTrigger::Below;
    f.value = sec.require_number(above ? "above" : "below");
  }
  sec.string("description");
  sec.reject_unknown();
  return f;
}

}  // namespace

std::vector<EngineFailureSpec> parse_failures(TomlSection& root, const AircraftModel& aircraft) {
  std::vector<EngineFailureSpec> out;
  for (auto& sec : root.sections("failure")) out.push_back(parse_failure(sec, aircraft));
  return out;
}

}  // namespace fdmkit
