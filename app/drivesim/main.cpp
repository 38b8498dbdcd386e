// SPDX-License-Identifier: GPL-3.0-or-later
// dualcrane-drivesim: two simulated CiA 402 trolley drives, unit ids 1 and 2 (and with --hoists
// each crane's hoist, units 3 and 4), behind a Modbus TCP server (and optionally a Modbus RTU
// slave on a serial device), with fault injection.
#include <CLI/CLI.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/address.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "dualcrane/drivers/modbus_server.hpp"
#include "dualcrane/drivers/simulated_crane.hpp"
#include "dualcrane/drivers/simulated_drive.hpp"
#include "dualcrane/hook_loads.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/trajectory.hpp"
#include "fault_flags.hpp"
#include "plant_flags.hpp"

namespace asio = boost::asio;
using namespace dualcrane;
using namespace dualcrane::drivers;

namespace {

// Prints each drive's state when it changes, so an operator sees what the master did.
class Monitor {
 public:
  Monitor(asio::io_context& io, UnitMap units, bool quiet)
      : timer_(io), units_(std::move(units)), quiet_(quiet), t0_(sim_clock_now()) {}
  void start() {
    timer_.expires_after(std::chrono::milliseconds(100));
    timer_.async_wait([this](const boost::system::error_code& ec) {
      if (ec) return;
      poll();
      start();
    });
  }
  void stop() { timer_.cancel(); }

 private:
  void poll() {
    const double t = sim_clock_now();
    for (const auto& [unit, m] : units_) {
      const auto s = m->status(t);
      auto& last = last_[unit];
      const bool dropped = m->link_dropped(t);
      if (s.status_word == last.status && s.fault_code == last.fault && dropped == last.dropped) {
        continue;
      }
      last = {s.status_word, s.fault_code, dropped};
      if (quiet_) continue;
      std::fprintf(stderr, "[%8.3f s] drive %u: %s, x = %.4f m, v = %.4f m/s%s%s\n", t - t0_,
                   static_cast<unsigned>(unit), m->profile().describe_status(s.status_word).c_str(),
                   s.position_m, s.velocity_m_s,
                   s.fault_code ? (", fault " + cia402::fault_code_name(s.fault_code)).c_str() : "",
                   dropped ? ", link dropped" : "");
    }
  }
  struct Seen {
    std::uint16_t status = 0xFFFF, fault = 0xFFFF;
    bool dropped = false;
  };
  asio::steady_timer timer_;
  UnitMap units_;
  bool quiet_;
  double t0_;
  std::map<std::uint8_t, Seen> last_;
};

// Every command-line setting, parsed once; the helpers below each read what they need.
struct Flags {
  std::string listen = "127.0.0.1:1502";
  std::string rtu_device, parity = "E";
  unsigned baud = 115200, data_bits = 8, stop_bits = 1;
  std::vector<std::string> faults, stalls;
  double drop_at = -1, delay_ms = 0, x1 = 0, x2 = 6, vmax = 4, amax = 4, qs = 3, watchdog_ms = -1;
  bool quiet = false, no_tcp = false, single_master = false;
  double idle_timeout_s = 60;
  unsigned max_connections = 32;
  drivesim::PlantFlags plant;
  std::string profile = "cia402_csp";
  double ramp_s = 0, lag_ms = 0, dead_ms = 0, reference_speed = 1.0;
  std::vector<unsigned> local_control;
  unsigned comm_loss_action = 1;
  double slip_pct = 0;
  // --hoists: each crane's hoist as a drive of its own, units 3 and 4 (issue 23).
  bool hoists = false;
  int hoist_direction = 1;
  double hoist_offset = 0, hoist_vmax = 1, hoist_amax = 1, hoist_qs = 1;
};

constexpr const char* kDescription =
    "dualcrane-drivesim: two simulated trolley drives (CiA 402 by default, --profile for the "
    "others) (Modbus unit ids 1 and 2) on a "
    "Modbus TCP server, optionally also a Modbus RTU slave. Default register map: 0 control "
    "word, 1 status word, 2-3 target position int32 um, 4-5 target velocity int32 um/s, 6-7 "
    "actual position, 8-9 actual velocity, 10 fault code, 11 comm-loss timeout ms, 12-13 swing "
    "sensor: this trolley's rope angle from the vertical int32 urad (unit 1 theta1, unit 2 "
    "theta2), 14-15 payload tilt theta3 int32 urad, 16-17 this crane's hook load (its rope's "
    "tension) int32 in 0.1 N. A simulated crane (--plant, --set) hangs "
    "from the trolleys' actual positions. With --hoists, units 3 and 4 are each crane's hoist "
    "(its ropes follow their actual positions). Fault times count from the moment a drive is "
    "first enabled.";

void add_transport_flags(CLI::App& app, Flags& f) {
  app.add_option("--listen", f.listen, "Modbus TCP address HOST:PORT (loopback unless told)")
      ->capture_default_str();
  app.add_flag("--no-tcp", f.no_tcp, "Serve RTU only");
  app.add_option("--rtu", f.rtu_device,
                 "Also serve Modbus RTU on this serial device (e.g. /dev/pts/3)");
  app.add_option("--baud", f.baud, "RTU baud rate")
      ->capture_default_str()
      ->check(CLI::Range(300u, 4000000u));
  app.add_option("--parity", f.parity, "RTU parity N, E or O")
      ->capture_default_str()
      ->check(CLI::IsMember({"N", "E", "O"}));
  app.add_option("--data-bits", f.data_bits, "RTU data bits")
      ->capture_default_str()
      ->check(CLI::Range(7u, 8u));
  app.add_option("--stop-bits", f.stop_bits, "RTU stop bits")
      ->capture_default_str()
      ->check(CLI::Range(1u, 2u));
  app.add_flag("--single-master", f.single_master,
               "Modbus TCP: each drive accepts writes from one connection only, the first that "
               "writes to it, until that connection closes; writes from any other connection get "
               "exception 06 SERVER DEVICE BUSY (reads are answered for all)");
  app.add_option("--idle-timeout-s", f.idle_timeout_s,
                 "Modbus TCP: close a connection that sends no complete request for SECONDS "
                 "(0 = never); a frame begun and not finished within 2 s is closed earlier")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 86400.0));
  app.add_option("--max-connections", f.max_connections,
                 "Modbus TCP: connections open at once; one more is accepted and closed at once")
      ->capture_default_str()
      ->check(CLI::Range(1u, 10000u));
}

// A number option shown with its default and held to [lo, hi].
void ranged(CLI::App& app, const std::string& name, double& v, const std::string& help, double lo,
            double hi) {
  app.add_option(name, v, help)->capture_default_str()->check(CLI::Range(lo, hi));
}

// The same, held to the range the drives file gives the same quantity (one range, one wording).
void ranged(CLI::App& app, const std::string& name, double& v, const std::string& help,
            const NumberRange& r) {
  const CLI::Validator in_range(
      [r](std::string& text) -> std::string {
        const double x = number_or_nan(text);
        return r.contains(x) ? std::string()
                             : "value " + text + " is out of range (allowed: " + r.text() + ")";
      },
      r.text());
  app.add_option(name, v, help)->capture_default_str()->check(in_range);
}

// The drive profile both units speak and, for a speed-reference profile, the converter behind it.
void add_profile_flags(CLI::App& app, Flags& f) {
  app.add_option("--profile", f.profile,
                 "Drive profile and its register layout: " + profile_keys() +
                     " (docs/drives.md#drive-profiles)")
      ->capture_default_str();
  ranged(app, "--reference-speed", f.reference_speed,
         "Converter reference speed: 100 % of its reference word, the end of its ramp [m/s] (a "
         "drives file's speed.reference_speed_m_s must say the same)",
         ranges::kReferenceSpeedMS);
  ranged(app, "--ramp-s", f.ramp_s,
         "Converter ramp time from 0 to --reference-speed [s] (0 = the acceleration limit only)",
         ranges::kRampTimeS);
  ranged(app, "--speed-lag-ms", f.lag_ms, "Converter speed loop: first-order time constant [ms]",
         ranges::kSpeedLagMs);
  ranged(app, "--dead-time-ms", f.dead_ms, "Converter dead time, reference to motion [ms]",
         ranges::kDeadTimeMs);
  ranged(app, "--slip-pct", f.slip_pct,
         "Converter motor slip: percent of the speed lost under the heavier crane's static "
         "hook load, each trolley's in proportion to the hook load it carries",
         0.0, 20.0);
}

void add_drive_flags(CLI::App& app, Flags& f) {
  app.add_option("--fault", f.faults,
                 "Inject a drive fault: drive=1|2,at=SECONDS[,code=0xNNNN] (default code 0x2310); "
                 "drive=3|4 a hoist's, with --hoists");
  app.add_option("--drop-link-at", f.drop_at,
                 "Both drives go silent and the server drops off the network at SECONDS")
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--reply-delay-ms", f.delay_ms, "Delay every reply by MS milliseconds")
      ->check(CLI::Range(0.0, 10000.0));
  app.add_option(
      "--stall", f.stalls,
      "Block a trolley mechanically: drive=1|2,at=SECONDS (no fault raised); drive=3|4 a "
      "hoist, with --hoists");
  app.add_option("--local-control", f.local_control,
                 "Drive 1|2 taken over at its panel: remote bit clear, the master's words ignored")
      ->check(CLI::Range(1u, 2u));
  add_profile_flags(app, f);
  app.add_option("--x1", f.x1, "Trolley 1 start position [m]")->capture_default_str();
  app.add_option("--x2", f.x2, "Trolley 2 start position [m]")->capture_default_str();
  ranged(app, "--max-speed", f.vmax, "Simulated trolleys' speed limit [m/s]", 0.01, 100.0);
  ranged(app, "--max-accel", f.amax, "Simulated trolleys' acceleration limit [m/s^2]", 0.01, 100.0);
  ranged(app, "--quick-stop-decel", f.qs, "Quick-stop deceleration [m/s^2]", 0.01, 100.0);
  app.add_option("--comm-timeout-ms", f.watchdog_ms,
                 "Power-on communication-loss timeout (0 = off until the master writes register "
                 "11); where the profile's watchdog is a drive parameter (abb_drives 58.16) its "
                 "value, 200 ms unless told")
      ->check(CLI::Range(0.0, 60000.0));
  app.add_option("--comm-loss-action", f.comm_loss_action,
                 "abb_drives: 58.14 Communication loss action (1 Fault, 4 Fault always stop the "
                 "trolley; 0 No action, 2 Last speed, 3 Speed ref safe, 5 Warning do not)")
      ->capture_default_str()
      ->check(CLI::Range(0u, 5u));
  app.add_flag("--quiet", f.quiet, "Do not print drive state changes or connection events");
}

// Each crane's hoist as a drive (units 3 and 4, the trolleys' profile and map): the plant's
// ropes follow their actual positions.
void add_hoist_flags(CLI::App& app, Flags& f) {
  auto* hoists =
      app.add_flag("--hoists", f.hoists,
                   "Serve each crane's hoist as a drive of its own: unit 3 crane 1's, unit 4 crane "
                   "2's (the trolleys' profile and register map); the simulated crane's ropes "
                   "follow their actual positions, rope = direction x position + offset "
                   "(--hoist-direction, --hoist-offset), starting on the crane's rope lengths. A "
                   "drives file names them with \"role\": \"hoist\" (drivesim-hoists.json)");
  app.add_option("--hoist-direction", f.hoist_direction,
                 "--hoists: the sign of rope length against hoist position")
      ->capture_default_str()
      ->check(CLI::IsMember({-1, 1}))
      ->needs(hoists);
  ranged(app, "--hoist-offset", f.hoist_offset, "--hoists: the rope length at hoist position 0 [m]",
         ranges::kPositionOffsetM);
  ranged(app, "--hoist-max-speed", f.hoist_vmax, "--hoists: the hoists' speed limit [m/s]", 0.01,
         100.0);
  ranged(app, "--hoist-max-accel", f.hoist_amax, "--hoists: the hoists' acceleration limit [m/s^2]",
         0.01, 100.0);
  ranged(app, "--hoist-quick-stop-decel", f.hoist_qs, "--hoists: quick-stop deceleration [m/s^2]",
         0.01, 100.0);
}

// The two trolley drives' parameters from the flags, and the hoists' injected faults (`hoist`);
// throws InputError naming a bad fault/stall flag.
std::array<SimDriveParams, 2> drive_params(const Flags& f, std::array<FaultInjection, 2>& hoist) {
  std::array<SimDriveParams, 2> params;
  for (std::size_t i = 0; i < 2; ++i) {
    auto& p = params[i];
    p.initial_position_m = i == 0 ? f.x1 : f.x2;
    p.max_speed_m_s = f.vmax;
    p.max_acceleration_m_s2 = f.amax;
    p.quick_stop_deceleration_m_s2 = f.qs;
    p.comm_loss_timeout_s = std::max(0.0, f.watchdog_ms) * 1e-3;
    p.comm_loss_action = static_cast<std::uint16_t>(f.comm_loss_action);
    p.faults.drop_link_at_s = f.drop_at;
    p.faults.reply_delay_ms = f.delay_ms;
    p.reference_speed_m_s = f.reference_speed;
    p.ramp_time_s = f.ramp_s;
    p.speed_lag_ms = f.lag_ms;
    p.dead_time_ms = f.dead_ms;
    p.slip_pct = f.slip_pct;
  }
  drivesim::UnitFaults faults{params[0].faults, params[1].faults};
  for (const auto& s : f.faults) drivesim::apply_fault_flag(s, faults, f.hoists);
  for (const auto& s : f.stalls) drivesim::apply_stall_flag(s, faults, f.hoists);
  params[0].faults = faults[0];
  params[1].faults = faults[1];
  hoist = {faults[2], faults[3]};
  return params;
}

// The load behind each converter's slip: its crane's static hook load against the heavier one's.
void load_slip(const CraneParams& crane, std::array<SimDriveParams, 2>& params) {
  const auto still = make_stationary();
  const HookLoadSeries s = predict_hook_loads(crane, *still, *still, 0.01);
  const double heavier = std::max(s.load[0].front(), s.load[1].front());
  for (std::size_t i = 0; i < 2; ++i) {
    params[i].load_n = s.load[i].front();
    params[i].rated_load_n = heavier;
  }
}

// The two simulated drives speaking `profile`, as the flags set them up.
UnitMap make_units(const Flags& f, const DriveProfile& profile,
                   std::array<SimDriveParams, 2>& params, std::array<double, 2> hoist_positions,
                   const std::array<FaultInjection, 2>& hoist_faults) {
  UnitMap units;
  for (std::size_t i = 0; i < 2; ++i) {
    // A converter's reference word counts percent of its reference speed.
    DriveConfig d;
    d.speed.reference_speed_m_s = f.reference_speed;
    d.use_profile(profile.id);
    // A drive whose watchdog is its own parameter comes commissioned as a drives file expects
    // by default (comm_loss_timeout_ms), unless told otherwise.
    if (f.watchdog_ms < 0 && d.registers.comm_loss_time)
      params[i].comm_loss_timeout_s = d.sim.comm_loss_timeout_s;
    auto m = std::make_shared<DriveModel>(params[i], d.registers, profile.id);
    for (unsigned u : f.local_control)
      if (u == i + 1) m->set_local_control(true);
    units[static_cast<std::uint8_t>(i + 1)] = m;
  }
  if (f.hoists) {
    // The hoists: the trolleys' drive model and map, limits and injected faults of their own.
    for (std::size_t k = 0; k < 2; ++k) {
      SimDriveParams hp = params[0];
      hp.faults = hoist_faults[k];
      hp.max_speed_m_s = f.hoist_vmax;
      hp.max_acceleration_m_s2 = f.hoist_amax;
      hp.quick_stop_deceleration_m_s2 = f.hoist_qs;
      hp.initial_position_m = hoist_positions[k];
      hp.load_n = hp.rated_load_n = 0;
      DriveConfig d;
      d.speed.reference_speed_m_s = f.reference_speed;
      d.use_profile(profile.id);
      units[static_cast<std::uint8_t>(k + 3)] =
          std::make_shared<DriveModel>(hp, d.registers, profile.id);
    }
  }
  std::cerr << "dualcrane-drivesim: profile " << profile.key << " (" << profile.label << ")\n";
  if (f.slip_pct > 0) {
    std::fprintf(stderr,
                 "dualcrane-drivesim: converter slip %.3g %% under %.2f kN: %.3g %% and %.3g %%\n",
                 f.slip_pct, params[0].rated_load_n * 1e-3, params[0].slip_fraction() * 100,
                 params[1].slip_fraction() * 100);
  }
  return units;
}

struct Servers {
  std::unique_ptr<ModbusTcpServer> tcp;
  std::unique_ptr<ModbusRtuServer> rtu;
};

// Opens the TCP server and/or the RTU slave. Returns the exit code on failure (2: a bad
// --listen host; 1: the port or device could not be opened).
std::optional<int> start_servers(asio::io_context& io, const Flags& f, const std::string& host,
                                 std::uint16_t port, const UnitMap& units, Servers& out) {
  std::function<void(const std::string&)> log;
  if (!f.quiet)
    log = [](const std::string& text) { std::cerr << "dualcrane-drivesim: " << text << "\n"; };
  try {
    if (!f.no_tcp) {
      boost::system::error_code ec;
      const auto addr = asio::ip::make_address(host, ec);
      if (ec) {
        std::cerr << "dualcrane-drivesim: --listen host \"" << host
                  << "\" is not an IP address (allowed: e.g. 127.0.0.1 or ::1)\n";
        return 2;
      }
      if (!addr.is_loopback()) {
        std::cerr << "dualcrane-drivesim: warning: listening on " << host
                  << ", reachable from the network\n";
      }
      TcpServerOptions opt;
      opt.single_master = f.single_master;
      opt.max_connections = f.max_connections;
      // Rounded up: a positive timeout never becomes 0, which means "never".
      opt.idle_timeout =
          std::chrono::milliseconds(static_cast<long long>(std::ceil(f.idle_timeout_s * 1e3)));
      opt.log = log;
      out.tcp = std::make_unique<ModbusTcpServer>(io, host, port, units, ClockFn{}, std::move(opt));
      std::cerr << "dualcrane-drivesim: Modbus TCP on " << host << ":" << out.tcp->port()
                << (f.single_master ? " (single master)" : "") << ", unit ids 1 and 2"
                << (f.hoists ? ", hoists 3 and 4" : "") << "\n";
    }
    if (!f.rtu_device.empty()) {
      modbus::SerialFormat sf;
      sf.baud = f.baud;
      sf.parity = f.parity[0];
      sf.data_bits = f.data_bits;
      sf.stop_bits = f.stop_bits;
      out.rtu = std::make_unique<ModbusRtuServer>(io, f.rtu_device, sf, units, ClockFn{}, log);
      std::cerr << "dualcrane-drivesim: Modbus RTU on " << f.rtu_device << " " << f.baud << " "
                << f.data_bits << f.parity << f.stop_bits << ", unit ids 1 and 2"
                << (f.hoists ? ", hoists 3 and 4" : "") << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "dualcrane-drivesim: " << e.what() << "\n";
    return 1;
  }
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kDescription};
  app.name("dualcrane-drivesim");
  Flags f;
  add_transport_flags(app, f);
  add_drive_flags(app, f);
  add_hoist_flags(app, f);
  drivesim::add_plant_flags(app, f.plant);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }

  std::array<SimDriveParams, 2> params;
  std::array<FaultInjection, 2> hoist_faults;
  drivesim::ChosenPlant plant;
  std::string host;
  std::uint16_t port = 0;
  try {
    params = drive_params(f, hoist_faults);
    if (!f.no_tcp) std::tie(host, port) = drivesim::parse_listen(f.listen);
    plant = drivesim::make_sim_plant(f.plant, f.x1, f.x2);
    if (f.slip_pct > 0) load_slip(plant.plant.crane, params);
    if (f.hoists && !f.plant.hoist_to.empty()) {
      throw InputError("--hoist-to",
                       "--hoist-to (hoists someone else runs) and --hoists (hoist "
                       "drives) are two answers to one rope: give one of them");
    }
    if (f.no_tcp && f.rtu_device.empty()) {
      throw InputError("--no-tcp", "--no-tcp needs --rtu DEVICE, or there is nothing to serve");
    }
  } catch (const InputError& e) {
    std::cerr << "dualcrane-drivesim: " << e.what() << "\n";
    return 2;
  }

  const DriveProfile* profile = find_profile(f.profile);
  if (!profile) {
    std::cerr << "dualcrane-drivesim: --profile \"" << f.profile
              << "\" is not a drive profile (allowed: " << profile_keys() << ")\n";
    return 2;
  }
  asio::io_context io;
  const RopeMapping rope{f.hoist_offset, f.hoist_direction};
  const std::array<double, 2> ropes = rope_lengths(plant.plant.crane);
  UnitMap units = make_units(f, *profile, params,
                             {rope.position(ropes[0]), rope.position(ropes[1])}, hoist_faults);
  try {
    if (f.hoists) {
      SimulatedCrane::bind(plant.plant, units[1], units[2], {{units[3], units[4]}, {rope, rope}});
      std::fprintf(stderr,
                   "dualcrane-drivesim: hoist drives on units 3 and 4 at %.4f m and %.4f m "
                   "(rope = %+d x position + %.4g m)\n",
                   rope.position(ropes[0]), rope.position(ropes[1]), rope.direction, rope.offset_m);
    } else {
      SimulatedCrane::bind(plant.plant, units[1], units[2]);
    }
  } catch (const std::exception& e) {
    std::cerr << "dualcrane-drivesim: " << e.what() << "\n";
    return 2;
  }
  std::cerr << "dualcrane-drivesim: " << drivesim::describe_plant(f.plant, plant) << "\n";
  Servers servers;
  if (auto rc = start_servers(io, f, host, port, units, servers)) return *rc;

  ModelTicker ticker(io, units, std::chrono::milliseconds(1));
  Monitor monitor(io, units, f.quiet);
  monitor.start();
  asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code& ec, int sig) {
    if (ec) return;
    std::cerr << "dualcrane-drivesim: " << (sig == SIGINT ? "SIGINT" : "SIGTERM")
              << ", shutting down\n";
    if (servers.tcp) servers.tcp->close();
    if (servers.rtu) servers.rtu->close();
    ticker.stop();
    monitor.stop();
  });
  io.run();
  return 0;
}
