// SPDX-License-Identifier: GPL-3.0-or-later
// Black-box: `dualcrane run` against the in-process simulated drives and against
// dualcrane-drivesim over loopback TCP; exit codes, JSON summary, run log, fault flags.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "cli_suite.hpp"
#include "modbus_probe.hpp"

using namespace dualcrane::drivers::test;
using nlohmann::json;
using namespace std::chrono_literals;

namespace {

std::string temp(const std::string& name) {
  return temp_path("cli", name);
}

// The experiment preset's 1 m ropes (T ~ 1.5 s) with a short trapezoid: a ~3 s shaped move.
std::string short_move_config() {
  static const std::string path =
      trapezoid_config(temp("short-move.json"), "paper-experiment.json", 0.3, 0.4, 0.5);
  static const struct Remove {
    ~Remove() { ::unlink(path.c_str()); }
  } remove;
  return path;
}

std::vector<std::string> short_move(std::vector<std::string> args) {
  std::vector<std::string> v = {kCli, "run", short_move_config()};
  v.insert(v.end(), args.begin(), args.end());
  return v;
}

// The drivesim file on `port` with margins for a loaded machine, both trolleys on -1..5 m.
std::string tcp_drives_file(int port, const std::string& name) {
  return drivesim_drives_file(temp(name), port, [](json& d) {
    outcome_margins(d);
    both_travel(d, -1, 5);
  });
}

void expect_summary_keys(const json& j) {
  for (const char* k : {"completed", "stop_reason", "max_tracking_error_m", "max_spacing_error_m",
                        "cycles", "late_cycles", "log", "measured", "predicted"}) {
    EXPECT_TRUE(j.contains(k)) << k << " missing in " << j.dump();
  }
}

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

// The experiment preset with a trapezoid of `distance` m: 3 m at 0.5 m/s is a ~8 s shaped
// move, long enough to be interrupted (or overlapped) in the middle.
std::string move_config(const std::string& name, double distance, double velocity = 0.5,
                        double acceleration = 0.5) {
  return trapezoid_config(temp(name), "paper-experiment.json", distance, velocity, acceleration);
}

// A drives file for dualcrane-drivesim on `port`, both trolleys on -1..10 m, with `edit`
// applied last.
std::string drives_file(int port, const std::string& name,
                        const std::function<void(json&)>& edit = {}) {
  return drivesim_drives_file(temp(name), port, [&](json& d) {
    both_travel(d, -1, 10);
    if (edit) edit(d);
  });
}

// Files a test made, removed when it ends however it ends.
struct TempFiles {
  std::deque<std::string> paths;  // add()'s references stay valid
  const std::string& add(const std::string& p) { return paths.emplace_back(p); }
  ~TempFiles() {
    for (const auto& p : paths) {
      std::error_code ec;
      std::filesystem::remove_all(p, ec);
    }
  }
};

// What the tests of a stopped move start from: drivesim, the config of a 3 m move (~8 s, long
// enough to be interrupted), a drives file for it (with `edit`) and a run log path, each named
// after `name`, and a probe of both drives. The test asserts sim.ok() and probe.ok().
struct LongMove {
  explicit LongMove(const std::string& name, const std::function<void(json&)>& edit = {})
      : sim(start_drivesim()),
        port(sim_port(sim.log())),
        config(files.add(move_config(name + "-move.json", 3.0))),
        drives(files.add(drives_file(port, name + ".json", edit))),
        log(files.add(temp(name + ".csv"))),
        probe(port) {}
  TempFiles files;
  Background sim;
  int port;
  std::string config, drives, log;
  ModbusProbe probe;
};

json parse_summary(const std::string& out) {
  try {
    return json::parse(out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "stdout is not one JSON object (" << e.what() << "):\n" << out;
    return json::object();
  }
}

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool wait_until(const std::function<bool()>& pred, int timeout_ms) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  while (Clock::now() < deadline) {
    if (pred()) return true;
    std::this_thread::sleep_for(10ms);
  }
  return pred();
}

// "SIGUSR1", "SIGRTMIN+1": as the CLI names a signal in its stop message.
std::string signal_name(int sig) {
  if (sig >= SIGRTMIN && sig <= SIGRTMAX) return "SIGRTMIN+" + std::to_string(sig - SIGRTMIN);
  return std::string("SIG") + sigabbrev_np(sig);
}

// The run log's events column holds the stop with its reason.
void expect_log_records(const std::string& log, const std::string& needle) {
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(needle), std::string::npos) << log << " does not record the stop";
}

// Until both drives are enabled and trolley 1 moves faster than `speed`: the move is under way.
bool wait_moving(ModbusProbe& probe, double speed = 0.05, int timeout_ms = 20000) {
  return wait_until(
      [&] {
        const auto a = probe.read(1), b = probe.read(2);
        return a.ok && b.ok && a.operation_enabled() && b.operation_enabled() &&
               std::fabs(a.v_m_s) > speed;
      },
      timeout_ms);
}

// Both trolleys at rest, stopped by the master's quick stop (or disabled after it) rather than
// by their own communication-loss watchdog (fault 0x8130) or anything else.
void expect_quick_stopped_by_the_master(ModbusProbe& probe) {
  for (const int unit : {1, 2}) {
    const auto d = probe.read(static_cast<std::uint8_t>(unit));
    ASSERT_TRUE(d.ok) << "drive " << unit << " does not answer";
    EXPECT_LT(std::fabs(d.v_m_s), 0.002) << "drive " << unit << " still moving";
    EXPECT_FALSE(d.operation_enabled()) << "drive " << unit << " status 0x" << std::hex << d.status;
    EXPECT_FALSE(d.in_fault()) << "drive " << unit << " status 0x" << std::hex << d.status
                               << " fault 0x" << d.fault;
    EXPECT_EQ(d.fault, 0) << "drive " << unit << ": fault 0x" << std::hex << d.fault
                          << " (0x8130 = its own watchdog stopped it)";
  }
}

// A TCP listener of the test's own that never answers. fill(): its accept queue is full, so
// the kernel drops every further SYN and a connect to it hangs (no RST, no timeout soon).
class SilentListener {
 public:
  explicit SilentListener(bool fill) {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    ::listen(fd_, fill ? 0 : 8);
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    if (fill) {
      filler_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
      ::connect(filler_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    }
  }
  ~SilentListener() {
    if (filler_ >= 0) ::close(filler_);
    ::close(fd_);
  }
  SilentListener(const SilentListener&) = delete;
  SilentListener& operator=(const SilentListener&) = delete;
  int port() const { return port_; }
  // Whether anybody connected (a connection waits in the accept queue); takes it.
  bool connected() {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 0) <= 0) return false;
    const int c = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (c >= 0) ::close(c);
    return true;
  }

 private:
  int fd_ = -1, filler_ = -1, port_ = 0;
};

}  // namespace

TEST(RunCli, DryRunOnTheBuiltInSimulator) {
  const auto r = run_process({kCli, "run", kPresets + "/paper-simulation.json", "--drives",
                              kDrives + "/sim.json", "--dry-run", "--json"},
                             30000);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = json::parse(r.out);
  expect_summary_keys(j);
  EXPECT_TRUE(j["plan_ok"].get<bool>());
  EXPECT_DOUBLE_EQ(j["plan"]["x2_start_m"].get<double>(), 6.0);
  EXPECT_FALSE(j["completed"].get<bool>());
  // Nothing ran, but the model predicts the plan: without a hold over two periods after it.
  EXPECT_TRUE(j["measured"].is_null());
  const json& p = j["predicted"];
  ASSERT_TRUE(p.is_object()) << j.dump();
  EXPECT_GT(p["peak_swing_deg"].get<double>(), 1.0);
  EXPECT_LT(p["residual_swing_deg"].get<double>(), 0.05) << "ZVD for the crane it moves";
  ASSERT_EQ(p["hook_loads"].size(), 2u);
  EXPECT_GT(p["hook_loads"][0]["peak_n"].get<double>(), 1000 * 9.8 / 2);
}

TEST(RunCli, AHoldOutOfRangeIsBadInputNamingTheRange) {
  for (const char* hold : {"700", "-1", "nan"}) {
    const auto r = run_process({kCli, "run", kPresets + "/paper-simulation.json", "--drives",
                                kDrives + "/sim.json", "--dry-run", "--hold", hold},
                               30000);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(std::string("--hold ") + hold + " s is out of range"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("0 <= value <= 600 s"), std::string::npos) << r.err;
  }
}

TEST(RunCli, DryRunRefusesAPlanOverTheLimits) {
  json d = json::parse(std::ifstream(kDrives + "/sim.json"));
  d["drives"][1]["limits"]["max_speed_m_s"] = 1.0;  // the paper's move peaks near 2 m/s
  const auto path = temp("slow.json");
  std::ofstream(path) << d.dump();
  const auto r = run_process(
      {kCli, "run", kPresets + "/paper-simulation.json", "--drives", path, "--dry-run", "--json"},
      30000);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const auto j = json::parse(r.out);
  ASSERT_FALSE(j["violations"].empty());
  EXPECT_EQ(j["violations"][0]["field"], "drives[1].limits.max_speed_m_s");
  ::unlink(path.c_str());
}

TEST(RunCli, BadDrivesFileIsBadInput) {
  json d = json::parse(std::ifstream(kDrives + "/sim.json"));
  d["cycle_period_ms"] = 500;
  const auto path = temp("bad.json");
  std::ofstream(path) << d.dump();
  const auto r =
      run_process({kCli, "run", kPresets + "/paper-simulation.json", "--drives", path}, 30000);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cycle_period_ms = 500"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("5 <= value <= 100"), std::string::npos) << r.err;
  ::unlink(path.c_str());
}

TEST(RunCli, CompletesOnTheSimulatorOverTcp) {
  auto sim = start_drivesim();
  ASSERT_TRUE(sim.ok()) << sim.log();
  const int port = sim_port(sim.log());
  ASSERT_GT(port, 0) << sim.log();
  const auto drives = tcp_drives_file(port, "tcp.json");
  const auto log = temp("run.csv");
  const auto r = run_process(short_move({"--drives", drives, "--log", log, "--json"}), 30000);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto j = json::parse(r.out);
  expect_summary_keys(j);
  EXPECT_TRUE(j["completed"].get<bool>());
  EXPECT_TRUE(j["stop_reason"].is_null());
  EXPECT_EQ(j["log"], log);
  std::ifstream in(log);
  std::size_t rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_GE(rows, j["cycles"].get<std::size_t>());
  // Clean shutdown on SIGTERM.
  EXPECT_EQ(sim.stop(SIGTERM), 0);
  ::unlink(drives.c_str());
  ::unlink(log.c_str());
}

// Issue 23 end to end: dualcrane-drivesim --hoists and drivesim-hoists.json (four drives over
// TCP); the tandem-hoisting preset's move (10 m, both ropes 10 -> 6 m during it) completes with
// the hoists driven in the same cycles as the trolleys, and the log's measured ropes (the
// hoists' positions) end at 6 m.
TEST(RunCli, AHoistingMoveRunsOnTheSimulatorsHoistDrives) {
  Background sim({kSim, "--listen", "127.0.0.1:0", "--quiet", "--hoists"}, "unit ids 1 and 2",
                 5000);
  ASSERT_TRUE(sim.ok()) << sim.log();
  const int port = sim_port(sim.log());
  ASSERT_GT(port, 0) << sim.log();
  const auto drives = drivesim_drives_file(
      temp("hoists.json"), port, [](json& d) { outcome_margins(d); }, "drivesim-hoists.json");
  const auto log = temp("hoists.csv");
  const auto r = run_process(
      {kCli, "run", kPresets + "/tandem-hoisting.json", "--drives", drives, "--log", log, "--json"},
      60000);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto j = json::parse(r.out);
  EXPECT_TRUE(j["completed"].get<bool>()) << r.out;
  std::ifstream in(log);
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::vector<std::string> names, cells;
  for (std::stringstream h(header); std::getline(h, line, ',');) names.push_back(line);
  for (std::stringstream c(last); std::getline(c, line, ',');) cells.push_back(line);
  const auto col = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name << " in " << header;
    const auto k = static_cast<std::size_t>(it - names.begin());
    return k < cells.size() && !cells[k].empty() ? std::stod(cells[k]) : NAN;
  };
  EXPECT_NEAR(col("l1_meas_m"), 6.0, 0.01) << last;
  EXPECT_NEAR(col("l2_meas_m"), 6.0, 0.01) << last;
  EXPECT_EQ(sim.stop(SIGTERM), 0);
  ::unlink(drives.c_str());
  ::unlink(log.c_str());
}

// A fault injected into crane 2's hoist drive (unit 4) during the hoisting move stops the run:
// exit 3, drive_fault, the hoist named; and drive=3|4 needs --hoists.
TEST(RunCli, AHoistDriveFaultStopsTheHoistingMove) {
  Background sim({kSim, "--listen", "127.0.0.1:0", "--quiet", "--hoists", "--fault",
                  "drive=4,at=3.0,code=0x2310"},
                 "unit ids 1 and 2", 5000);
  ASSERT_TRUE(sim.ok()) << sim.log();
  const int port = sim_port(sim.log());
  ASSERT_GT(port, 0) << sim.log();
  const auto drives = drivesim_drives_file(
      temp("hoist-fault.json"), port, [](json& d) { outcome_margins(d); }, "drivesim-hoists.json");
  const auto r = run_process(
      {kCli, "run", kPresets + "/tandem-hoisting.json", "--drives", drives, "--json"}, 60000);
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  const auto j = parse_summary(r.out);
  EXPECT_EQ(j.value("stop_reason", json()), "drive_fault") << r.out;
  EXPECT_NE(r.err.find("hoist2"), std::string::npos) << r.err;
  EXPECT_EQ(sim.stop(SIGTERM), 0);
  ::unlink(drives.c_str());
  const auto bad = run_process({kSim, "--stall", "drive=3,at=1"}, 5000);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("served with --hoists"), std::string::npos) << bad.err;
}

TEST(RunCli, InjectedFaultExitsThreeWithTheReason) {
  auto sim = start_drivesim({"--fault", "drive=2,at=1.0,code=0x2310"});
  ASSERT_TRUE(sim.ok()) << sim.log();
  const auto drives = tcp_drives_file(sim_port(sim.log()), "fault.json");
  const auto log = temp("fault.csv");
  const auto r = run_process(short_move({"--drives", drives, "--log", log, "--json"}), 30000);
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  const auto j = json::parse(r.out);
  expect_summary_keys(j);
  EXPECT_FALSE(j["completed"].get<bool>());
  EXPECT_EQ(j["stop_reason"], "drive_fault");
  EXPECT_NE(r.err.find("0x2310 Continuous over-current"), std::string::npos) << r.err;
  // The log was written up to and through the stop.
  std::ifstream in(log);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(all.find("drive_fault"), std::string::npos);
  EXPECT_EQ(sim.stop(SIGINT), 0);
  ::unlink(drives.c_str());
  ::unlink(log.c_str());
}

TEST(RunCli, NoSimulatorListeningIsAStop) {
  const auto drives = tcp_drives_file(1, "nobody.json");  // port 1: nothing listens
  const auto r = run_process(short_move({"--drives", drives, "--json"}), 30000);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(json::parse(r.out)["stop_reason"], "link_lost");
  ::unlink(drives.c_str());
}

TEST(Drivesim, RejectsBadFaultFlags) {
  const auto r = run_process({kSim, "--fault", "drive=3,at=1"}, 5000);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--fault drive = 3"), std::string::npos) << r.err;
  const auto h = run_process({kSim, "--help"}, 5000);
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("--drop-link-at"), std::string::npos);
}

TEST(RunCli, HelpListsTheShippedDrivesFiles) {
  const auto r = run_process({kCli, "run", "--help"}, 10000);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kDrives)) {
    if (e.path().extension() != ".json") continue;
    ++n;
    EXPECT_NE(r.out.find(e.path().filename().string()), std::string::npos)
        << e.path().filename() << " is shipped but not offered in `run --help`:\n"
        << r.out;
  }
  EXPECT_GT(n, 0u);
}

// ---- every catchable end is a quick stop of both --------------------------------------------

class RunCliStopSignal : public ::testing::TestWithParam<int> {};

TEST_P(RunCliStopSignal, QuickStopsBothConfirmsStandstillAndPrintsTheSummary) {
  const int sig = GetParam();
  LongMove m("signal");
  ASSERT_TRUE(m.sim.ok()) << m.sim.log();
  ASSERT_TRUE(m.probe.ok());
  ModbusProbe& probe = m.probe;
  const std::string& log = m.log;

  Child run({kCli, "run", m.config, "--drives", m.drives, "--log", log, "--json"});
  // Near the 0.5 m/s cruise, not in the first millimetres.
  ASSERT_TRUE(wait_moving(probe, 0.3)) << run.finish(1000).err;
  const double x1_moving = probe.read(1).x_m;
  const auto t_signal = Clock::now();
  run.signal(sig);
  const auto r = run.wait(20000);
  ASSERT_TRUE(r) << strsignal(sig) << ": still running 20 s later\n" << run.err();
  // A signal is the operator's stop, shaped (docs/stops.md): from 0.5 m/s the ramp at 2 m/s^2
  // (0.25 s) through the config's ZV shaper (T/2 = 0.74 s), then the quick stop at rest; the
  // rest is margin for a loaded machine.
  EXPECT_LE(seconds(t_signal, run.exited_at()), 3.0);
  EXPECT_EQ(r->signal, 0) << "killed by " << strsignal(r->signal);
  EXPECT_EQ(r->exit_code, 3) << r->err;
  // Standstill was confirmed before the process ended, and the simulator agrees.
  expect_quick_stopped_by_the_master(probe);
  const auto d1 = probe.read(1);
  // It goes on by v^2 / 2a + v x (the shaper's mean delay, T/4) = 0.06 + 0.18 m, plus the
  // distance covered between the reading and the signal.
  EXPECT_LT(d1.x_m, x1_moving + 0.35) << "trolley 1 went on after the signal";
  EXPECT_LT(d1.x_m, 2.5) << "the move was not stopped";
  // The summary is printed.
  const auto j = parse_summary(r->out);
  expect_summary_keys(j);
  EXPECT_FALSE(j.value("completed", true));
  EXPECT_EQ(j.value("stop_reason", json()), "operator_stop") << r->out;
  EXPECT_NE(j.value("stop_message", std::string()).find(signal_name(sig)), std::string::npos)
      << r->out;
  EXPECT_EQ(j.value("log", json()), log);
  // The log records the stop, naming the signal.
  expect_log_records(log, signal_name(sig));
}

// SIGUSR1 and the real-time signals would end the process by default: a script's `kill -USR1`
// or a timer must not leave the trolleys moving either.
INSTANTIATE_TEST_SUITE_P(Signals, RunCliStopSignal,
                         ::testing::Values(SIGINT, SIGTERM, SIGHUP, SIGTSTP, SIGUSR1, SIGRTMIN + 1),
                         [](const ::testing::TestParamInfo<int>& i) {
                           std::string n = signal_name(i.param);
                           n.erase(std::remove(n.begin(), n.end(), '+'), n.end());
                           return n;
                         });

// SIGQUIT (Ctrl-\) is the E-STOP, and so is a second stop request during the shaped stop: both
// get the quick stop at once, and the summary says estop.
struct QuickStopCase {
  const char* name;
  std::vector<int> signals;
};

class RunCliQuickStop : public ::testing::TestWithParam<QuickStopCase> {};

TEST_P(RunCliQuickStop, IsTheEStop) {
  LongMove m("estop");
  ASSERT_TRUE(m.sim.ok()) << m.sim.log();
  ASSERT_TRUE(m.probe.ok());
  ModbusProbe& probe = m.probe;

  Child run({kCli, "run", m.config, "--drives", m.drives, "--log", m.log, "--json"});
  ASSERT_TRUE(wait_moving(probe, 0.3)) << run.finish(1000).err;
  for (const int sig : GetParam().signals) {
    run.signal(sig);
    std::this_thread::sleep_for(50ms);  // the second one during the shaped stop
  }
  const auto r = run.wait(20000);
  ASSERT_TRUE(r) << "still running 20 s later\n" << run.err();
  EXPECT_EQ(r->signal, 0) << "killed by " << strsignal(r->signal);
  EXPECT_EQ(r->exit_code, 3) << r->err;
  expect_quick_stopped_by_the_master(probe);
  const auto j = parse_summary(r->out);
  EXPECT_EQ(j.value("stop_reason", json()), "estop") << r->out << r->err;
  EXPECT_NE(j.value("stop_message", std::string()).find(signal_name(GetParam().signals.back())),
            std::string::npos)
      << r->out;
  expect_log_records(m.log, signal_name(GetParam().signals.back()));
}

INSTANTIATE_TEST_SUITE_P(Signals, RunCliQuickStop,
                         ::testing::Values(QuickStopCase{"SIGQUIT", {SIGQUIT}},
                                           QuickStopCase{"TwoSIGINT", {SIGINT, SIGINT}},
                                           QuickStopCase{"SIGTERMThenSIGUSR1", {SIGTERM, SIGUSR1}}),
                         [](const ::testing::TestParamInfo<QuickStopCase>& i) {
                           return std::string(i.param.name);
                         });

// `dualcrane run ... 2>&1 | tee run.txt`, then Ctrl-C: tee dies with the same SIGINT, and every
// later write of the run goes to a pipe nobody reads.
TEST(RunCli, CtrlCWithItsOutputPipeClosedStillQuickStops) {
  LongMove m("tee");
  ASSERT_TRUE(m.sim.ok()) << m.sim.log();
  ASSERT_TRUE(m.probe.ok());
  ModbusProbe& probe = m.probe;
  SpawnOptions o;
  o.merge_err_into_out = true;
  Child run({kCli, "run", m.config, "--drives", m.drives}, o);
  ASSERT_TRUE(wait_moving(probe, 0.3)) << run.finish(1000).out;
  run.close_output();
  const auto t_signal = Clock::now();
  run.signal(SIGINT);
  const auto r = run.wait(20000);
  ASSERT_TRUE(r) << "still running 20 s after SIGINT";
  EXPECT_EQ(r->signal, 0) << "killed by " << strsignal(r->signal);
  EXPECT_EQ(r->exit_code, 3);
  EXPECT_LE(seconds(t_signal, run.exited_at()), 2.0);
  expect_quick_stopped_by_the_master(probe);
}

// ---- connecting and arming are cancelled at once ---------------------------------------------

TEST(RunCli, SigintWhileConnectingEndsAtOnce) {
  TempFiles files;
  SilentListener nobody(true);  // connects to it hang
  const auto& config = files.add(move_config("connect-move.json", 0.3, 0.4, 0.5));
  const auto& drives = files.add(drives_file(nobody.port(), "connect.json", [](json& d) {
    for (auto& x : d["drives"]) x["connect_timeout_ms"] = 30000;
  }));
  Child run({kCli, "run", config, "--drives", drives, "--json"});
  ASSERT_TRUE(run.wait_for_err("connecting", 10000)) << run.err();
  std::this_thread::sleep_for(300ms);  // well inside the 30 s connect
  ASSERT_FALSE(run.wait(0)) << "ended by itself: " << run.err();
  const auto t_signal = Clock::now();
  run.signal(SIGINT);
  const auto r = run.wait(40000);
  ASSERT_TRUE(r);
  EXPECT_LE(seconds(t_signal, run.exited_at()), 2.0)
      << "SIGINT while connecting waited for the connect timeout";
  EXPECT_EQ(r->signal, 0);
  EXPECT_EQ(r->exit_code, 3) << r->err;
  const auto j = parse_summary(r->out);
  EXPECT_EQ(j.value("stop_reason", json()), "operator_stop") << r->out;
  EXPECT_NE(j.value("stop_message", std::string()).find("SIGINT"), std::string::npos) << r->out;
}

TEST(RunCli, SigintWhileArmingStartsNothing) {
  TempFiles files;
  auto sim = start_drivesim();
  ASSERT_TRUE(sim.ok()) << sim.log();
  const int port = sim_port(sim.log());
  ModbusProbe probe(port);
  ASSERT_TRUE(probe.ok());
  const auto a0 = probe.read(1), b0 = probe.read(2);
  ASSERT_TRUE(a0.ok && b0.ok);
  // 100 ms cycles: the enable sequence (watchdog, 0x06, 0x07, 0x0F, one step per cycle) takes
  // several hundred ms, and the signal comes as it begins.
  const auto& config = files.add(move_config("arm-move.json", 1.0, 0.5, 1.0));
  const auto& drives = files.add(drives_file(port, "arm.json", [](json& d) {
    d["cycle_period_ms"] = 100;
    for (auto& x : d["drives"]) {
      x["comm_loss_timeout_ms"] = 1000;
      x["reply_timeout_ms"] = 80;
    }
  }));
  Child run({kCli, "run", config, "--drives", drives, "--json"});
  ASSERT_TRUE(run.wait_for_err("arming", 20000)) << run.err();
  // Into the enable sequence: a drive has left switch on disabled (0x06 shutdown arrived). On a
  // slow machine the window may be missed; the signal then comes later in arming, or after it.
  wait_until(
      [&] {
        const auto a = probe.read(1), b = probe.read(2);
        return (a.ok && (a.status & 0x4F) != 0x40) || (b.ok && (b.status & 0x4F) != 0x40);
      },
      3000);
  const auto t_signal = Clock::now();
  run.signal(SIGINT);
  const auto r = run.wait(20000);
  ASSERT_TRUE(r) << run.err();
  EXPECT_LE(seconds(t_signal, run.exited_at()), 2.0);
  EXPECT_EQ(r->signal, 0);
  EXPECT_EQ(r->exit_code, 3) << r->err;
  const auto j = parse_summary(r->out);
  EXPECT_FALSE(j.value("completed", true));
  EXPECT_EQ(j.value("stop_reason", json()), "operator_stop") << r->out;
  // No setpoint moved either trolley: they stand where they stood.
  const auto a1 = probe.read(1), b1 = probe.read(2);
  ASSERT_TRUE(a1.ok && b1.ok);
  EXPECT_NEAR(a1.x_m, a0.x_m, 1e-4);
  EXPECT_NEAR(b1.x_m, b0.x_m, 1e-4);
  EXPECT_FALSE(a1.operation_enabled());
  EXPECT_FALSE(b1.operation_enabled());
}

// ---- the run log is settled before any drive is touched ---------------------------------------

TEST(RunCli, BadLogPathIsBadInputAndNothingIsConnected) {
  TempFiles files;
  SilentListener drives_host(false);  // counts connections, answers nothing
  const auto& config = files.add(move_config("log-move.json", 0.3, 0.4, 0.5));
  const auto& drives = files.add(drives_file(drives_host.port(), "log-drives.json"));
  const auto& folder = files.add(temp("log-folder"));
  std::filesystem::create_directory(folder);
  const auto& fifo = files.add(temp("log.fifo"));
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto& link = files.add(temp("config-link.csv"));
  std::filesystem::create_symlink(config, link);
  const std::string config_text = [&] {
    std::ifstream in(config);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }();
  const std::string missing = temp("no-such-folder") + "/run.csv";
  for (const std::string& bad :
       {std::string("/dev/full"), folder, fifo, config, drives, link, missing}) {
    SCOPED_TRACE("--log " + bad);
    const auto r = run_process({kCli, "run", config, "--drives", drives, "--log", bad}, 15000);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(bad), std::string::npos) << "the message must name the path:\n" << r.err;
    EXPECT_FALSE(drives_host.connected()) << "connected to the drives before refusing the log";
  }
  std::ifstream in(config);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()),
            config_text)
      << "the config file was overwritten";
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
}

TEST(RunCli, LogWriteErrorDuringTheMoveStopsBoth) {
  LongMove m("fsize");
  ASSERT_TRUE(m.sim.ok()) << m.sim.log();
  ASSERT_TRUE(m.probe.ok());
  ModbusProbe& probe = m.probe;
  // Room for the header and ~100 rows (~2 s of the ~8 s move), then EFBIG.
  SpawnOptions o;
  o.file_size_limit = 16 * 1024;
  Child run({kCli, "run", m.config, "--drives", m.drives, "--log", m.log, "--json"}, o);
  const auto r = run.wait(40000);
  ASSERT_TRUE(r) << run.err();
  EXPECT_EQ(r->signal, 0) << "killed by " << strsignal(r->signal);
  EXPECT_EQ(r->exit_code, 3) << r->out << r->err;
  const auto j = parse_summary(r->out);
  EXPECT_EQ(j.value("stop_reason", json()), "log_failed") << r->out;
  expect_quick_stopped_by_the_master(probe);
  EXPECT_LT(probe.read(1).x_m, 2.9) << "the move ran to its end";
  EXPECT_LE(std::filesystem::file_size(m.log), 16u * 1024u);
}

// ---- one master at a time ---------------------------------------------------------------------

TEST(Drivesim, SingleMasterRefusesWritesFromASecondConnection) {
  auto sim = start_drivesim({"--single-master"});
  ASSERT_TRUE(sim.ok()) << sim.log();
  const int port = sim_port(sim.log());
  auto first = std::make_unique<ModbusProbe>(port);
  ModbusProbe second(port);
  ASSERT_TRUE(first->ok() && second.ok());
  EXPECT_EQ(first->write_register(1, 11, 500), 0);
  EXPECT_EQ(second.write_register(1, 11, 700), 0x06) << "SERVER DEVICE BUSY expected";
  EXPECT_TRUE(second.read(1).ok) << "reads are for everybody";
  EXPECT_EQ(second.write_register(2, 11, 700), 0) << "unit 2 had no master yet";
  EXPECT_EQ(first->write_register(2, 11, 500), 0x06);
  {
    ModbusProbe third(port);
    EXPECT_EQ(third.write_register(1, 11, 900), 0x06);
  }
  // The owner hangs up: the next connection that writes takes over.
  first = std::make_unique<ModbusProbe>(port);
  ASSERT_TRUE(wait_until([&] { return second.write_register(1, 11, 800) == 0; }, 5000));
  EXPECT_EQ(first->write_register(1, 11, 500), 0x06);
}

TEST(Drivesim, WithoutSingleMasterEveryConnectionMayWrite) {
  auto sim = start_drivesim();
  ASSERT_TRUE(sim.ok()) << sim.log();
  const int port = sim_port(sim.log());
  ModbusProbe first(port), second(port);
  EXPECT_EQ(first.write_register(1, 11, 500), 0);
  EXPECT_EQ(second.write_register(1, 11, 700), 0);
}

// A second `dualcrane run` started while the first moves the trolleys.
struct TwoRuns {
  ProcessResult first, second;
};
TwoRuns second_run_during_a_move(const std::vector<std::string>& sim_flags) {
  TempFiles files;
  auto sim = start_drivesim(sim_flags);
  EXPECT_TRUE(sim.ok()) << sim.log();
  const int port = sim_port(sim.log());
  const auto& config = files.add(move_config("two-move.json", 3.0));
  // Which master wins is the point, not the timing: ASan's slow start of a run once let the
  // drive watchdog fault the first run before it moved.
  const auto& drives = files.add(drives_file(port, "two.json", outcome_margins));
  ModbusProbe probe(port);
  Child first({kCli, "run", config, "--drives", drives, "--json"});
  TwoRuns out;
  if (!wait_moving(probe)) {
    ADD_FAILURE() << "the first run did not start moving";
    out.first = first.finish(1000);
    return out;
  }
  out.second = run_process({kCli, "run", config, "--drives", drives, "--json"}, 30000);
  out.first = first.finish(40000);
  return out;
}

TEST(RunCli, SingleMasterSecondRunIsRefusedWhileTheFirstCompletes) {
  const auto r = second_run_during_a_move({"--single-master"});
  EXPECT_EQ(r.second.exit_code, 3) << r.second.out << r.second.err;
  const auto j2 = parse_summary(r.second.out);
  EXPECT_FALSE(j2.value("completed", true));
  const auto why = lower(j2.value("stop_message", std::string()));
  EXPECT_TRUE(why.find("busy") != std::string::npos ||
              why.find("another master") != std::string::npos)
      << r.second.out;
  EXPECT_EQ(r.first.exit_code, 0) << r.first.out << r.first.err;
  EXPECT_TRUE(parse_summary(r.first.out).value("completed", false)) << r.first.out;
}

// Without --single-master the drives take anybody's writes: the controllers must see each other.
// At most one run completes; each other run exits 3, and at least one of them says why: refused
// at arm (a drive enabled by another master) or stopped with foreign_master. With `strict`, every
// run that did not complete says so (when one run was already moving, the other's refusal is
// the only thing that happens); started together, the second to notice may instead see the
// first one's quick stop (drive_state_lost).
void expect_at_most_one_master(const TwoRuns& r, bool strict) {
  int completed = 0, recognised = 0, stopped = 0;
  for (const auto* p : {&r.first, &r.second}) {
    const auto j = parse_summary(p->out);
    if (j.value("completed", false)) {
      ++completed;
      EXPECT_EQ(p->exit_code, 0);
      continue;
    }
    ++stopped;
    EXPECT_EQ(p->exit_code, 3) << p->out << p->err;
    const auto reason = j.value("stop_reason", json());
    const auto why = lower(j.value("stop_message", std::string()));
    const bool named = reason == "foreign_master" ||
                       (reason == "arm_refused" && why.find("another master") != std::string::npos);
    if (named) ++recognised;
    if (strict) {
      EXPECT_TRUE(named) << p->out;
    }
  }
  EXPECT_LE(completed, 1) << r.first.out << r.second.out;
  if (stopped > 0) {
    EXPECT_GE(recognised, 1) << "no run recognised the other master:\n"
                             << r.first.out << r.second.out;
  }
}

TEST(RunCli, TwoMastersOneStartedDuringTheOthersMove) {
  expect_at_most_one_master(second_run_during_a_move({}), true);
}

TEST(RunCli, TwoMastersStartedTogether) {
  TempFiles files;
  auto sim = start_drivesim();
  ASSERT_TRUE(sim.ok()) << sim.log();
  const int port = sim_port(sim.log());
  // Different moves, so their setpoints part within the first second.
  const auto& c1 = files.add(move_config("together-1.json", 1.5));
  const auto& c2 = files.add(move_config("together-2.json", 2.5, 0.7, 0.8));
  const auto& drives = files.add(drives_file(port, "together.json", outcome_margins));
  Child a({kCli, "run", c1, "--drives", drives, "--json"});
  Child b({kCli, "run", c2, "--drives", drives, "--json"});
  TwoRuns r;
  r.first = a.finish(40000);
  r.second = b.finish(40000);
  expect_at_most_one_master(r, false);
}

// A stop latches in the drives: the next run refuses to arm, until `dualcrane reset` has been
// confirmed by both drives; then a run completes.
TEST(RunCli, AStopLatchesUntilAConfirmedReset) {
  LongMove m("latch", outcome_margins);
  ASSERT_TRUE(m.sim.ok()) << m.sim.log();
  ASSERT_TRUE(m.probe.ok());
  const std::string &config = m.config, &drives = m.drives;
  ModbusProbe& probe = m.probe;
  {
    Child run({kCli, "run", config, "--drives", drives, "--json"});
    ASSERT_TRUE(wait_moving(probe, 0.3)) << run.finish(1000).err;
    run.signal(SIGINT);
    const auto r = run.wait(20000);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->exit_code, 3) << r->err;
  }
  const auto x_stopped = probe.read(1).x_m;
  const auto refused = run_process({kCli, "run", config, "--drives", drives, "--json"}, 30000);
  EXPECT_EQ(refused.exit_code, 3) << refused.err;
  EXPECT_NE(refused.err.find("fault reset first"), std::string::npos) << refused.err;
  EXPECT_NEAR(probe.read(1).x_m, x_stopped, 1e-4) << "a latched drive moved";

  const auto reset = run_process({kCli, "reset", "--drives", drives, "--json"}, 30000);
  EXPECT_EQ(reset.exit_code, 0) << reset.err;
  const auto j = parse_summary(reset.out);
  EXPECT_TRUE(j.value("reset", false)) << reset.out;

  const auto& short_config = m.files.add(move_config("latch-short.json", 0.2));
  const auto ok = run_process({kCli, "run", short_config, "--drives", drives, "--json"}, 60000);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(parse_summary(ok.out).value("completed", false)) << ok.out;
}

TEST(RunCli, ResetIsNotConfirmedWithoutBothDrives) {
  TempFiles files;
  const auto& drives = files.add(drives_file(1, "nobody.json"));  // nothing listens on port 1
  const auto r = run_process({kCli, "reset", "--drives", drives}, 30000);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.out.find("NOT confirmed"), std::string::npos) << r.out;
}

namespace {

// The two angle cells of a run log line, counted from its end: before the two hook-load and
// the two reference cells (the events cell before them may hold commas of its own).
std::pair<std::string, std::string> theta_cells(const std::string& line) {
  auto end = line.size();
  // After them: the hook loads, the references sent, the rope lengths, the rest angle and the
  // hoists' six cells.
  for (int k = 0; k < 13; ++k) end = line.rfind(',', end - 1);
  const auto b = line.rfind(',', end - 1);
  const auto a = line.rfind(',', b - 1);
  return {line.substr(a + 1, b - a - 1), line.substr(b + 1, end - b - 1)};
}

}  // namespace

// A plant that differs from the run's config (rope 10.7 m, the config says 10 m) serves its own
// swing: a run against it records the rope hanging where 10.7 m ropes hang.
TEST(Drivesim, AMismatchedPlantServesItsSwingToARun) {
  Background sim({kSim, "--listen", "127.0.0.1:0", "--quiet", "--set", "crane.rope_length=10.7",
                  "--swing-damping", "0.01", "--sensor-noise-deg", "0.05", "--seed", "3"},
                 "unit ids 1 and 2", 5000);
  ASSERT_TRUE(sim.ok()) << sim.log();
  EXPECT_NE(sim.log().find("rope 10.7 m"), std::string::npos) << sim.log();
  EXPECT_NE(sim.log().find("linearised period"), std::string::npos) << sim.log();
  // Travel for the move, and tcp_drives_file's margins for a loaded machine.
  const auto drives = drives_file(sim_port(sim.log()), "plant.json", [](json& d) {
    d["missed_reply_cycles"] = 8;
    for (auto& x : d["drives"]) {
      x["reply_timeout_ms"] = 20;
      x["comm_loss_timeout_ms"] = 1000;
    }
  });
  const auto config =
      trapezoid_config(temp("plant-config.json"), "paper-simulation.json", 0.3, 0.3, 0.5);
  const auto log = temp("plant.csv");
  // A ZV shaper for the config's 10 m ropes, and a hold of two of their periods to fit the
  // residual over.
  const auto r = run_process({kCli, "run", config, "--drives", drives, "--log", log, "--set",
                              "shaper.type=zv", "--hold", "8", "--json"},
                             60000);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  // The crane is not the config's: the residual its shaper leaves on it is one the 10 m
  // prediction does not have, and it swings with the longer ropes' period (sqrt(10.7/10) to
  // within the geometry's share: drivesim says which).
  const json j = json::parse(r.out);
  const json& measured = j["measured"];
  const json& predicted = j["predicted"];
  ASSERT_TRUE(measured["residual_swing_deg"].is_number()) << r.out;
  ASSERT_TRUE(predicted["residual_swing_deg"].is_number()) << r.out;
  const double got = measured["residual_swing_deg"].get<double>();
  const double want = predicted["residual_swing_deg"].get<double>();
  std::cout << "[ rope 10.7 ] residual measured " << got << " deg, predicted " << want
            << " deg; period " << measured["fitted_period_s"] << " s against "
            << predicted["fitted_period_s"] << " s\n";
  EXPECT_GT(got, 5 * want + 0.02) << r.out;
  EXPECT_GT(got, 5 * measured["residual_sigma_deg"].get<double>()) << r.out;
  std::smatch period;
  const std::string sim_log = sim.log();
  ASSERT_TRUE(std::regex_search(sim_log, period, std::regex("linearised period ([0-9.]+) s")));
  const double truth = std::stod(period[1].str());
  EXPECT_NEAR(measured["fitted_period_s"].get<double>(), truth, 0.02 * truth) << r.out;
  EXPECT_GT(truth, 1.05 * predicted["fitted_period_s"].get<double>()) << "not the config's";
  std::ifstream in(log);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(theta_cells(header),
            std::make_pair(std::string("theta1_meas_deg"), std::string("theta2_meas_deg")));
  // At rest before the move: asin((D - 2a) / 2l) for D = 6 m, a = 1 m, l = 10.7 m (10 m would
  // give 11.54 deg), within the sensor noise.
  const double eq = std::asin(4.0 / 21.4) * 180.0 / M_PI;
  const auto [t1, t2] = theta_cells(first);
  ASSERT_FALSE(t1.empty()) << first;
  EXPECT_NEAR(std::stod(t1), eq, 0.3) << first;
  EXPECT_NEAR(std::stod(t2), -eq, 0.3) << first;
  std::size_t rows = 1;
  for (std::string line; std::getline(in, line); ++rows) {
    ASSERT_FALSE(theta_cells(line).first.empty()) << "row " << rows << ": " << line;
  }
  EXPECT_GT(rows, 10u);
  EXPECT_EQ(sim.stop(SIGTERM), 0);
  ::unlink(drives.c_str());
  ::unlink(config.c_str());
  ::unlink(log.c_str());
}

TEST(Drivesim, BadPlantFlagsAreBadInput) {
  const auto key = run_process({kSim, "--set", "crane.rope_lenght=10"}, 5000);
  EXPECT_EQ(key.exit_code, 2) << key.err;
  EXPECT_NE(key.err.find("--set crane.rope_lenght"), std::string::npos) << key.err;
  EXPECT_NE(key.err.find("crane.rope_length"), std::string::npos) << "allowed keys: " << key.err;
  const auto value = run_process({kSim, "--set", "crane.rope_length=-1"}, 5000);
  EXPECT_EQ(value.exit_code, 2) << value.err;
  EXPECT_NE(value.err.find("crane.rope_length = -1"), std::string::npos) << value.err;
  EXPECT_NE(value.err.find("allowed"), std::string::npos) << value.err;
  const auto other = run_process({kSim, "--set", "move.alpha=3"}, 5000);
  EXPECT_EQ(other.exit_code, 2) << other.err;
  const auto damping = run_process({kSim, "--swing-damping", "0.9"}, 5000);
  EXPECT_EQ(damping.exit_code, 2) << damping.err;
  EXPECT_NE(damping.err.find("--swing-damping = 0.9"), std::string::npos) << damping.err;
  // Trolleys 30 m apart: the paper's 10 m ropes cannot hold the payload there.
  const auto reach = run_process({kSim, "--x2", "30"}, 5000);
  EXPECT_EQ(reach.exit_code, 2) << reach.err;
  EXPECT_NE(reach.err.find("--x2 30 m"), std::string::npos) << reach.err;
  const auto help = run_process({kSim, "--help"}, 5000);
  EXPECT_NE(help.out.find("12-13 swing"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--sensor-noise-deg"), std::string::npos);
}

// ---- absolute targets, return, hook loads ---------------------------------------------------

TEST(RunCli, ATargetOutsideTheTravelIsRefusedBeforeAnythingIsConnected) {
  const auto r = run_process({kCli, "run", kPresets + "/paper-simulation.json", "--drives",
                              kDrives + "/sim.json", "--to", "30"},
                             30000);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--to = 30 m is out of range (allowed: -1 <= value <= 20 m"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("connecting"), std::string::npos) << r.err;
}

TEST(RunCli, DryRunToATargetPlansFromWhereTheTrolleysStand) {
  const auto r = run_process({kCli, "run", kPresets + "/paper-simulation.json", "--drives",
                              kDrives + "/sim.json", "--to", "-0.5", "--dry-run", "--json"},
                             30000);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = json::parse(r.out);
  EXPECT_TRUE(j["plan_ok"].get<bool>());
  EXPECT_DOUBLE_EQ(j["plan"]["x1_start_m"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["plan"]["target_x1_m"].get<double>(), -0.5);
  EXPECT_NEAR(j["plan"]["distance_m"].get<double>(), -0.5, 1e-5);
}

TEST(RunCli, ReturnGoesBackToWhereTheLoggedRunStarted) {
  // A log whose run started at x1 = 1.25 m: --return plans the move there.
  const auto log = temp("previous.csv");
  std::ofstream(log) << "t_s,x1_act_m,x2_act_m,v1_act_m_s,v2_act_m_s\n"
                        "0,1.25,7.25,0,0\n0.02,1.26,7.26,0.5,0.5\n";
  auto r = run_process({kCli, "run", kPresets + "/paper-simulation.json", "--drives",
                        kDrives + "/sim.json", "--return", log, "--dry-run", "--json"},
                       30000);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_DOUBLE_EQ(json::parse(r.out)["plan"]["target_x1_m"].get<double>(), 1.25);
  std::ofstream(log) << "t_s,theta1_meas_deg\n0,11.5\n0.02,11.6\n";
  r = run_process({kCli, "run", kPresets + "/paper-simulation.json", "--drives",
                   kDrives + "/sim.json", "--return", log, "--dry-run"},
                  30000);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no x1_act_m column"), std::string::npos) << r.err;
  ::unlink(log.c_str());
}

// The log a run returns by is an input: `--log` naming it (by any spelling) would overwrite it
// with the run that reads it. Refused before anything is connected, naming both options.
TEST(RunCli, ALogThatIsTheReturnRecordIsRefused) {
  TempFiles files;
  SilentListener drives_host(false);
  const auto& config = files.add(move_config("return-move.json", 0.3, 0.4, 0.5));
  const auto& drives = files.add(drives_file(drives_host.port(), "return-drives.json"));
  const auto& log = files.add(temp("return.csv"));
  const std::string text =
      "t_s,x1_act_m,x2_act_m,v1_act_m_s,v2_act_m_s\n0,1.25,1.88,0,0\n0.02,1.26,1.89,0.5,0.5\n";
  std::ofstream(log) << text;
  const auto& link = files.add(temp("return-link.csv"));
  std::filesystem::create_symlink(log, link);
  for (const std::string& same : {log, link}) {
    SCOPED_TRACE("--log " + same);
    const auto r = run_process(
        {kCli, "run", config, "--drives", drives, "--return", log, "--log", same}, 15000);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--log"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--return"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("same file"), std::string::npos) << r.err;
    EXPECT_FALSE(drives_host.connected()) << "connected to the drives before refusing";
    std::ifstream in(log);
    EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()),
              text)
        << "the record --return reads was overwritten";
  }
}

// calibrate reads its record back to identify the crane, then writes the config: one path for
// both would replace the record with the config.
TEST(CalibrateCli, WriteOverTheLogIsRefused) {
  TempFiles files;
  SilentListener drives_host(false);
  const auto& drives = files.add(drives_file(drives_host.port(), "calibrate-drives.json"));
  const auto& out = files.add(temp("calibrate-same.csv"));
  for (const bool exists : {false, true}) {
    SCOPED_TRACE(exists ? "existing file" : "new file");
    if (exists) std::ofstream(out) << "t_s\n0\n";
    const auto r = run_process({kCli, "calibrate", kPresets + "/paper-experiment.json", "--drives",
                                drives, "--log", out, "--write", out},
                               15000);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--log"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--write"), std::string::npos) << r.err;
    EXPECT_FALSE(drives_host.connected()) << "connected to the drives before refusing";
    EXPECT_EQ(std::filesystem::exists(out), exists);
  }
}

TEST(RunCli, AMoveOverACranesRatedLoadIsRefusedBeforeAnythingIsEnabled) {
  // The paper's 1000 kg on two ropes at 11.5 deg: 5.0 kN each when still; crane 2 rated 6 kN,
  // x 0.8 = 4.8 kN. Every other limit holds (the dry run of the same move passes).
  const auto r =
      run_process({kCli, "run", kPresets + "/paper-simulation.json", "--drives",
                   kDrives + "/sim.json", "--set", "crane.rated_loads=[20000,6000]", "--json"},
                  30000);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const auto j = json::parse(r.out);
  EXPECT_EQ(j["stop_reason"], "plan_refused");
  ASSERT_EQ(j["violations"].size(), 1u) << r.out;
  EXPECT_EQ(j["violations"][0]["field"], "crane.rated_loads.1");
  EXPECT_EQ(j["violations"][0]["drive"], 1);
  EXPECT_NE(j["violations"][0]["message"].get<std::string>().find("crane 2"), std::string::npos);
  EXPECT_EQ(r.err.find("arming"), std::string::npos) << r.err;
}

// On dualcrane-drivesim with the experiment's crane (the config's): a move stopped mid-way
// (SIGINT: the drives' quick stop) leaves the load swinging; after a confirmed reset,
// `run --settle` measures the swing and cancels it with one short move.
TEST(RunCli, SettleAfterAStopReducesTheMeasuredSwing) {
  TempFiles files;
  // The stop that leaves the load swinging is the drives' quick stop (a drive fault 3 s into
  // the move, cruising, stops both at once as an E-STOP does); the operator's Stop (SIGINT) is
  // shaped now and leaves little to settle.
  auto sim = start_lab_drivesim({"--fault", "drive=2,at=3.0,code=0x2310"});
  ASSERT_TRUE(sim.ok()) << sim.log();
  const int port = sim_port(sim.log());
  const auto& config = files.add(move_config("settle-move.json", 3.0, 0.3, 0.5));
  const auto& drives = files.add(drives_file(port, "settle.json", [](json& d) {
    d["missed_reply_cycles"] = 8;
    for (auto& x : d["drives"]) {
      x["reply_timeout_ms"] = 20;
      x["comm_loss_timeout_ms"] = 1000;
    }
  }));
  {
    const auto r = run_process({kCli, "run", config, "--drives", drives, "--json"}, 30000);
    ASSERT_EQ(r.exit_code, 3) << r.out << r.err;
    EXPECT_EQ(parse_summary(r.out)["stop_reason"], "drive_fault") << r.out;
  }
  ASSERT_EQ(run_process({kCli, "reset", "--drives", drives, "--json"}, 30000).exit_code, 0);
  const auto r = run_process(
      {kCli, "run", config, "--drives", drives, "--settle", "--hold", "4", "--json"}, 60000);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto j = parse_summary(r.out);
  ASSERT_TRUE(j.contains("settle")) << r.out;
  const double before = j["settle"]["measured_amplitude_deg"].get<double>();
  const double after = j["residual_swing_deg"].get<double>();
  std::cout << "[ settle cli ] measured " << before << " deg, residual " << after << " deg over "
            << j["residual_window_s"] << " s, ratio " << before / after << "\n";
  EXPECT_GT(before, 1.0);
  EXPECT_GE(before / after, 5.0) << r.out;
}

// A fault stop during `jog` ends the jog: once the controller refuses jogs (stopping, latched)
// the script's held command is not sent again every 50 ms (each one a refusal in the log).
TEST(JogCli, AFaultStopEndsTheJogsCommands) {
  TempFiles files;
  auto sim = start_drivesim({"--fault", "drive=2,at=1.0,code=0x2310"});
  ASSERT_TRUE(sim.ok()) << sim.log();
  const int port = sim_port(sim.log());
  const auto& drives = files.add(drives_file(port, "jog-fault.json"));
  const auto& script = files.add(temp("jog-fault-script.csv"));
  std::ofstream(script) << "0,0.2\n5,0\n6,0\n";
  const auto& log = files.add(temp("jog-fault.csv"));
  const auto r = run_process({kCli, "jog", kPresets + "/paper-experiment.json", "--drives", drives,
                              "--script", script, "--log", log, "--json"},
                             30000);
  ASSERT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_EQ(parse_summary(r.out)["stop_reason"], "drive_fault") << r.out;
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("0x2310"), std::string::npos) << "the fault is not in the log";
  // The player looks at the controller's state before each command, so at most the one command
  // already on its way to the controller when the fault came is refused (seen under TSan),
  // never the held command again every 50 ms.
  std::size_t refusals = 0;
  for (auto at = text.find("jog refused"); at != std::string::npos;
       at = text.find("jog refused", at + 1))
    ++refusals;
  EXPECT_LE(refusals, 1u) << "jog commands were sent after the fault stop:\n" << text;
}
