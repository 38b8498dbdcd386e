// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What the drive-console tests share: the short move the default simulated rig accepts, handed
// to the console the way the preview hands it over, the controller state it reports, and its
// buttons and labels by object name.
#include <QLabel>
#include <QPushButton>
#include <QTest>

#include "dualcrane/config.hpp"
#include "dualcrane/scenario.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"
#include "dualcrane/widgets/drive_console.hpp"

namespace dualcrane::testing {

// 2 m trapezoid at 0.5 m/s and 0.5 m/s², shaped with `shaper`.
inline Config shortMove(ShaperType shaper = ShaperType::ZVD) {
  Config c;
  c.move.profile = MoveProfile::Trapezoid;
  c.move.distance = 2.0;
  c.move.max_velocity = 0.5;
  c.move.max_acceleration = 0.5;
  c.shaper.type = shaper;
  return c;
}

// The shaped displacement and what its simulation predicts (swing, hook loads), and then the
// plan check's verdict, which arrives from off the GUI thread.
inline void setPlan(DriveConsole& dc, const Config& c) {
  const CaseResult r = run_case(c);
  dc.setPlan(c, r.shaped, r.sim.metrics);
  if (!QTest::qWaitFor([&] { return !dc.verdictPending(); }, 20000))
    qWarning("no verdict for the plan: %s", qPrintable(dc.readinessText()));
}

inline drivers::ControllerState state(const DriveConsole& dc) {
  return dc.adapter()->snapshot().state;
}

// The console's button `name`; a test without it cannot go on.
inline QPushButton* button(DriveConsole& dc, const char* name) {
  auto* b = dc.findChild<QPushButton*>(name);
  if (!b) qFatal("no button %s", name);
  return b;
}

// The text of the console's label `name`; a test without it cannot go on.
inline QString label(DriveConsole& dc, const char* name) {
  auto* l = dc.findChild<QLabel*>(name);
  if (!l) qFatal("no label %s", name);
  return l->text();
}

}  // namespace dualcrane::testing
