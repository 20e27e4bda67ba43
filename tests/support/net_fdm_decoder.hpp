#pragma once
// An independent decoder of FlightGear's native FDM v24 datagram, written from the published
// layout (FlightGear/flightgear src/Network/net_fdm.hxx: field order and types; native_fdm.cxx:
// htonl/htond, i.e. big-endian). Offsets are counted by hand below, not taken from the encoder.
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace fdmkit::testing::net_fdm {

// Byte offsets: 2 uint32, 3 doubles, then 4-byte fields.
namespace off {
constexpr std::size_t version = 0, padding = 4, longitude = 8, latitude = 16, altitude = 24;
constexpr std::size_t agl = 32, phi = 36, theta = 40, psi = 44, alpha = 48, beta = 52;
constexpr std::size_t phidot = 56, thetadot = 60, psidot = 64, vcas = 68, climb_rate = 72;
constexpr std::size_t v_north = 76, v_east = 80, v_down = 84;
constexpr std::size_t v_wind_body_north = 88, v_wind_body_east = 92, v_wind_body_down = 96;
constexpr std::size_t a_x_pilot = 100, a_y_pilot = 104, a_z_pilot = 108;
constexpr std::size_t stall_warning = 112, slip_deg = 116;
constexpr std::size_t num_engines = 120, eng_state = 124, rpm = 140, fuel_flow = 156,
                      fuel_px = 172, egt = 188, cht = 204, mp_osi = 220, tit = 236,
                      oil_temp = 252, oil_px = 268;
constexpr std::size_t num_tanks = 284, fuel_quantity = 288;
constexpr std::size_t num_wheels = 304, wow = 308, gear_pos = 320, gear_steer = 332,
                      gear_compression = 344;
constexpr std::size_t cur_time = 356, warp = 360, visibility = 364;
constexpr std::size_t elevator = 368, elevator_trim_tab = 372, left_flap = 376, right_flap = 380,
                      left_aileron = 384, right_aileron = 388, rudder = 392, nose_wheel = 396,
                      speedbrake = 400, spoilers = 404;
constexpr std::size_t end = 408;
}  // namespace off

template <class Buf>
std::uint32_t be_u32(const Buf& b, std::size_t o) {
  return (std::uint32_t{b[o]} << 24) | (std::uint32_t{b[o + 1]} << 16) |
         (std::uint32_t{b[o + 2]} << 8) | std::uint32_t{b[o + 3]};
}
template <class Buf>
float be_f32(const Buf& b, std::size_t o) {
  const std::uint32_t bits = be_u32(b, o);
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}
template <class Buf>
double be_f64(const Buf& b, std::size_t o) {
  const std::uint64_t bits = (std::uint64_t{be_u32(b, o)} << 32) | be_u32(b, o + 4);
  double d;
  std::memcpy(&d, &bits, 8);
  return d;
}
// The k-th element of a 4-byte array field.
constexpr std::size_t at(std::size_t field, int k) { return field + 4 * static_cast<std::size_t>(k); }

}  // namespace fdmkit::testing::net_fdm
