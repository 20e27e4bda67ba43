// Vincenty's inverse formula (T. Vincenty, "Direct and inverse solutions of geodesics on the
// ellipsoid with application of nested equations", Survey Review 23(176), 1975), and the great
// circle for a sphere.
#include "fdmkit/env/geodesic_inverse.hpp"

#include <cmath>

namespace fdmkit {

GeodesicInverse geodesic_inverse(double lat1, double lon1, double lat2, double lon2, const Ellipsoid& e) {
  GeodesicInverse r;
  const double L = std::remainder(lon2 - lon1, 2.0 * M_PI);
  if (e.f == 0.0) {
    // Haversine distance and the great circle's initial course.
    const double dlat = lat2 - lat1;
    const double h = std::sin(dlat / 2) * std::sin(dlat / 2) +
                     std::cos(lat1) * std::cos(lat2) * std::sin(L / 2) * std::sin(L / 2);
    r.distance_m = 2.0 * e.a * std::asin(std::min(1.0, std::sqrt(h)));
    r.azimuth_rad = std::atan2(std::sin(L) * std::cos(lat2),
                               std::cos(lat1) * std::sin(lat2) - std::sin(lat1) * std::cos(lat2) * std::cos(L));
    return r;
  }
  const double f = e.f, a = e.a, b = e.b();
  const double U1 = std::atan((1 - f) * std::tan(lat1)), U2 = std::atan((1 - f) * std::tan(lat2));
  const double sU1 = std::sin(U1), cU1 = std::cos(U1), sU2 = std::sin(U2), cU2 = std::cos(U2);
  double lambda = L, sin_sigma = 0, cos_sigma = 1, sigma = 0, cos2_alpha = 1, cos_2sm = 0;
  for (int it = 0; it < 200; ++it) {
    const double sl = std::sin(lambda), cl = std::cos(lambda);
    sin_sigma = std::hypot(cU2 * sl, cU1 * sU2 - sU1 * cU2 * cl);
    if (sin_sigma == 0.0) return r;  // the same point
    cos_sigma = sU1 * sU2 + cU1 * cU2 * cl;
    sigma = std::atan2(sin_sigma, cos_sigma);
    const double sin_alpha = cU1 * cU2 * sl / sin_sigma;
    cos2_alpha = 1 - sin_alpha * sin_alpha;
    cos_2sm = cos2_alpha != 0.0 ? cos_sigma - 2 * sU1 * sU2 / cos2_alpha : 0.0;  // equatorial line
    const double C = f / 16 * cos2_alpha * (4 + f * (4 - 3 * cos2_alpha));
    const double prev = lambda;
    lambda = L + (1 - C) * f * sin_alpha *
                     (sigma + C * sin_sigma * (cos_2sm + C * cos_sigma * (-1 + 2 * cos_2sm * cos_2sm)));
    if (std::abs(lambda - prev) < 1e-13) break;
  }
  const double u2 = cos2_alpha * (a * a - b * b) / (b * b);
  const double A = 1 + u2 / 16384 * (4096 + u2 * (-768 + u2 * (320 - 175 * u2)));
  const double B = u2 / 1024 * (256 + u2 * (-128 + u2 * (74 - 47 * u2)));
  const double ds = B * sin_sigma *
                    (cos_2sm + B / 4 * (cos_sigma * (-1 + 2 * cos_2sm * cos_2sm) -
                                        B / 6 * cos_2sm * (-3 + 4 * sin_sigma * sin_sigma) * (-3 + 4 * cos_2sm * cos_2sm)));
  r.distance_m = b * A * (sigma - ds);
  r.azimuth_rad = std::atan2(cU2 * std::sin(lambda), cU1 * sU2 - sU1 * cU2 * std::cos(lambda));
  return r;
}

}  // namespace fdmkit
