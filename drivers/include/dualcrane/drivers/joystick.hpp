// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <linux/input.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace boost::asio {
class io_context;
}

// A joystick or gamepad as the operator's proportional jog input, through Linux evdev: one
// axis gives the command in [-1, 1] (with a dead zone around the centre), and one button is
// the dead-man: the command is 0 unless it is held. Losing the device or a gap in its events
// (SYN_DROPPED) is a release too. The decoder is pure (fed recorded `input_event` records in
// tests); JoystickReader is the thin Asio shell on /dev/input/eventN.
namespace dualcrane::drivers {

struct JoystickConfig {
  std::uint16_t axis = ABS_X;      // EV_ABS code of the jog axis
  std::int32_t axis_min = -32768;  // its range (the shell reads it with EVIOCGABS)
  std::int32_t axis_max = 32767;
  double dead_zone = 0.1;                // |deflection| <= this (fraction of half the range) = 0
  bool invert = false;                   // the axis' positive direction jogs towards travel min
  std::uint16_t dead_man = BTN_TRIGGER;  // EV_KEY code of the dead-man button
};
// Throws InputError naming the field when the range is empty, the dead zone outside [0, 0.9]
// or a code out of range.
void validate(const JoystickConfig& c);

class JoystickDecoder {
 public:
  explicit JoystickDecoder(JoystickConfig c = {});

  // One event record. Events take effect at the SYN_REPORT that ends their frame (the evdev
  // protocol); returns true when that frame changed command(). After SYN_DROPPED everything up
  // to and including the next SYN_REPORT is discarded and the dead-man counts as released
  // until it is pressed anew (or resync() reports the device's state).
  bool feed(const input_event& e);
  // The device's state as queried after a drop (EVIOCGKEY / EVIOCGABS).
  void resync(bool dead_man_down, std::int32_t axis_value);
  // The device is gone: command 0 until a new one is opened.
  void lost();

  double command() const;     // in [-1, 1]; 0 without the dead-man
  double deflection() const;  // the axis alone, dead zone applied, in [-1, 1]
  bool dead_man() const { return dead_man_ && !dropped_ && !lost_; }
  bool dropped() const { return dropped_; }  // discarding events after SYN_DROPPED

 private:
  double map(std::int32_t v) const;
  JoystickConfig c_;
  std::int32_t axis_ = 0, pending_axis_ = 0;
  bool dead_man_ = false, pending_dead_man_ = false;
  bool dropped_ = false, lost_ = false;
};

// Reads /dev/input/eventN on `io` and calls `on_command` with the decoder's command after every
// frame that changes it, and with 0 (and lost = true) when the device goes away or a read
// fails. Opening fails with std::runtime_error naming the path and the error.
class JoystickReader {
 public:
  using Callback = std::function<void(double command, bool dead_man, bool lost)>;
  JoystickReader(boost::asio::io_context& io, const std::string& path, JoystickConfig c,
                 Callback on_command);
  ~JoystickReader();
  JoystickReader(const JoystickReader&) = delete;
  JoystickReader& operator=(const JoystickReader&) = delete;
  void close();

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace dualcrane::drivers
