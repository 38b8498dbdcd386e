// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace dualcrane {

// The studio's one rule for the mouse wheel: a spin box or combo box takes it only when it has
// the keyboard focus (clicked or tabbed into). Otherwise the wheel goes on to what holds it, so
// a scrolled form scrolls instead of changing whatever field passes under the pointer (turning
// the wheel over the Drives tab changed travel limits, the transport and the target). Such a
// widget is also no longer focused by the wheel itself (Qt::WheelFocus), which would undo the
// rule on the first notch.
//
// One filter on the application, so it covers every such widget of the studio, whoever builds
// it and whenever. Idempotent: each widget that builds fields calls it, so a panel shown on its
// own (a test, a dialog) follows the rule as it does inside the main window.
void install_wheel_guard();

}  // namespace dualcrane
