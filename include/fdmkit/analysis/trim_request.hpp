#pragma once
// What a trim is asked for: the flight condition and the controls held fixed. Kept apart from
// trim.hpp so that a Scenario can carry its [trim] request without the solver's headers.
#include <optional>
#include <string_view>
#include <vector>

#include "fdmkit/analysis/airspeed.hpp"
#include "fdmkit/dynamics/controls.hpp"

namespace fdmkit {

enum class TrimKind { StraightLevel, Climb, LevelTurn, Pullup, SteadySideslip, OnGround };

std::string_view trim_kind_name(TrimKind k);  // "straight_level", "climb", ...
std::optional<TrimKind> trim_kind_from_name(std::string_view name);

struct TrimRequest {
  TrimKind kind = TrimKind::StraightLevel;
  AirspeedKind airspeed_kind = AirspeedKind::Tas;
  double airspeed = 0.0;                  // m/s (TAS, CAS or EAS) or the Mach number
  std::optional<double> alt_msl_m;        // unset: the scenario's initial altitude (0 for trim())
  std::optional<double> heading_rad;      // body heading psi; unset: the scenario's initial psi
  double lat_rad = 0.0, lon_rad = 0.0;    // trim point (local gravity and tangent plane)
  std::optional<double> flight_path_rad;  // climb: air-relative flight-path angle, or
  std::optional<double> climb_rate_mps;   //        climb rate (negative: descent)
  std::optional<double> bank_rad;         // level_turn: bank angle, or
  std::optional<double> turn_rate_radps;  //             turn rate (positive to the right)
  double load_factor = 1.0;               // pullup: normal load factor at the bottom of the pull-up
  double beta_rad = 0.0;                  // steady_sideslip
  Controls controls{};                    // channels not solved for (flap, gear ...) and fixed ones
  std::vector<Control> fixed;             // trim controls held at `controls` (throttle: gamma free)
};

}  // namespace fdmkit
