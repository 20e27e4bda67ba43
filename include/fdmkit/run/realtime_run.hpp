#pragma once
// Flying a scenario in real time: a loop locked to the wall clock (or a multiple of it) that takes
// controls and commands over UDP, streams FlightGear's native FDM packets, and records the CSV.
#include <cstdint>
#include <optional>
#include <string>

#include "fdmkit/io/control_datagram.hpp"
#include "fdmkit/io/flightgear.hpp"
#include "fdmkit/io/udp_socket.hpp"
#include "fdmkit/run/live_stream.hpp"
#include "fdmkit/sim/realtime_clock.hpp"
#include "fdmkit/sim/scenario.hpp"
#include "fdmkit/sim/simulation.hpp"

namespace fdmkit {

struct RealtimeOptions {
  // Frames per simulated second, each one FlightGear packet. Frame k shows the step nearest
  // k / frame_rate (3 or 4 steps of 5 ms per frame at 60 Hz); at most 1 / dt (one step a frame).
  double frame_rate_hz = 60.0;
  double time_scale = 1.0;       // 2 = twice as fast as the wall clock
  std::optional<io::UdpEndpoint> flightgear;  // where to send net_fdm packets, one per frame
  int control_port = -1;         // UDP port for control datagrams (bound to control_host); -1 = none
  std::string control_host = "127.0.0.1";
  bool lockstep = false;         // wait for one control datagram before every frame
  double lockstep_timeout_s = 10.0;  // give up waiting after this long
  sim::PacerClock pacer = sim::steady_pacer_clock();  // the wall clock (a simulated one in tests)
  // The live view (--view): frames published at up to live->stream_rate_hz (paused ticks too),
  // commands from its pages applied each frame like UDP datagrams. Not owned; null = none.
  LiveChannels* live = nullptr;
};

// The frame rate that runs for a requested one: the request, or 1 / dt if that is lower.
double realtime_frame_rate_hz(double requested_hz, double dt_s);

struct RealtimeSummary {
  double end_time_s = 0.0;
  StepStatus status = StepStatus::Ok;
  double frame_rate_hz = 0.0;    // the frame rate that ran (realtime_frame_rate_hz)
  std::uint64_t frames = 0;      // frames run (paced or, in lock-step, released by datagrams)
  sim::RealtimeStats pacing{};
  io::ControlInputStats controls{};
  io::UdpSenderStats flightgear{};
  std::uint64_t resets = 0;
  std::uint64_t unsupported_commands = 0;
  long rows = 0;
  double wall_time_s = 0.0;
  bool lockstep_timed_out = false;
  std::uint64_t live_frames = 0;          // frames published to the live view
  std::uint64_t live_frames_dropped = 0;  // not published: a page held the ring at that instant
  std::uint64_t live_commands = 0;        // control messages taken from the live view's pages
};

// The FlightGear view of the simulation's current state.
io::FlightGearFrame flightgear_frame(const Simulation& sim, const Evaluation& ev);

RealtimeSummary run_realtime(const Scenario& scenario, const RealtimeOptions& options);

}  // namespace fdmkit
