// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/joystick.hpp"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/read.hpp>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "dualcrane/params.hpp"

namespace dualcrane::drivers {

void validate(const JoystickConfig& c) {
  if (c.axis > ABS_MAX)
    throw InputError("joystick.axis", "joystick.axis = " + std::to_string(c.axis) +
                                          " is not an absolute axis code (0.." +
                                          std::to_string(ABS_MAX) + ")");
  if (c.dead_man > KEY_MAX)
    throw InputError("joystick.dead_man", "joystick.dead_man = " + std::to_string(c.dead_man) +
                                              " is not a key code (0.." + std::to_string(KEY_MAX) +
                                              ")");
  if (c.axis_max <= c.axis_min)
    throw InputError("joystick.axis_max", "joystick axis range [" + std::to_string(c.axis_min) +
                                              ", " + std::to_string(c.axis_max) +
                                              "] is empty: axis_max must exceed axis_min");
  if (!(c.dead_zone >= 0.0 && c.dead_zone <= 0.9))
    throw InputError("joystick.dead_zone", "joystick.dead_zone = " + std::to_string(c.dead_zone) +
                                               " is outside [0, 0.9]");
}

JoystickDecoder::JoystickDecoder(JoystickConfig c) : c_(c) {
  validate(c_);
  // At rest the axis stands in the middle of its range.
  axis_ = pending_axis_ = c_.axis_min + (c_.axis_max - c_.axis_min) / 2;
}

double JoystickDecoder::map(std::int32_t v) const {
  const double lo = c_.axis_min, hi = c_.axis_max;
  const double n = std::clamp((2.0 * (static_cast<double>(v) - lo) / (hi - lo)) - 1.0, -1.0, 1.0);
  const double mag = std::abs(n);
  if (mag <= c_.dead_zone) return 0.0;
  // Beyond the dead zone the command rises from 0, so a small deflection is a slow jog.
  const double out = std::copysign((mag - c_.dead_zone) / (1.0 - c_.dead_zone), n);
  return c_.invert ? -out : out;
}

double JoystickDecoder::deflection() const {
  return map(axis_);
}

double JoystickDecoder::command() const {
  return dead_man() ? deflection() : 0.0;
}

bool JoystickDecoder::feed(const input_event& e) {
  if (lost_) return false;
  const double before = command();
  if (e.type == EV_SYN && e.code == SYN_DROPPED) {
    // The kernel's buffer overflowed: what follows up to the next report is incomplete, and
    // whatever was pressed may have been let go meanwhile.
    dropped_ = true;
    dead_man_ = pending_dead_man_ = false;
    return command() != before;
  }
  if (dropped_) {
    if (e.type == EV_SYN && e.code == SYN_REPORT) {
      dropped_ = false;
      pending_axis_ = axis_;
      pending_dead_man_ = dead_man_;
    }
    return false;
  }
  if (e.type == EV_ABS && e.code == c_.axis) {
    pending_axis_ = e.value;
  } else if (e.type == EV_KEY && e.code == c_.dead_man) {
    pending_dead_man_ = e.value != 0;  // 1 press, 2 autorepeat (held), 0 release
  } else if (e.type == EV_SYN && e.code == SYN_REPORT) {
    axis_ = pending_axis_;
    dead_man_ = pending_dead_man_;
    return command() != before;
  }
  return false;
}

void JoystickDecoder::resync(bool dead_man_down, std::int32_t axis_value) {
  dropped_ = false;
  axis_ = pending_axis_ = axis_value;
  dead_man_ = pending_dead_man_ = dead_man_down;
}

void JoystickDecoder::lost() {
  lost_ = true;
  dead_man_ = pending_dead_man_ = false;
}

struct JoystickReader::Impl : std::enable_shared_from_this<Impl> {
  Impl(boost::asio::io_context& io, int fd, JoystickConfig c, Callback cb)
      : sd(io, fd), decoder(c), config(c), on_command(std::move(cb)) {}

  void read() {
    auto self = shared_from_this();
    boost::asio::async_read(sd, boost::asio::buffer(buf),
                            [self](const boost::system::error_code& ec, std::size_t) {
                              if (ec) {
                                if (ec != boost::asio::error::operation_aborted) self->gone();
                                return;
                              }
                              for (const input_event& e : self->buf) self->handle(e);
                              if (!self->closed) self->read();
                            });
  }

  void handle(const input_event& e) {
    const bool was_dropped = decoder.dropped();
    bool changed = decoder.feed(e);
    // After a drop the device is asked for its state rather than waiting for a fresh press.
    if (was_dropped && !decoder.dropped()) {
      std::array<unsigned char, KEY_MAX / 8 + 1> keys{};
      input_absinfo abs{};
      const int fd = sd.native_handle();
      if (::ioctl(fd, EVIOCGKEY(sizeof(keys)), keys.data()) >= 0 &&
          ::ioctl(fd, EVIOCGABS(config.axis), &abs) >= 0) {
        const double before = decoder.command();
        const bool down = (keys[config.dead_man / 8] >> (config.dead_man % 8)) & 1;
        decoder.resync(down, abs.value);
        changed = decoder.command() != before;
      }
    }
    if (changed) on_command(decoder.command(), decoder.dead_man(), false);
  }

  void gone() {
    if (closed) return;
    closed = true;
    decoder.lost();
    boost::system::error_code ignored;
    sd.close(ignored);
    on_command(0.0, false, true);
  }

  boost::asio::posix::stream_descriptor sd;
  JoystickDecoder decoder;
  JoystickConfig config;
  Callback on_command;
  std::array<input_event, 16> buf{};
  bool closed = false;
};

JoystickReader::JoystickReader(boost::asio::io_context& io, const std::string& path,
                               JoystickConfig c, Callback on_command) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("joystick " + path + ": " + std::strerror(errno));
  // The axis' own range, so full deflection is a full command whatever the device reports.
  input_absinfo abs{};
  if (::ioctl(fd, EVIOCGABS(c.axis), &abs) < 0 || abs.maximum <= abs.minimum) {
    ::close(fd);
    throw std::runtime_error("joystick " + path + ": no absolute axis " + std::to_string(c.axis));
  }
  c.axis_min = abs.minimum;
  c.axis_max = abs.maximum;
  impl_ = std::make_shared<Impl>(io, fd, c, std::move(on_command));
  impl_->decoder.resync(false, abs.value);
  impl_->read();
}

JoystickReader::~JoystickReader() {
  close();
}

void JoystickReader::close() {
  if (!impl_) return;
  // On the io_context's thread the reader may be mid-callback: closing cancels the read, whose
  // handler sees operation_aborted and calls nothing.
  auto impl = impl_;
  boost::asio::post(impl->sd.get_executor(), [impl] {
    impl->closed = true;
    boost::system::error_code ignored;
    impl->sd.close(ignored);
  });
  impl_.reset();
}

}  // namespace dualcrane::drivers
