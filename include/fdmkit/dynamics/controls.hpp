#pragma once
// Forwarding header: the control channels are part of the model's vocabulary, model/controls.hpp.
#include "fdmkit/model/controls.hpp"
