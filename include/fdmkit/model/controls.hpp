#pragma once
// Pilot or autopilot inputs. Surfaces in radians (positive by the usual sign conventions:
// trailing edge down elevator gives nose down, right aileron up... as documented in
// docs/aircraft-format.md), throttle and other levers as fractions in [0, 1].
#include <array>
#include <optional>
#include <string_view>

namespace fdmkit {

enum class Control : int {
  Elevator,
  Aileron,
  Rudder,
  Throttle,
  Flap,
  Speedbrake,
  Gear,
  Brake,
  Steering,
  ElevatorTrim,
  BrakeLeft,   // differential brakes, added to Brake for the gear of that brake group
  BrakeRight,
  AileronTrim,  // trim inputs, added to their surface's command
  RudderTrim,
  Reverser,     // thrust-reverser lever, 1 = deployed
  Count
};
inline constexpr int kControlCount = static_cast<int>(Control::Count);

// Boundary names of the channels (scenario files, CSV, Python), with their units.
inline constexpr std::array<std::string_view, kControlCount> kControlNames{
    "elevator_rad", "aileron_rad", "rudder_rad", "throttle_frac", "flap_rad",
    "speedbrake_frac", "gear_frac", "brake_frac", "steering_rad", "elevator_trim_rad",
    "brake_left_frac", "brake_right_frac", "aileron_trim_rad", "rudder_trim_rad", "reverser_frac"};
static_assert(kControlCount <= 16, "one actuator state per channel at most (StateLayout::kChannels)");

std::optional<Control> control_from_name(std::string_view name);

struct Controls {
  std::array<double, kControlCount> u{};
  double& operator[](Control c) { return u[static_cast<int>(c)]; }
  double operator[](Control c) const { return u[static_cast<int>(c)]; }
};

}  // namespace fdmkit
