// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A dual-drive controller on two in-process simulated drives whose models the test keeps, so it
// can inject faults and count what each drive received.

#include <boost/asio/io_context.hpp>
#include <fstream>
#include <memory>
#include <sstream>

#include "dualcrane/drivers/controller.hpp"
#include "dualcrane/drivers/simulated_drive.hpp"
#include "test_support.hpp"

namespace dualcrane::drivers::test {

class SimRig {
 public:
  explicit SimRig(DrivesConfig c, std::string log_path = "") : cfg(std::move(c)) {
    for (std::size_t i = 0; i < 2; ++i) {
      models[i] = std::make_shared<DriveModel>(cfg.drives[i].sim, cfg.drives[i].registers,
                                             cfg.drives[i].profile);
    }
    ControllerOptions o;
    o.log_path = std::move(log_path);
    auto m = models;
    o.make_drive = [m](int i, const DriveConfig& dc, boost::asio::io_context& io) {
      return std::make_shared<SimulatedDrive>(io.get_executor(), dc,
                                              m[static_cast<std::size_t>(i)]);
    };
    ctl = std::make_unique<DualDriveController>(cfg, o);
  }

  void connect_and_arm() {
    auto c = ctl->connect();
    const auto rc = get_within(c, std::chrono::seconds(5));
    ASSERT_TRUE(rc.ok) << rc.message;
    auto a = ctl->arm();
    const auto ra = get_within(a, std::chrono::seconds(5));
    ASSERT_TRUE(ra.ok) << ra.message;
  }

  RunSummary run(const MotionPlan& plan,
                 std::chrono::milliseconds limit = std::chrono::seconds(15)) {
    auto f = ctl->start(plan);
    return get_within(f, limit);
  }

  MotionPlan tandem(double distance = 0.3, double v = 0.5, double a = 1.0) const {
    return make_tandem_plan(
        trapezoid(distance, v, a), cfg.drives[0].sim.initial_position_m,
        cfg.drives[1].sim.initial_position_m - cfg.drives[0].sim.initial_position_m);
  }

  bool has_event(const std::string& fragment) const {
    for (const auto& e : ctl->event_log()) {
      if (e.message.find(fragment) != std::string::npos) return true;
    }
    return false;
  }

  DrivesConfig cfg;
  std::array<std::shared_ptr<DriveModel>, 2> models;
  std::unique_ptr<DualDriveController> ctl;
};

inline std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

inline std::string temp_path(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  std::ostringstream o;
  o << (dir ? dir : "/tmp") << "/dualcrane-test-" << ::getpid() << "-" << name;
  return o.str();
}

}  // namespace dualcrane::drivers::test
