#include "fdmkit/analysis/performance/data_range.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "fdmkit/model/dave_program.hpp"

namespace fdmkit::performance {
namespace {

// Narrows `r` to [lo, hi] (SI) of one source, naming the sources that set its ends.
void narrow(std::optional<AltitudeDataRange>& r, double lo, double hi, const std::string& what) {
  if (!(hi > lo)) return;  // one breakpoint: no altitude dependence to run out of
  if (!r) {
    r = AltitudeDataRange{lo, hi, what};
    return;
  }
  if (lo > r->lo_m || hi < r->hi_m) {
    r->lo_m = std::max(r->lo_m, lo);
    r->hi_m = std::min(r->hi_m, hi);
    if (r->source.find(what) == std::string::npos) r->source += ", " + what;
  }
}

void from_dave(std::optional<AltitudeDataRange>& r, const std::optional<DaveBlock>& b, const char* role) {
  if (!b || !b->program) return;
  for (const DaveInputBinding& in : b->inputs) {
    if (in.source != DaveSource::AltMsl || in.scale == 0.0) continue;
    for (const auto& t : b->program->tables())
      for (const auto& d : t.dims)
        if (d.slot == in.slot && d.breakpoints.size() > 1)
          narrow(r, std::min(d.breakpoints.front(), d.breakpoints.back()) / in.scale,
                 std::max(d.breakpoints.front(), d.breakpoints.back()) / in.scale,
                 fmt::format("the DAVE-ML {} tables", role));
  }
}

}  // namespace

std::optional<AltitudeDataRange> altitude_data_range(const AircraftModel& m) {
  std::optional<AltitudeDataRange> r;
  for (const AeroTerm& term : m.aero.terms) {
    if (term.table < 0) continue;
    const Table& t = m.aero.tables[static_cast<std::size_t>(term.table)];
    for (int d = 0; d < t.dims(); ++d)
      if (term.inputs[d] == AeroVar::AltMsl && term.input_scale[d] != 0.0)
        narrow(r, t.breakpoints(d).front() / term.input_scale[d], t.breakpoints(d).back() / term.input_scale[d],
               "the aerodynamic tables");
  }
  for (const Engine& e : m.engines) {
    if (e.type == EngineType::Turbofan && e.jet.military_thrust.dims() == 2)
      narrow(r, e.jet.military_thrust.breakpoints(0).front(), e.jet.military_thrust.breakpoints(0).back(),
             "engine '" + e.name + "' thrust table");
    if (e.type == EngineType::PistonPropeller && e.piston.power_frac.dims() == 2)
      narrow(r, e.piston.power_frac.breakpoints(0).front(), e.piston.power_frac.breakpoints(0).back(),
             "engine '" + e.name + "' power table");
  }
  if (m.daveml) {
    from_dave(r, m.daveml->aero, "aero");
    from_dave(r, m.daveml->propulsion, "propulsion");
  }
  return r;
}

}  // namespace fdmkit::performance
