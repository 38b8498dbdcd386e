// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Runs the project's executables as black boxes: bounded in time, output captured.

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace dualcrane::drivers::test {

struct ProcessResult {
  int exit_code = -1;  // -1 when killed at the deadline or by a signal
  int signal = 0;      // the signal that ended it, 0 when it exited
  std::string out, err;
};

// Runs argv[0] with argv, kills it after `timeout_ms`.
ProcessResult run_process(const std::vector<std::string>& argv, int timeout_ms);

struct SpawnOptions {
  // stderr into the stdout pipe, as `cmd 2>&1 | tee` does (err() then stays empty).
  bool merge_err_into_out = false;
  // RLIMIT_FSIZE of the child in bytes (writes past it fail with EFBIG, after SIGXFSZ).
  std::optional<long> file_size_limit;
  // RLIMIT_NOFILE of the child (descriptors it may hold open), e.g. to exhaust it on purpose.
  std::optional<long> open_files_limit;
};

// A child with stdout and stderr on pipes, read while waiting. Every signal starts at its
// default disposition and unblocked in the child, whatever the test runner inherited.
// The destructor kills (SIGKILL) and reaps a child still running.
class Child {
 public:
  using Clock = std::chrono::steady_clock;

  explicit Child(const std::vector<std::string>& argv, const SpawnOptions& opt = {});
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  bool started() const { return pid_ > 0; }
  void signal(int sig);
  // Reads output until `needle` appears on stderr or stdout; false at the deadline
  // or when the child closed its output first.
  bool wait_for_err(const std::string& needle, int timeout_ms);
  // Closes the test's read ends: the child's writes then fail with EPIPE (or SIGPIPE).
  void close_output();
  // Reads output until the child exits; nullopt at the deadline (the child keeps running).
  std::optional<ProcessResult> wait(int timeout_ms);
  // The same, then SIGKILL at the deadline (exit_code -1).
  ProcessResult finish(int timeout_ms);
  // When it exited (valid after wait() returned a result).
  Clock::time_point exited_at() const { return exited_at_; }
  const std::string& out() const { return out_; }
  const std::string& err() const { return err_; }

 private:
  void pump(int timeout_ms);  // one poll round on the open pipes
  bool reap();                // true when the child has exited (result stored)

  int pid_ = -1;
  int out_fd_ = -1, err_fd_ = -1;
  std::string out_, err_;
  bool exited_ = false;
  int code_ = -1, sig_ = 0;
  Clock::time_point exited_at_{};
};

// A background process (the drive simulator) whose stderr is read until `ready` appears.
class Background {
 public:
  Background(const std::vector<std::string>& argv, const std::string& ready, int timeout_ms);
  ~Background();
  Background(const Background&) = delete;
  Background& operator=(const Background&) = delete;
  // Sends `sig` and waits for the exit code (-1 when it had to be killed).
  int stop(int sig, int timeout_ms = 5000);
  // Everything it printed on stderr so far.
  const std::string& log();
  bool ok() const { return ready_; }

 private:
  int pid_ = -1;
  int err_fd_ = -1;
  bool ready_ = false;
  std::string log_;
};

// The TCP port dualcrane-drivesim says it listens on ("Modbus TCP on 127.0.0.1:N" in the log of
// a Background started with --listen 127.0.0.1:0); -1 when it said none.
int sim_port(const std::string& log);

}  // namespace dualcrane::drivers::test
