// SPDX-License-Identifier: GPL-3.0-or-later
// The evdev joystick decoder, fed recorded event streams: the axis gives the jog command with
// its dead zone, only while the dead-man is held; a gap in the stream (SYN_DROPPED) or losing
// the device is a release.
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <stdexcept>
#include <vector>

#include "dualcrane/drivers/joystick.hpp"
#include "dualcrane/params.hpp"

namespace dualcrane::drivers {
namespace {

input_event ev(std::uint16_t type, std::uint16_t code, std::int32_t value) {
  input_event e{};
  e.type = type;
  e.code = code;
  e.value = value;
  return e;
}
input_event axis(std::int32_t v) {
  return ev(EV_ABS, ABS_X, v);
}
input_event button(bool down) {
  return ev(EV_KEY, BTN_TRIGGER, down ? 1 : 0);
}
input_event report() {
  return ev(EV_SYN, SYN_REPORT, 0);
}
input_event dropped() {
  return ev(EV_SYN, SYN_DROPPED, 0);
}

// A 0..255 axis (a typical USB joystick) with a 10 % dead zone.
JoystickConfig byte_axis() {
  JoystickConfig c;
  c.axis_min = 0;
  c.axis_max = 255;
  c.dead_zone = 0.1;
  return c;
}

// Plays a recorded stream, returning the command after each SYN_REPORT.
std::vector<double> play(JoystickDecoder& d, const std::vector<input_event>& stream) {
  std::vector<double> out;
  for (const auto& e : stream) {
    d.feed(e);
    if (e.type == EV_SYN && e.code == SYN_REPORT) out.push_back(d.command());
  }
  return out;
}

TEST(JoystickDecoder, AxisMapsToCommandThroughTheDeadZoneOnlyWithTheDeadMan) {
  JoystickDecoder d(byte_axis());
  // Full deflection without the dead-man: nothing.
  const auto a = play(d, {axis(255), report()});
  EXPECT_EQ(a.back(), 0.0);
  EXPECT_DOUBLE_EQ(d.deflection(), 1.0);
  // Dead-man held: full right is +1, full left -1; the centre and the dead zone 0.
  const auto b = play(
      d, {button(true), report(), axis(0), report(), axis(128), report(), axis(140), report()});
  EXPECT_DOUBLE_EQ(b[0], 1.0);
  EXPECT_DOUBLE_EQ(b[1], -1.0);
  EXPECT_EQ(b[2], 0.0);  // 128 is 0.0039 of half the range: inside the dead zone
  EXPECT_EQ(b[3], 0.0);  // 140: 0.098 of half the range, still inside
  // Half-way between the dead zone's edge and full deflection is half the command:
  // 550 of +-1000 is n = 0.55, (0.55 - 0.1) / (1 - 0.1) = 0.5.
  JoystickConfig c = byte_axis();
  c.axis_min = -1000;
  c.axis_max = 1000;
  JoystickDecoder e(c);
  const auto h = play(e, {button(true), axis(550), report(), axis(-550), report()});
  EXPECT_NEAR(h[0], 0.5, 1e-12);
  EXPECT_NEAR(h[1], -0.5, 1e-12);
  // Letting go of the dead-man with the stick deflected: 0 at once.
  const auto r = play(e, {button(false), report()});
  EXPECT_EQ(r[0], 0.0);
}

TEST(JoystickDecoder, EventsTakeEffectAtTheirFramesReport) {
  JoystickDecoder d(byte_axis());
  EXPECT_FALSE(d.feed(button(true)));
  EXPECT_FALSE(d.feed(axis(255)));
  EXPECT_EQ(d.command(), 0.0);  // not yet reported
  EXPECT_TRUE(d.feed(report()));
  EXPECT_DOUBLE_EQ(d.command(), 1.0);
  EXPECT_FALSE(d.feed(report()));  // nothing changed
}

TEST(JoystickDecoder, InvertedAxisJogsTheOtherWay) {
  JoystickConfig c = byte_axis();
  c.invert = true;
  JoystickDecoder d(c);
  const auto a = play(d, {button(true), axis(255), report()});
  EXPECT_DOUBLE_EQ(a[0], -1.0);
}

TEST(JoystickDecoder, SynDroppedReleasesUntilTheDeadManIsPressedAnew) {
  JoystickDecoder d(byte_axis());
  play(d, {button(true), axis(255), report()});
  ASSERT_DOUBLE_EQ(d.command(), 1.0);
  // The kernel dropped events: stop at once, ignore the incomplete frame after it.
  EXPECT_TRUE(d.feed(dropped()));
  EXPECT_EQ(d.command(), 0.0);
  EXPECT_TRUE(d.dropped());
  EXPECT_FALSE(d.feed(axis(0)));
  EXPECT_FALSE(d.feed(button(true)));
  EXPECT_FALSE(d.feed(report()));
  EXPECT_FALSE(d.dropped());
  EXPECT_EQ(d.command(), 0.0);
  // Moving the stick alone does not restart the jog; a fresh press does.
  EXPECT_EQ(play(d, {axis(255), report()}).back(), 0.0);
  EXPECT_DOUBLE_EQ(play(d, {button(true), report()}).back(), 1.0);
}

TEST(JoystickDecoder, ResyncTakesTheDevicesStateAfterADrop) {
  JoystickDecoder d(byte_axis());
  play(d, {button(true), axis(255), report(), dropped()});
  d.resync(true, 0);
  EXPECT_FALSE(d.dropped());
  EXPECT_DOUBLE_EQ(d.command(), -1.0);
}

TEST(JoystickDecoder, LosingTheDeviceIsCommandZeroForGood) {
  JoystickDecoder d(byte_axis());
  play(d, {button(true), axis(255), report()});
  d.lost();
  EXPECT_EQ(d.command(), 0.0);
  EXPECT_FALSE(d.dead_man());
  EXPECT_EQ(play(d, {button(true), axis(255), report()}).back(), 0.0);
}

TEST(JoystickDecoder, BadConfigNamesTheField) {
  JoystickConfig c;
  c.axis_min = 10;
  c.axis_max = 10;
  try {
    JoystickDecoder d(c);
    FAIL() << "an empty range was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "joystick.axis_max");
  }
  c = JoystickConfig{};
  c.dead_zone = 0.95;
  EXPECT_THROW(validate(c), InputError);
}

TEST(JoystickReader, OpeningWhatIsNoJoystickSaysWhy) {
  boost::asio::io_context io;
  const auto cb = [](double, bool, bool) {};
  try {
    JoystickReader r(io, "/nonexistent/event7", {}, cb);
    FAIL() << "opened a missing device";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/event7"), std::string::npos) << e.what();
  }
  // /dev/null opens but has no axis to ask for.
  try {
    JoystickReader r(io, "/dev/null", {}, cb);
    FAIL() << "/dev/null taken for a joystick";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no absolute axis"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dualcrane::drivers
