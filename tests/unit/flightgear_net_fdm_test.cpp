// FlightGear native FDM v24 datagrams, checked with the independent decoder of
// tests/support/net_fdm_decoder.hpp (written from the published layout, offsets counted by hand,
// not taken from the encoder); unit factors are the exact definitions, typed in again.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <vector>

#include "fdmkit/io/error.hpp"
#include "fdmkit/io/flightgear.hpp"
#include "fdmkit/io/udp_socket.hpp"
#include "support/net_fdm_decoder.hpp"

namespace {

using fdmkit::io::FlightGearFrame;
using fdmkit::io::encode_net_fdm;

using namespace fdmkit::testing::net_fdm;

constexpr double kFt = 0.3048;             // m
constexpr double kKt = 1852.0 / 3600.0;    // m/s
constexpr double kPi = std::numbers::pi;

// Float fields hold 24-bit mantissas: compare relative to the value.
void expect_float_near(float got, double want) {
  EXPECT_NEAR(got, want, 2e-7 * std::max(1.0, std::abs(want))) << "want " << want;
}

FlightGearFrame known_state() {
  FlightGearFrame f;
  f.lat_rad = 37.6188 * kPi / 180.0;    // near San Francisco airport
  f.lon_rad = -122.375 * kPi / 180.0;
  f.alt_msl_m = 1523.25;
  f.agl_m = 1519.5;
  f.phi_rad = 0.1;
  f.theta_rad = 0.05;
  f.psi_rad = 2.5;
  f.alpha_rad = 0.04;
  f.beta_rad = -0.01;
  f.vcas_mps = 60.0;
  f.v_EB_N_mps = {40.0, -30.0, -2.5};
  f.v_AB_B_mps = {52.0, 1.5, 2.0};
  f.f_pilot_B_mps2 = {0.5, -0.2, -9.9};
  f.stall_warning = 0.25;
  f.slip_deg = -1.5;
  return f;
}

TEST(FlightGearNetFdm, SizeAndVersionAtOffsetZeroBigEndian) {
  const auto buf = encode_net_fdm(FlightGearFrame{});
  ASSERT_EQ(buf.size(), 408u);
  EXPECT_EQ(buf[0], 0x00);
  EXPECT_EQ(buf[1], 0x00);
  EXPECT_EQ(buf[2], 0x00);
  EXPECT_EQ(buf[3], 24);  // 0x18: the version's low byte comes last in network order
  EXPECT_EQ(be_u32(buf, off::padding), 0u);
}

TEST(FlightGearNetFdm, ByteOrderOfDoublesAndFloats) {
  FlightGearFrame f;
  f.alt_msl_m = 1.0;  // IEEE double 1.0 = 3F F0 00 00 00 00 00 00
  f.phi_rad = 1.0;    // IEEE float 1.0 = 3F 80 00 00
  f.agl_m = -2.0;     // IEEE float -2.0 = C0 00 00 00
  const auto buf = encode_net_fdm(f);
  const std::uint8_t alt[8] = {0x3F, 0xF0, 0, 0, 0, 0, 0, 0};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(buf[off::altitude + i], alt[i]) << i;
  const std::uint8_t phi[4] = {0x3F, 0x80, 0, 0};
  const std::uint8_t agl[4] = {0xC0, 0x00, 0, 0};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(buf[off::phi + i], phi[i]) << i;
    EXPECT_EQ(buf[off::agl + i], agl[i]) << i;
  }
}

TEST(FlightGearNetFdm, KnownStateDecodesInFlightGearUnits) {
  const FlightGearFrame f = known_state();
  const auto b = encode_net_fdm(f);
  EXPECT_EQ(be_f64(b, off::latitude), f.lat_rad);  // doubles carry the position exactly
  EXPECT_EQ(be_f64(b, off::longitude), f.lon_rad);
  EXPECT_EQ(be_f64(b, off::altitude), f.alt_msl_m);
  expect_float_near(be_f32(b, off::agl), 1519.5);
  expect_float_near(be_f32(b, off::phi), 0.1);
  expect_float_near(be_f32(b, off::theta), 0.05);
  expect_float_near(be_f32(b, off::psi), 2.5);
  expect_float_near(be_f32(b, off::alpha), 0.04);
  expect_float_near(be_f32(b, off::beta), -0.01);
  expect_float_near(be_f32(b, off::vcas), 60.0 / kKt);
  expect_float_near(be_f32(b, off::climb_rate), 2.5 / kFt);
  expect_float_near(be_f32(b, off::v_north), 40.0 / kFt);
  expect_float_near(be_f32(b, off::v_east), -30.0 / kFt);
  expect_float_near(be_f32(b, off::v_down), -2.5 / kFt);
  expect_float_near(be_f32(b, off::v_wind_body_north), 52.0 / kFt);
  expect_float_near(be_f32(b, off::v_wind_body_east), 1.5 / kFt);
  expect_float_near(be_f32(b, off::v_wind_body_down), 2.0 / kFt);
  expect_float_near(be_f32(b, off::a_x_pilot), 0.5 / kFt);
  expect_float_near(be_f32(b, off::a_y_pilot), -0.2 / kFt);
  expect_float_near(be_f32(b, off::a_z_pilot), -9.9 / kFt);
  EXPECT_EQ(be_f32(b, off::stall_warning), 0.25f);
  EXPECT_EQ(be_f32(b, off::slip_deg), -1.5f);
  // Nothing set beyond the kinematics: the tail is zero.
  EXPECT_EQ(be_u32(b, off::num_engines), 0u);
  EXPECT_EQ(be_f32(b, off::spoilers), 0.0f);
}

TEST(FlightGearNetFdm, BodyRatesBecomeEulerRates) {
  FlightGearFrame f;
  f.w_EB_B_radps = {0.1, -0.2, 0.3};  // wings level: Euler rates equal p, q, r
  auto b = encode_net_fdm(f);
  expect_float_near(be_f32(b, off::phidot), 0.1);
  expect_float_near(be_f32(b, off::thetadot), -0.2);
  expect_float_near(be_f32(b, off::psidot), 0.3);

  // A steady turn at rate w about the vertical, banked and pitched: the body sees
  // p = -w sin(theta), q = w sin(phi) cos(theta), r = w cos(phi) cos(theta); Euler rates (0, 0, w).
  const double w = 0.15, phi = 0.5, theta = 0.2;
  f.phi_rad = phi;
  f.theta_rad = theta;
  f.w_EB_B_radps = {-w * std::sin(theta), w * std::sin(phi) * std::cos(theta),
                    w * std::cos(phi) * std::cos(theta)};
  b = encode_net_fdm(f);
  EXPECT_NEAR(be_f32(b, off::phidot), 0.0, 1e-7);
  EXPECT_NEAR(be_f32(b, off::thetadot), 0.0, 1e-7);
  expect_float_near(be_f32(b, off::psidot), w);

  f.theta_rad = kPi / 2;  // straight up: singular, but the datagram stays finite
  b = encode_net_fdm(f);
  EXPECT_TRUE(std::isfinite(be_f32(b, off::phidot)));
  EXPECT_TRUE(std::isfinite(be_f32(b, off::psidot)));
}

TEST(FlightGearNetFdm, EnginesTanksGearSurfacesAndTime) {
  FlightGearFrame f;
  f.num_engines = 7;  // more than the protocol holds: clamped, FlightGear loops over it
  f.engines[1].state = fdmkit::io::NetFdmEngineState::Running;
  f.engines[1].shaft_speed_radps = 2500.0 * 2.0 * kPi / 60.0;  // 2500 rpm
  f.engines[1].fuel_flow_m3ps = 10.0 * 231.0 * std::pow(0.0254, 3) / 3600.0;  // 10 US gal/h
  f.engines[1].fuel_pressure_pa = 0.45359237 * 9.80665 / (0.0254 * 0.0254);   // 1 psi
  f.engines[1].egt_k = 373.15;        // 212 F
  f.engines[1].cht_k = 273.15;        // 32 F
  f.engines[1].oil_temp_k = 233.15;   // -40 F
  f.engines[1].tit_k = 255.3722222222222;  // 0 F
  f.engines[1].manifold_pressure_pa = 101325.0;  // 29.921 inHg (standard sea level)
  f.engines[1].oil_pressure_pa = 2.0 * 0.45359237 * 9.80665 / (0.0254 * 0.0254);
  f.num_tanks = 2;
  f.fuel_quantity_m3 = {0.0, 231.0 * std::pow(0.0254, 3) * 20.0, 0.0, 0.0};  // 20 US gal
  f.num_wheels = 3;
  f.wheels[2] = {true, 1.0, -0.25, 0.4};
  f.cur_time_unix_s = 1700000000u;
  f.warp_s = -3600;
  f.visibility_m = 20000.0;
  f.elevator_norm = -0.3;
  f.elevator_trim_tab_norm = 0.05;
  f.left_flap_norm = 0.5;
  f.right_flap_norm = 0.5;
  f.left_aileron_norm = 0.2;
  f.right_aileron_norm = -0.2;
  f.rudder_norm = 0.1;
  f.nose_wheel_norm = 0.15;
  f.speedbrake_norm = 0.75;
  f.spoilers_norm = 1.0;
  const auto b = encode_net_fdm(f);

  EXPECT_EQ(be_u32(b, off::num_engines), 4u);
  EXPECT_EQ(be_u32(b, at(off::eng_state, 0)), 0u);
  EXPECT_EQ(be_u32(b, at(off::eng_state, 1)), 2u);
  expect_float_near(be_f32(b, at(off::rpm, 1)), 2500.0);
  expect_float_near(be_f32(b, at(off::fuel_flow, 1)), 10.0);
  expect_float_near(be_f32(b, at(off::fuel_px, 1)), 1.0);
  EXPECT_NEAR(be_f32(b, at(off::egt, 1)), 212.0, 1e-4);
  EXPECT_NEAR(be_f32(b, at(off::cht, 1)), 32.0, 1e-4);
  EXPECT_NEAR(be_f32(b, at(off::oil_temp, 1)), -40.0, 1e-4);
  EXPECT_NEAR(be_f32(b, at(off::tit, 1)), 0.0, 1e-4);
  EXPECT_NEAR(be_f32(b, at(off::mp_osi, 1)), 29.921, 1e-3);
  expect_float_near(be_f32(b, at(off::oil_px, 1)), 2.0);
  EXPECT_EQ(be_u32(b, off::num_tanks), 2u);
  expect_float_near(be_f32(b, at(off::fuel_quantity, 1)), 20.0);
  EXPECT_EQ(be_u32(b, off::num_wheels), 3u);
  EXPECT_EQ(be_u32(b, at(off::wow, 0)), 0u);
  EXPECT_EQ(be_u32(b, at(off::wow, 2)), 1u);
  EXPECT_EQ(be_f32(b, at(off::gear_pos, 2)), 1.0f);
  EXPECT_EQ(be_f32(b, at(off::gear_steer, 2)), -0.25f);
  EXPECT_EQ(be_f32(b, at(off::gear_compression, 2)), 0.4f);
  EXPECT_EQ(be_u32(b, off::cur_time), 1700000000u);
  EXPECT_EQ(static_cast<std::int32_t>(be_u32(b, off::warp)), -3600);
  EXPECT_EQ(be_f32(b, off::visibility), 20000.0f);
  EXPECT_EQ(be_f32(b, off::elevator), -0.3f);
  EXPECT_EQ(be_f32(b, off::elevator_trim_tab), 0.05f);
  EXPECT_EQ(be_f32(b, off::left_flap), 0.5f);
  EXPECT_EQ(be_f32(b, off::right_flap), 0.5f);
  EXPECT_EQ(be_f32(b, off::left_aileron), 0.2f);
  EXPECT_EQ(be_f32(b, off::right_aileron), -0.2f);
  EXPECT_EQ(be_f32(b, off::rudder), 0.1f);
  EXPECT_EQ(be_f32(b, off::nose_wheel), 0.15f);
  EXPECT_EQ(be_f32(b, off::speedbrake), 0.75f);
  EXPECT_EQ(be_f32(b, off::spoilers), 1.0f);
  static_assert(off::end == fdmkit::io::kNetFdmSize);
}

TEST(FlightGearNetFdm, DefaultAglAsksFlightGearToComputeIt) {
  // FlightGear's reader uses agl only if it is > -9000 m, else computes it from scenery.
  EXPECT_LT(be_f32(encode_net_fdm(FlightGearFrame{}), off::agl), -9000.0f);
}

TEST(FlightGearNetFdm, LoopbackUdpDatagramDecodes) {
  fdmkit::io::UdpReceiver rx(0);  // ephemeral port on 127.0.0.1
  ASSERT_NE(rx.port(), 0);
  fdmkit::io::UdpSender tx("127.0.0.1", rx.port());
  const FlightGearFrame f = known_state();
  ASSERT_TRUE(tx.send(encode_net_fdm(f)));
  EXPECT_EQ(tx.stats().sent, 1u);

  std::vector<std::uint8_t> buf(2048);
  const auto r = rx.receive(buf.data(), buf.size(), std::chrono::seconds(5));
  ASSERT_EQ(r.status, fdmkit::io::UdpReceiveStatus::Ok);
  ASSERT_EQ(r.size, 408u);
  EXPECT_EQ(r.from_ipv4, 0x7f000001u);
  EXPECT_EQ(be_u32(buf, off::version), 24u);
  EXPECT_EQ(be_f64(buf, off::latitude), f.lat_rad);
  EXPECT_EQ(be_f64(buf, off::longitude), f.lon_rad);
  EXPECT_EQ(be_f64(buf, off::altitude), f.alt_msl_m);
  expect_float_near(be_f32(buf, off::psi), f.psi_rad);
  expect_float_near(be_f32(buf, off::v_north), 40.0 / kFt);
}

TEST(UdpSocket, ReceiveTimesOutAndReportsTruncation) {
  fdmkit::io::UdpReceiver rx(0);
  std::uint8_t small[100];
  EXPECT_EQ(rx.receive(small, sizeof small, std::chrono::milliseconds(5)).status,
            fdmkit::io::UdpReceiveStatus::Timeout);
  EXPECT_EQ(rx.receive(small, sizeof small, std::chrono::nanoseconds(0)).status,
            fdmkit::io::UdpReceiveStatus::Timeout);

  fdmkit::io::UdpSender tx("127.0.0.1", rx.port());
  const std::vector<std::uint8_t> big(600, 0xAB);
  ASSERT_TRUE(tx.send(big.data(), big.size()));
  const auto r = rx.receive(small, sizeof small, std::chrono::seconds(5));
  EXPECT_EQ(r.status, fdmkit::io::UdpReceiveStatus::Truncated);
  EXPECT_EQ(r.size, 600u);
  EXPECT_EQ(small[99], 0xAB);
}

TEST(UdpSocket, SendingToNobodyIsCountedNotThrown) {
  std::uint16_t port;
  {
    fdmkit::io::UdpReceiver probe(0);  // take a free port, then close it
    port = probe.port();
  }
  fdmkit::io::UdpSender tx("127.0.0.1", port);
  const std::uint8_t byte = 1;
  for (int i = 0; i < 3; ++i) tx.send(&byte, 1);
  const auto& s = tx.stats();
  EXPECT_EQ(s.sent + s.refused + s.would_block + s.errors, 3u);

  fdmkit::io::UdpSender closed;
  EXPECT_FALSE(closed.send(&byte, 1));
  EXPECT_EQ(closed.stats().errors, 1u);
}

TEST(UdpSocket, EndpointParsing) {
  const auto e = fdmkit::io::parse_udp_endpoint("127.0.0.1:5550", "flightgear");
  EXPECT_EQ(e.host, "127.0.0.1");
  EXPECT_EQ(e.port, 5550);
  EXPECT_EQ(fdmkit::io::parse_udp_endpoint("localhost:65535", "k").port, 65535);
  for (const char* bad : {"127.0.0.1", ":5550", "host:", "host:0", "host:65536", "host:55a0",
                          "host:-1"})
    EXPECT_THROW(fdmkit::io::parse_udp_endpoint(bad, "flightgear"), fdmkit::ModelError) << bad;
}

}  // namespace
