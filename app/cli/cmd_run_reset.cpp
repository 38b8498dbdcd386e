// SPDX-License-Identifier: GPL-3.0-or-later
// dualcrane reset: the explicit fault reset that clears a latched stop, confirmed by both drives.
#include <chrono>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "dualcrane/drivers/controller.hpp"

namespace dualcrane::cli {
namespace {

namespace drv = dualcrane::drivers;
using namespace std::chrono_literals;

struct ResetArgs {
  std::string drives;
  bool json = false;
};

template <class T>
bool ready_within(std::future<T>& f, std::chrono::milliseconds limit) {
  return f.wait_for(limit) == std::future_status::ready;
}

void reset_command(const ResetArgs& a, Context& ctx) {
  const drv::DrivesConfig drives = drv::load_drives_config(a.drives);
  drv::DualDriveController ctl(drives);
  const auto report = [&](bool ok, const std::string& message) {
    const auto s = ctl.snapshot();
    if (a.json) {
      auto d = nlohmann::json::array();
      for (const auto& x : s.drives) {
        d.push_back({{"name", x.name}, {"status", x.state_text}, {"fault", x.fault_text}});
      }
      print_json({{"reset", ok}, {"message", message}, {"drives", d}});
    } else {
      for (const auto& x : s.drives) {
        std::printf("%s: %s%s\n", x.name.c_str(), x.state_text.c_str(),
                    x.fault_code ? (" (" + x.fault_text + ")").c_str() : "");
      }
      std::printf("%s\n", ok ? "reset confirmed by both drives: the stop latch is cleared"
                             : ("reset NOT confirmed: " + message).c_str());
    }
    if (!ok) std::fprintf(stderr, "dualcrane reset: %s\n", message.c_str());
    ctx.exit_code = ok ? kOk : kStoppedByFault;
  };
  auto c = ctl.connect();
  // The transports bound the connect by connect_timeout_ms; this only guards against a hang.
  if (!ready_within(c, 60s)) return report(false, "connecting to the drives did not finish");
  if (const auto r = c.get(); !r.ok) return report(false, r.message);
  auto f = ctl.fault_reset();
  if (!ready_within(f, 60s)) return report(false, "the reset did not finish");
  const auto r = f.get();
  report(r.ok, r.message);
}

}  // namespace

void add_reset_command(CLI::App& app, Context& ctx) {
  const auto [cmd, a] = add_command(
      app, ctx, "reset",
      "Fault reset of both trolley drives (control word 0x00, 0x80 edge, 0x00): clears a "
      "latched stop (E-STOP, operator stop, fault) once both drives' status words confirm "
      "neither fault nor quick stop active. Moves nothing. Exit 0 confirmed, 2 bad input, "
      "3 not confirmed.",
      reset_command);
  cmd->add_option("--drives", a->drives, "Drives file (JSON), as for run")->required();
  cmd->add_flag("--json", a->json, "One JSON object on stdout");
}

}  // namespace dualcrane::cli
