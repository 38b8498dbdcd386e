// SPDX-License-Identifier: GPL-3.0-or-later
#include "joystick_input.hpp"

#include <QMetaObject>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <thread>

namespace dualcrane {

struct JoystickInput::Thread {
  boost::asio::io_context io;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work{io.get_executor()};
  std::unique_ptr<drivers::JoystickReader> reader;
  std::thread thread;

  // Closing cancels the pending read; with the work guard gone the thread then runs out of
  // work and ends.
  ~Thread() {
    if (reader) reader->close();
    work.reset();
    if (thread.joinable()) thread.join();
  }
};

JoystickInput::JoystickInput(QObject* parent) : QObject(parent) {}

JoystickInput::~JoystickInput() = default;

bool JoystickInput::open(const QString& path, const drivers::JoystickConfig& c, QString* error) {
  close();
  auto t = std::make_unique<Thread>();
  try {
    // Called on the reader's thread, which ends before this object does (~Thread joins it);
    // Qt drops a queued call whose object has gone meanwhile.
    t->reader = std::make_unique<drivers::JoystickReader>(
        t->io, path.toStdString(), c, [this](double cmd, bool deadMan, bool gone) {
          QMetaObject::invokeMethod(
              this,
              [this, cmd, deadMan, gone] {
                emit command(cmd, deadMan);
                if (gone) emit lost();
              },
              Qt::QueuedConnection);
        });
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  t->thread = std::thread([io = &t->io] { io->run(); });
  t_ = std::move(t);
  return true;
}

void JoystickInput::close() {
  t_.reset();
}

bool JoystickInput::isOpen() const {
  return t_ != nullptr;
}

}  // namespace dualcrane
