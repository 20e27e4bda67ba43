#pragma once
// Flying a scenario in real time: a loop locked to the wall clock (or a multiple of it) that takes
// controls and commands over UDP, streams FlightGear's native FDM packets, and records the CSV.
#include <cstdint>
#include <optional>
#include <string>

#include "fdmkit/io/control_datagram.hpp"
#include "fdmkit/io/flightgear.hpp"
#include "fdmkit/io/udp_socket.hpp"
#include "fdmkit/sim/realtime_clock.hpp"
#include "fdmkit/sim/scenario.hpp"
#include "fdmkit/sim/simulation.hpp"

namespace fdmkit {

struct RealtimeOptions {
  double frame_rate_hz = 60.0;   // frames per simulated second (each frame steps dt as often as needed)
  double time_scale = 1.0;       // 2 = twice as fast as the wall clock
  std::optional<io::UdpEndpoint> flightgear;  // where to send net_fdm packets, one per frame
  int control_port = -1;         // UDP port for control datagrams (bound to control_host); -1 = none
  std::string control_host = "127.0.0.1";
  bool lockstep = false;         // wait for one control datagram before every frame
  double lockstep_timeout_s = 10.0;  // give up waiting after this long
};

struct RealtimeSummary {
  double end_time_s = 0.0;
  StepStatus status = StepStatus::Ok;
  sim::RealtimeStats pacing{};
  io::ControlInputStats controls{};
  io::UdpSenderStats flightgear{};
  std::uint64_t resets = 0;
  std::uint64_t unsupported_commands = 0;
  long rows = 0;
  double wall_time_s = 0.0;
  bool lockstep_timed_out = false;
};

// The FlightGear view of the simulation's current state.
io::FlightGearFrame flightgear_frame(const Simulation& sim, const Evaluation& ev);

RealtimeSummary run_realtime(const Scenario& scenario, const RealtimeOptions& options);

}  // namespace fdmkit
