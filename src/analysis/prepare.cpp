#include "fdmkit/analysis/prepare.hpp"

#include <memory>
#include <utility>

namespace fdmkit {

Scenario prepare(Scenario s) {
  if (!s.trim_request || s.trim) return s;
  TrimResult r;
  try {
    r = trim_scenario(s, *s.trim_request);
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
