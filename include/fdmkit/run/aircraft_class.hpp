#pragma once
// The class of an aircraft, for the picture the live and file views draw of it (docs/view.md): a
// crude rule on its mass and span, not a certification category.
//   span < 1 m: "sphere" (a body, not a wing: the NESC sphere and brick)
//   mass < 150 kg: "uav"; mass <= 5700 kg: "light" (the 12,500 lb light-aircraft limit)
//   mass < 30000 kg and span < 20 m: "fighter"; otherwise "airliner"
#include "fdmkit/model/aircraft_model.hpp"

namespace fdmkit {

const char* aircraft_class(const AircraftModel& model);

}  // namespace fdmkit
