#pragma once
// The inverse geodesic problem: distance and initial azimuth from one point to another on an
// ellipsoid (Vincenty 1975, iterated on the auxiliary sphere) or on a sphere (f = 0: the great
// circle in closed form). No allocation; used by the FCS waypoint components.
#include "fdmkit/env/geodesy.hpp"

namespace fdmkit {

struct GeodesicInverse {
  double distance_m = 0.0;
  double azimuth_rad = 0.0;  // initial azimuth at the first point, clockwise from north, (-pi, pi]
};

// lat/lon in radians. Vincenty's iteration fails to converge only for nearly antipodal points;
// it then returns its last iterate.
GeodesicInverse geodesic_inverse(double lat1, double lon1, double lat2, double lon2, const Ellipsoid& e = kWgs84);

}  // namespace fdmkit
