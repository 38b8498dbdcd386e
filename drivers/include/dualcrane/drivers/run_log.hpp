// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

// The per-cycle run log (CSV). Flushed to the OS after every row so that whatever stops the
// move, or kills the process, leaves every completed cycle on disk.
namespace dualcrane::drivers {

struct LogRow {
  double t_s = 0;
  std::uint64_t cycle = 0;
  std::array<double, 2> cmd_m{}, act_m{}, cmd_v_m_s{}, act_v_m_s{};
  std::array<std::uint16_t, 2> status{};
  double spacing_error_m = 0;
  bool late = false;
  std::string events;  // "; "-separated, quotes escaped
  // Measured rope angles from the vertical [deg], an empty cell when there was no reading.
  std::array<std::optional<double>, 2> theta_meas_deg{};
  // Measured hook loads of crane 1, crane 2 [N], an empty cell without a hook_load register.
  std::array<std::optional<double>, 2> hook_load_n{};
  // The velocity each drive was last sent [m/s]: a speed drive's reference (shaped speed, lead
  // and trim), a position drive's velocity feed-forward. Calibration fits the drive's lag from
  // it; the commanded speed alone would hide the lead and the trim.
  std::array<double, 2> ref_v_m_s{};
  // Measured rope lengths of crane 1, crane 2 [m], an empty cell without a rope_length_sensor.
  std::array<std::optional<double>, 2> rope_length_m{};
  // Where rope 1 hangs at rest for the measured ropes and the trolleys' spacing [deg] (the
  // supervised crane's; theta1_meas_deg minus it is the swing the supervision sees); empty
  // without a crane.
  std::optional<double> theta1_rest_deg;
  // Each hoist drive's commanded and actual position and actual speed [m, m/s]; empty cells
  // without hoist drives.
  struct Hoist {
    double cmd_m = 0, act_m = 0, act_v_m_s = 0;
  };
  std::array<std::optional<Hoist>, 2> hoist{};
};

class RunLog {
 public:
  RunLog() = default;
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  // Why `path` cannot be a run log, or "" when it can: it must not be one of `protected_paths`
  // (the run's input files, compared by inode) and, if it exists, must be a regular file (never
  // a device, FIFO, socket or directory; symlinks are followed to what they name).
  static std::string path_problem(const std::string& path,
                                  const std::vector<std::string>& protected_paths = {});
  // Checks path_problem(), then creates/truncates `path` and writes the header. Throws
  // std::runtime_error naming the path.
  void open(const std::string& path, const std::vector<std::string>& protected_paths = {});
  bool is_open() const { return f_ != nullptr; }
  const std::string& path() const { return path_; }
  // Flushed to the kernel after each row. Throws std::runtime_error on any write error (disk
  // full, file size limit, I/O error): a run log that silently loses rows is worse than none.
  void write(const LogRow& row);
  // Also to the disk (fdatasync), on a thread of the log's own: the controller calls it on
  // every stop and at the end of a run, and a disk that takes seconds to sync must never delay
  // the quick stops or the setpoints that follow (a drive watchdog would trip first).
  void sync();
  void close();  // flushed to the kernel now, synced to the disk in the background

  static const char* header();

 private:
  void sync_in_background(int fd);

  std::FILE* f_ = nullptr;
  std::string path_;
  std::shared_ptr<struct LogSyncer> syncer_;
};

}  // namespace dualcrane::drivers
