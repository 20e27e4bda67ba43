// End to end (issue 8): `fdmkit run SCENARIO --realtime --flightgear 127.0.0.1:P --control-port C`
// as a user starts it, in a child process. This test is the other end of both sockets: it receives
// the FlightGear datagrams, decodes them with the independent decoder (support/net_fdm_decoder.hpp)
// and checks them against the run's CSV truth; it sends an elevator command as a control datagram
// (docs/udp-control.md) and checks the aircraft answers with the pitch rate the sign convention
// says (trailing edge up, negative elevator: nose up). No wall-clock assertion: the run is paced at
// 4 x real time only to keep the test short (about 1.5 s).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/io/udp_socket.hpp"
#include "support/aerosonde_flight.hpp"
#include "support/csv_table.hpp"
#include "support/net_fdm_decoder.hpp"

namespace fdmkit {
namespace {

using namespace testing::net_fdm;
constexpr double kPi = 3.14159265358979323846;

struct Packet {
  std::size_t size = 0;
  std::vector<std::uint8_t> bytes;
};

std::string run_child(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int st = pclose(p);
  status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

TEST(RealtimeEndToEnd, FlightGearStreamMatchesTheTruthAndAControlDatagramFliesTheAircraft) {
  testing::TempDir dir("realtime_e2e");
  testing::AerosondeFlight f;
  f.duration_s = 6.0;
  f.csv = dir.file("flight.csv");
  const std::string scenario = dir.write("flight.toml", testing::aerosonde_scenario(f));
  // The trimmed elevator the run starts with (its [trim]), from the same loader the command uses.
  const double trim_elevator = prepare(load_scenario(scenario)).base_controls[Control::Elevator];

  io::UdpReceiver fg(0);  // FlightGear's end
  std::uint16_t control_port;
  {
    io::UdpReceiver probe(0);  // a free port for the simulation's control socket
    control_port = probe.port();
  }
  const std::string cmd = "'" + std::string(FDMKIT_CLI_PATH) + "' run '" + scenario +
                          "' --realtime --time-scale 4 --frame-rate-hz 50 --flightgear 127.0.0.1:" +
                          std::to_string(fg.port()) + " --control-port " + std::to_string(control_port) +
                          " --json 2>&1";
  int status = -1;
  auto child = std::async(std::launch::async, [&] { return run_child(cmd, status); });

  std::vector<Packet> packets;
  io::UdpSender control("127.0.0.1", control_port);
  const double commanded = trim_elevator - 0.05;
  bool sent = false;
  int idle = 0;
  while (true) {
    Packet p;
    p.bytes.resize(1024);
    const auto r = fg.receive(p.bytes.data(), p.bytes.size(), std::chrono::milliseconds(100));
    if (r.status != io::UdpReceiveStatus::Ok) {
      // Nothing for a while: done once the run has ended (its last datagrams are already queued).
      if (child.wait_for(std::chrono::seconds(0)) == std::future_status::ready) break;
      if (++idle > 300) break;  // a run that never starts: give up after ~30 s, the asserts report it
      continue;
    }
    idle = 0;
    p.size = r.size;
    packets.push_back(std::move(p));
    // Once the loop runs (its control socket is bound before the first frame), after ~1 s of
    // simulated time, command the elevator; repeat it a few times in case of a lost datagram.
    if (packets.size() >= 50 && packets.size() < 55) {
      const std::string msg = "fdmkit1 seq=" + std::to_string(packets.size()) + " elevator_rad=" +
                              std::to_string(commanded) + "\n";
      control.send(reinterpret_cast<const std::uint8_t*>(msg.data()), msg.size());
      sent = true;
    }
  }
  const std::string out = child.get();
  ASSERT_EQ(status, 0) << out;
  ASSERT_TRUE(sent) << "too few FlightGear packets arrived: " << packets.size();
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_GE(j["controls_accepted"].get<int>(), 1);
  EXPECT_EQ(j["controls_rejected"].get<int>(), 0);
  EXPECT_LE(packets.size(), j["flightgear_packets_sent"].get<std::size_t>());
  EXPECT_GT(packets.size(), 200u);  // 6 s at 50 frames/s = 300 sent; loopback loses none in practice

  // Every packet: 408 bytes, version 24, and a state that is one of the CSV rows (output at every
  // step): the nearest row in position has the same attitude to float precision.
  const auto csv = testing::read_csv(f.csv);
  const auto lat = csv.values("lat_deg"), lon = csv.values("lon_deg"), alt = csv.values("alt_msl_m");
  const auto phi = csv.values("phi_deg"), theta = csv.values("theta_deg"), psi = csv.values("psi_deg");
  const auto tas = csv.values("tas_mps");
  const double R = 6378137.0;
  // Calibrated airspeed by hand: US 1976 troposphere at the geopotential altitude, the subsonic
  // impact pressure of the isentropic pitot relation, and CAS from it at sea-level conditions.
  const auto cas_kt = [](double tas_mps, double alt_m) {
    const double h = 6356766.0 * alt_m / (6356766.0 + alt_m);
    const double T = 288.15 - 0.0065 * h, p = 101325.0 * std::pow(T / 288.15, 9.80665 / (0.0065 * 287.05287));
    const double a = std::sqrt(1.4 * 287.05287 * T), M = tas_mps / a;
    const double qc = p * (std::pow(1.0 + 0.2 * M * M, 3.5) - 1.0);
    const double cas = 340.29410779 * std::sqrt(5.0 * (std::pow(qc / 101325.0 + 1.0, 2.0 / 7.0) - 1.0));
    return cas / 0.514444444;
  };
  for (const Packet& p : packets) {
    ASSERT_EQ(p.size, 408u);
    ASSERT_EQ(be_u32(p.bytes, off::version), 24u);
    const double plat = be_f64(p.bytes, off::latitude), plon = be_f64(p.bytes, off::longitude);
    const double palt = be_f64(p.bytes, off::altitude);
    std::size_t best = 0;
    double best_d = 1e30;
    for (std::size_t k = 0; k < lat.size(); ++k) {
      const double dn = (plat - lat[k] * kPi / 180.0) * R, de = (plon - lon[k] * kPi / 180.0) * R * std::cos(plat);
      const double d = std::sqrt(dn * dn + de * de + (palt - alt[k]) * (palt - alt[k]));
      if (d < best_d) best_d = d, best = k;
    }
    EXPECT_LT(best_d, 1e-3) << "no CSV row at the packet's position";  // rows are 0.25 m apart
    EXPECT_NEAR(be_f32(p.bytes, off::phi), phi[best] * kPi / 180.0, 1e-6);
    EXPECT_NEAR(be_f32(p.bytes, off::theta), theta[best] * kPi / 180.0, 1e-6);
    EXPECT_NEAR(be_f32(p.bytes, off::psi), psi[best] * kPi / 180.0, 1e-6);
    EXPECT_NEAR(be_f32(p.bytes, off::vcas), cas_kt(tas[best], alt[best]), 2e-4);  // float, knots
  }
  // The FlightGear elevator moved with the command (normalised surface position, nose-up = up).
  const float first_el = be_f32(packets.front().bytes, off::elevator);
  const float last_el = be_f32(packets.back().bytes, off::elevator);
  EXPECT_NE(first_el, last_el);

  // The command reached the flight: the CSV's elevator jumps to it, and the trimmed aircraft,
  // steady before, pitches nose up after.
  const auto t = csv.values("time_s"), el = csv.values("elevator_rad"), q = csv.values("q_degps");
  std::size_t kc = 0;
  while (kc < el.size() && std::abs(el[kc] - trim_elevator) < 1e-9) ++kc;
  ASSERT_LT(kc, el.size()) << "the elevator command never reached the flight";
  EXPECT_NEAR(el[kc], commanded, 1e-6);
  double q_before = 0.0, q_after = -1e30;
  for (std::size_t k = 0; k < kc; ++k) q_before = std::max(q_before, std::abs(q[k]));
  for (std::size_t k = kc; k < el.size() && t[k] < t[kc] + 1.0; ++k) q_after = std::max(q_after, q[k]);
  EXPECT_LT(q_before, 0.1);  // deg/s: trimmed
  EXPECT_GT(q_after, 2.0);   // deg/s: nose up
}

}  // namespace
}  // namespace fdmkit
