#pragma once
// Point-mass performance analysis, everything at once (see each header for its part).
#include "fdmkit/analysis/performance/climb.hpp"
#include "fdmkit/analysis/performance/glide.hpp"
#include "fdmkit/analysis/performance/manoeuvre.hpp"
#include "fdmkit/analysis/performance/performance_model.hpp"
#include "fdmkit/analysis/performance/point_mass.hpp"
#include "fdmkit/analysis/performance/range_endurance.hpp"
#include "fdmkit/analysis/performance/stall.hpp"
#include "fdmkit/analysis/performance/steady_flight.hpp"
#include "fdmkit/analysis/performance/vn_diagram.hpp"
