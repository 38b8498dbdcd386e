// SPDX-License-Identifier: GPL-3.0-or-later
#include "process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <regex>

extern char** environ;

namespace dualcrane::drivers::test {
namespace {

using Clock = std::chrono::steady_clock;

int ms_left(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left > 0 ? static_cast<int>(left) : 0;
}

// fork + exec, so the child can get its own limits and clean signal state. Between fork and
// exec only async-signal-safe calls.
int spawn(const std::vector<std::string>& argv, int out_fd, int err_fd, const SpawnOptions& opt) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid != 0) return pid;  // parent (or -1)
  for (int s = 1; s < NSIG; ++s) {
    struct sigaction sa {};
    sa.sa_handler = SIG_DFL;
    ::sigaction(s, &sa, nullptr);  // fails harmlessly for SIGKILL, SIGSTOP and RT internals
  }
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  if (opt.file_size_limit) {
    const rlimit lim{static_cast<rlim_t>(*opt.file_size_limit),
                     static_cast<rlim_t>(*opt.file_size_limit)};
    if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) ::_exit(126);
  }
  if (opt.open_files_limit) {
    const rlimit lim{static_cast<rlim_t>(*opt.open_files_limit),
                     static_cast<rlim_t>(*opt.open_files_limit)};
    if (::setrlimit(RLIMIT_NOFILE, &lim) != 0) ::_exit(126);
  }
  if (out_fd >= 0) ::dup2(out_fd, 1);
  if (err_fd >= 0) ::dup2(err_fd, 2);  // the pipes themselves are close-on-exec
  ::execve(args[0], args.data(), environ);
  ::_exit(127);
}

// Waits for the exit; SIGKILL at the deadline. Returns the exit code, -1 when signalled.
int wait_exit(int pid, Clock::time_point deadline) {
  int status = 0;
  while (Clock::now() < deadline) {
    const int r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    ::usleep(2000);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

}  // namespace

// ---- Child ------------------------------------------------------------------------------

Child::Child(const std::vector<std::string>& argv, const SpawnOptions& opt) {
  int out[2] = {-1, -1}, err[2] = {-1, -1};
  if (::pipe2(out, O_CLOEXEC) != 0) return;
  if (!opt.merge_err_into_out && ::pipe2(err, O_CLOEXEC) != 0) {
    ::close(out[0]);
    ::close(out[1]);
    return;
  }
  pid_ = spawn(argv, out[1], opt.merge_err_into_out ? out[1] : err[1], opt);
  ::close(out[1]);
  if (err[1] >= 0) ::close(err[1]);
  out_fd_ = out[0];
  err_fd_ = err[0];
}

Child::~Child() {
  if (pid_ > 0 && !exited_) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  close_output();
}

void Child::signal(int sig) {
  if (pid_ > 0 && !exited_) ::kill(pid_, sig);
}

void Child::close_output() {
  if (out_fd_ >= 0) ::close(out_fd_);
  if (err_fd_ >= 0) ::close(err_fd_);
  out_fd_ = err_fd_ = -1;
}

void Child::pump(int timeout_ms) {
  pollfd p[2];
  std::string* sink[2];
  nfds_t n = 0;
  int* fds[2];
  if (out_fd_ >= 0) {
    p[n] = {out_fd_, POLLIN, 0};
    sink[n] = &out_;
    fds[n++] = &out_fd_;
  }
  if (err_fd_ >= 0) {
    p[n] = {err_fd_, POLLIN, 0};
    sink[n] = &err_;
    fds[n++] = &err_fd_;
  }
  if (n == 0) {
    ::usleep(static_cast<useconds_t>(std::min(timeout_ms, 2) * 1000));
    return;
  }
  if (::poll(p, n, timeout_ms) <= 0) return;
  for (nfds_t i = 0; i < n; ++i) {
    if (!(p[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
    char buf[4096];
    const auto got = ::read(p[i].fd, buf, sizeof buf);
    if (got > 0) {
      sink[i]->append(buf, static_cast<std::size_t>(got));
    } else if (got == 0 || errno != EINTR) {
      ::close(*fds[i]);
      *fds[i] = -1;
    }
  }
}

bool Child::reap() {
  if (exited_) return true;
  if (pid_ <= 0) return false;
  int status = 0;
  if (::waitpid(pid_, &status, WNOHANG) != pid_) return false;
  exited_at_ = Clock::now();
  exited_ = true;
  code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  sig_ = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return true;
}

bool Child::wait_for_err(const std::string& needle, int timeout_ms) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    if (err_.find(needle) != std::string::npos || out_.find(needle) != std::string::npos) {
      return true;
    }
    if (Clock::now() >= deadline || (out_fd_ < 0 && err_fd_ < 0)) return false;
    pump(std::min(ms_left(deadline), 20));
  }
}

std::optional<ProcessResult> Child::wait(int timeout_ms) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!reap()) {
    if (pid_ <= 0 || Clock::now() >= deadline) return std::nullopt;
    pump(std::min(ms_left(deadline), 2));
  }
  // Whatever it wrote before exiting (pipes closed by its exit, unless inherited elsewhere).
  const auto drain_deadline = Clock::now() + std::chrono::milliseconds(500);
  while ((out_fd_ >= 0 || err_fd_ >= 0) && Clock::now() < drain_deadline) pump(20);
  return ProcessResult{code_, sig_, out_, err_};
}

ProcessResult Child::finish(int timeout_ms) {
  if (auto r = wait(timeout_ms)) return *r;
  signal(SIGKILL);
  if (auto r = wait(5000)) return {-1, r->signal, r->out, r->err};
  return {-1, 0, out_, err_};
}

// ---- one-shot ---------------------------------------------------------------------------

ProcessResult run_process(const std::vector<std::string>& argv, int timeout_ms) {
  Child c(argv);
  if (!c.started()) return {};
  return c.finish(timeout_ms);
}

// ---- Background -------------------------------------------------------------------------

Background::Background(const std::vector<std::string>& argv, const std::string& ready,
                       int timeout_ms) {
  int err[2];
  if (::pipe2(err, O_CLOEXEC) != 0) return;
  pid_ = spawn(argv, -1, err[1], {});
  ::close(err[1]);
  err_fd_ = err[0];
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  while (pid_ > 0 && Clock::now() < deadline && log_.find(ready) == std::string::npos) {
    pollfd p{err_fd_, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    char buf[1024];
    const auto n = ::read(err_fd_, buf, sizeof buf);
    if (n <= 0) break;
    log_.append(buf, static_cast<std::size_t>(n));
  }
  ready_ = log_.find(ready) != std::string::npos;
  // Read only when asked from here on (log()); must not block then.
  ::fcntl(err_fd_, F_SETFL, O_NONBLOCK);
}

const std::string& Background::log() {
  if (err_fd_ < 0) return log_;
  char buf[4096];
  for (;;) {
    const auto n = ::read(err_fd_, buf, sizeof buf);
    if (n <= 0) break;
    log_.append(buf, static_cast<std::size_t>(n));
  }
  return log_;
}

int Background::stop(int sig, int timeout_ms) {
  if (pid_ <= 0) return -1;
  ::kill(pid_, sig);
  const int rc = wait_exit(pid_, Clock::now() + std::chrono::milliseconds(timeout_ms));
  pid_ = -1;
  log();
  return rc;
}

Background::~Background() {
  if (pid_ > 0) stop(SIGKILL, 1000);
  if (err_fd_ >= 0) ::close(err_fd_);
}

int sim_port(const std::string& log) {
  std::smatch m;
  if (std::regex_search(log, m, std::regex("Modbus TCP on 127\\.0\\.0\\.1:(\\d+)")))
    return std::stoi(m[1]);
  return -1;
}

}  // namespace dualcrane::drivers::test
