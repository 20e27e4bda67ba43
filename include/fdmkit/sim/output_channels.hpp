#pragma once
// The named output channels (CSV columns, Python arrays): snake_case SI names with units.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fdmkit/dynamics/derivatives.hpp"

namespace fdmkit {

struct OutputContext {
  const AircraftModel& model;
  const State& x;
  const Evaluation& ev;
  const Controls& u;
  double t;
  const EarthModel& earth;
  const Vec3& r_E0;   // start point, ECEF (or flat-Earth NED)
  const Mat3& R_NE0;  // start point's NED from ECEF
};

using ChannelFn = double (*)(const OutputContext&);
using IndexedFn = double (*)(const OutputContext&, int index);

// One output: a channel of every model (fn), or of one of its parts (indexed, with its index:
// a contact point, a tank, an engine).
struct Channel {
  std::string name;
  std::string description;
  ChannelFn fn = nullptr;
  IndexedFn indexed = nullptr;
  int index = 0;
  double value(const OutputContext& c) const { return fn ? fn(c) : indexed(c, index); }
};

// The channels of this model, in CSV order: those of every model, and one set per contact point,
// tank and engine it has (and for an engine only what applies to its kind).
std::vector<Channel> model_channels(const AircraftModel& model);
// Resolves names once (handles for the recorder); empty names: every channel of the model. Throws
// ModelError naming an unknown column.
std::vector<Channel> resolve_channels(const AircraftModel& model, const std::vector<std::string>& names,
                                      const std::string& file);
// Whether some aircraft has a channel of this name: one of every model's, or a part's
// (gear_normal_<i>_n, fuel_<i>_kg, engine_<i>_thrust_n, ...). For checks made before the aircraft is known.
bool is_channel_name(std::string_view name);
// A JSBSim aircraft's property as a channel, in JSBSim's units (a name with '/', as JSBSim writes
// it): its held value, or a built-in fdmkit computes from the instant. nullopt if neither.
std::optional<Channel> jsbsim_property_channel(const AircraftModel& model, const std::string& property);

}  // namespace fdmkit
