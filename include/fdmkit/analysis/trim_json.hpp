#pragma once
// JSON form of a trim: request, air data, attitude, controls, forces, residuals and the initial
// condition it gives, every key with its unit.
#include <string>

#include <nlohmann/json.hpp>

#include "fdmkit/analysis/trim.hpp"

namespace fdmkit {

std::string airspeed_kind_name(AirspeedKind k);  // "tas_mps", "cas_mps", "eas_mps", "mach"
nlohmann::json trim_to_json(const TrimResult& t);

}  // namespace fdmkit
