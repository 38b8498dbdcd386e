// SPDX-License-Identifier: GPL-3.0-or-later
#include "test_support.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <regex>

extern char** environ;

namespace dualcrane::drivers::test {

std::string program_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= p.size()) {
    const auto end = p.find(':', start);
    const std::string dir =
        p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty() && ::access((dir + "/" + name).c_str(), X_OK) == 0) return dir + "/" + name;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return {};
}

bool have_program(const std::string& name) {
  return !program_path(name).empty();
}

PtyPair::PtyPair() {
  int fds[2];
  if (::pipe(fds) != 0) {
    error = "pipe failed";
    return;
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 2);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  const char* argv[] = {"socat", "-d", "-d", "pty,raw,echo=0", "pty,raw,echo=0", nullptr};
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, "socat", &fa, nullptr, const_cast<char* const*>(argv), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(fds[1]);
  if (rc != 0) {
    ::close(fds[0]);
    error = "cannot start socat";
    return;
  }
  pid_ = pid;
  // socat logs "N PTY is /dev/pts/X" once per side, then "starting data transfer loop".
  std::string log;
  const std::regex pty_re("PTY is (\\S+)");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < deadline) {
    pollfd pfd{fds[0], POLLIN, 0};
    if (::poll(&pfd, 1, 100) <= 0) continue;
    char buf[512];
    const auto n = ::read(fds[0], buf, sizeof buf);
    if (n <= 0) break;
    log.append(buf, static_cast<std::size_t>(n));
    std::vector<std::string> names;
    for (std::sregex_iterator it(log.begin(), log.end(), pty_re), end; it != end; ++it) {
      names.push_back((*it)[1]);
    }
    if (names.size() >= 2 && log.find("starting data transfer loop") != std::string::npos) {
      a = names[0];
      b = names[1];
      break;
    }
  }
  // Keep draining socat's stderr in the background is unnecessary: it logs nothing more at -d -d
  // unless something goes wrong, and a full pipe would only block socat's logging.
  ::fcntl(fds[0], F_SETFL, O_NONBLOCK);
  pipe_ = fds[0];
  if (!ok()) error = "socat did not report two ptys: " + log;
}

PtyPair::~PtyPair() {
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  if (pipe_ >= 0) ::close(pipe_);
}

}  // namespace dualcrane::drivers::test
