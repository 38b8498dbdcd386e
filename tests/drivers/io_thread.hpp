// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Runs an io_context on its own thread and turns asynchronous drive operations into bounded
// blocking calls for tests.

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <future>
#include <thread>

#include "dualcrane/drivers/trolley_drive.hpp"

namespace dualcrane::drivers::test {

class IoThread {
 public:
  IoThread() : thread_([this] { io.run(); }) {}
  ~IoThread() {
    work_.reset();
    io.stop();
    thread_.join();
  }
  boost::asio::any_io_executor ex() { return io.get_executor(); }

  // `start(done)` runs on the io thread; returns what `done` received.
  template <class Start>
  DriveResult call(Start start) {
    auto p = std::make_shared<std::promise<DriveResult>>();
    auto f = p->get_future();
    boost::asio::post(
        io, [start, p]() mutable { start([p](const DriveResult& r) { p->set_value(r); }); });
    if (f.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
      return {DriveErrc::Timeout, "test: no completion within 5 s"};
    }
    return f.get();
  }
  std::pair<DriveResult, DriveFeedback> read(TrolleyDrive& d) {
    auto p = std::make_shared<std::promise<std::pair<DriveResult, DriveFeedback>>>();
    auto f = p->get_future();
    boost::asio::post(io, [&d, p] {
      d.async_read_feedback([p](const DriveResult& r, const DriveFeedback& fb) {
        p->set_value({r, fb});
      });
    });
    if (f.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
      return {{DriveErrc::Timeout, "test: no completion within 5 s"}, {}};
    }
    return f.get();
  }
  // Destroys `obj` on the io thread (Asio objects are not thread-safe).
  template <class T>
  void release(std::shared_ptr<T>& obj) {
    auto p = std::make_shared<std::promise<void>>();
    auto f = p->get_future();
    boost::asio::post(io, [o = std::move(obj), p]() mutable {
      o.reset();
      p->set_value();
    });
    f.wait_for(std::chrono::seconds(5));
  }

  // Closes `link` on the io thread, then destroys the drives on it and the link itself.
  template <class Link, class... Drives>
  void close(std::shared_ptr<Link>& link, std::shared_ptr<Drives>&... drives) {
    call([&](DoneHandler h) {
      link->close();
      h({});
    });
    (release(drives), ...);
    release(link);
  }

  boost::asio::io_context io;

 private:
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work_{io.get_executor()};
  std::thread thread_;
};

}  // namespace dualcrane::drivers::test
