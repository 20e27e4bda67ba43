#pragma once
// Forwarding header: the error types live in the lowest layer, base/error.hpp.
#include "fdmkit/base/error.hpp"
