// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/run_log.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "dualcrane/files.hpp"
#include "dualcrane/params.hpp"

namespace dualcrane::drivers {

// One thread that fdatasyncs (duplicated) descriptors handed to it, so no caller ever waits for
// the disk. Joined when the log goes, after the syncs queued so far.
struct LogSyncer {
  std::mutex mu;
  std::condition_variable cv;
  std::deque<int> fds;
  bool quit = false;
  std::thread thread{[this] { run(); }};

  ~LogSyncer() {
    {
      std::lock_guard lk(mu);
      quit = true;
    }
    cv.notify_all();
    thread.join();
  }
  void push(int fd) {
    {
      std::lock_guard lk(mu);
      fds.push_back(fd);
    }
    cv.notify_one();
  }
  void run() {
    std::unique_lock lk(mu);
    for (;;) {
      cv.wait(lk, [this] { return quit || !fds.empty(); });
      if (fds.empty()) return;
      const int fd = fds.front();
      fds.pop_front();
      lk.unlock();
      ::fdatasync(fd);
      ::close(fd);
      lk.lock();
    }
  }
};

RunLog::~RunLog() {
  close();
}

const char* RunLog::header() {
  return "t_s,cycle,x1_cmd_m,x1_act_m,x2_cmd_m,x2_act_m,v1_cmd_m_s,v1_act_m_s,v2_cmd_m_s,"
         "v2_act_m_s,status1,status2,spacing_error_m,late,events,theta1_meas_deg,theta2_meas_deg,"
         "hook1_meas_n,hook2_meas_n,v1_ref_m_s,v2_ref_m_s,l1_meas_m,l2_meas_m,theta1_rest_deg,"
         "h1_cmd_m,h1_act_m,h1_act_m_s,h2_cmd_m,h2_act_m,h2_act_m_s";
}

std::string RunLog::path_problem(const std::string& path,
                                 const std::vector<std::string>& protected_paths) {
  // The core's one rule for outputs: a new or regular file, never an input, a device, FIFO or
  // folder, in a folder that takes a new file.
  try {
    check_output_file(path, OutputFile{"run log", protected_paths});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void RunLog::open(const std::string& path, const std::vector<std::string>& protected_paths) {
  close();
  if (auto why = path_problem(path, protected_paths); !why.empty()) throw std::runtime_error(why);
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    throw std::runtime_error("cannot write run log \"" + path + "\": " + std::strerror(errno));
  }
  f_ = f;
  path_ = path;
  if (std::fprintf(f_, "%s\n", header()) < 0 || std::fflush(f_) != 0) {
    const int err = errno;
    std::fclose(f_);
    f_ = nullptr;
    throw std::runtime_error("cannot write run log \"" + path + "\": " + std::strerror(err));
  }
}

void RunLog::write(const LogRow& r) {
  if (!f_) return;
  std::string ev;
  ev.reserve(r.events.size() + 2);
  for (char c : r.events) {
    if (c == '"')
      ev += "\"\"";
    else if (c == '\n' || c == '\r')
      ev += ' ';
    else
      ev += c;
  }
  // Newer columns come last (the sensors', then the references sent), so readers by position of
  // the older columns keep working.
  char theta[2][32] = {"", ""};
  char hook[2][32] = {"", ""};
  char rope[2][32] = {"", ""};
  char rest[32] = "";
  char hoist[2][96] = {",,", ",,"};
  for (std::size_t i = 0; i < 2; ++i) {
    if (r.rope_length_m[i]) std::snprintf(rope[i], sizeof rope[i], "%.6f", *r.rope_length_m[i]);
    if (r.theta_meas_deg[i]) std::snprintf(theta[i], sizeof theta[i], "%.6f", *r.theta_meas_deg[i]);
    if (r.hook_load_n[i]) std::snprintf(hook[i], sizeof hook[i], "%.3f", *r.hook_load_n[i]);
    if (r.hoist[i])
      std::snprintf(hoist[i], sizeof hoist[i], "%.6f,%.6f,%.6f", r.hoist[i]->cmd_m,
                    r.hoist[i]->act_m, r.hoist[i]->act_v_m_s);
  }
  if (r.theta1_rest_deg) std::snprintf(rest, sizeof rest, "%.6f", *r.theta1_rest_deg);
  const int n = std::fprintf(f_,
                             "%.6f,%llu,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,0x%04X,0x%04X,%.6f,"
                             "%d,\"%s\",%s,%s,%s,%s,%.6f,%.6f,%s,%s,%s,%s,%s\n",
                             r.t_s, static_cast<unsigned long long>(r.cycle), r.cmd_m[0],
                             r.act_m[0], r.cmd_m[1], r.act_m[1], r.cmd_v_m_s[0], r.act_v_m_s[0],
                             r.cmd_v_m_s[1], r.act_v_m_s[1], static_cast<unsigned>(r.status[0]),
                             static_cast<unsigned>(r.status[1]), r.spacing_error_m, r.late ? 1 : 0,
                             ev.c_str(), theta[0], theta[1], hook[0], hook[1], r.ref_v_m_s[0],
                             r.ref_v_m_s[1], rope[0], rope[1], rest, hoist[0], hoist[1]);
  // Into the kernel every cycle: a crash, an exception or a kill -9 loses nothing written so far.
  if (n < 0 || std::fflush(f_) != 0 || std::ferror(f_)) {
    const int err = errno;
    std::clearerr(f_);
    throw std::runtime_error("run log \"" + path_ + "\": write failed: " + std::strerror(err));
  }
}

void RunLog::sync_in_background(int fd) {
  if (fd < 0) return;
  if (!syncer_) syncer_ = std::make_shared<LogSyncer>();
  syncer_->push(fd);
}

void RunLog::sync() {
  if (f_) {
    std::fflush(f_);
    sync_in_background(::dup(::fileno(f_)));
  }
}

void RunLog::close() {
  if (!f_) return;
  sync();
  std::fclose(f_);
  f_ = nullptr;
}

}  // namespace dualcrane::drivers
