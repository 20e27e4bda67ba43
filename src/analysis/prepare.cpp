#include "fdmkit/analysis/prepare.hpp"

#include <memory>
#include <utility>

namespace fdmkit {

Scenario prepare(Scenario s) {
  if (!s.trim_request || s.trim) return s;
  TrimResult r;
  try {
    // The trim is solved without the flight-control system (its held commands would replace the
    // trim's controls); the FCS then starts from the trimmed state and controls.
    if (s.aircraft && s.aircraft->fcs) {
      auto bare = std::make_shared<AircraftModel>(*s.aircraft);
      bare->fcs.reset();
      assign_state_layout(*bare);
      Scenario open_loop = s;
      open_loop.aircraft = bare;
      r = trim_scenario(open_loop, *s.trim_request);
    } else {
      r = trim_scenario(s, *s.trim_request);
    }
  } catch (const TrimError& e) {
    throw TrimError(e.result(), s.source_file + ": [trim]");
  }
  apply_trim(s, r);
  s.trim = std::make_shared<const TrimResult>(std::move(r));
  return s;
}

void apply_trim(Scenario& s, const TrimResult& t) {
  s.initial.position.alt = t.initial.position.alt;
  s.initial.attitude_N = t.initial.attitude_N;
  s.initial.v_EB_N = t.initial.v_EB_N;
  s.initial.w_B = t.initial.w_B;
  s.initial.rates_frame = t.initial.rates_frame;
  s.base_controls = t.controls;
}

}  // namespace fdmkit
