// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the studio's window-level tests: a MainWindow on a throwaway settings file, shown
// offscreen, and waits that fail loudly instead of hanging.
#pragma once

#include <QDoubleSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

#include "dualcrane/widgets/drive_adapter.hpp"
#include "dualcrane/widgets/drive_console.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/main_window.hpp"
#include "dualcrane/widgets/preview_controller.hpp"

namespace dualcrane::testing {

constexpr int kPreviewTimeoutMs = 30000;
// For each step of the drives (connect, arm, a move's start and end): generous, a loaded
// two-core machine builds and tests at once.
constexpr int kDrivesTimeoutMs = 20000;
// The main window's Drives tab.
constexpr int kDrivesTab = 6;

inline drivers::ControllerState consoleState(const DriveConsole& dc) {
  return dc.adapter()->snapshot().state;
}

// Connects and arms the console's drives; false when a step does not come in time.
[[nodiscard]] inline bool connectAndArm(DriveConsole& dc) {
  using drivers::ControllerState;
  dc.connectDrives();
  if (!QTest::qWaitFor([&] { return consoleState(dc) == ControllerState::Connected; },
                       kDrivesTimeoutMs))
    return false;
  if (!QTest::qWaitFor([&] { return dc.canArm(); }, kDrivesTimeoutMs)) {
    qWarning("cannot arm: %s", qPrintable(dc.readinessText()));
    return false;
  }
  dc.arm();
  return QTest::qWaitFor([&] { return consoleState(dc) == ControllerState::Armed; },
                         kDrivesTimeoutMs);
}

struct Studio {
  QTemporaryDir dir;
  std::unique_ptr<MainWindow> window;

  explicit Studio(bool show = true) {
    MainWindowOptions o;
    o.settings_path = dir.filePath(QStringLiteral("studio.ini"));
    o.restore_session = false;
    o.persist = false;
    o.translation_paths << QStringLiteral(DUALCRANE_I18N_DIR);
    window = std::make_unique<MainWindow>(o);
    // Run logs of test moves stay in the throwaway directory.
    window->driveConsole()->adapter()->setRunLogDirectory(dir.filePath(QStringLiteral("runs")));
    window->resize(1400, 900);
    if (show) window->show();
  }
  MainWindow* operator->() const { return window.get(); }

  // True once the newest request is on screen and nothing is pending.
  bool settled() const {
    const auto* c = window->previewController();
    return window->shownPreview() &&
           window->shownPreview()->generation == c->requestedGeneration() && c->isIdle();
  }
  [[nodiscard]] bool waitSettled(int timeout_ms = kPreviewTimeoutMs) const {
    return QTest::qWaitFor([this] { return settled(); }, timeout_ms);
  }

  // Types a value into a field the way a user does: through the spin box, so valueChanged
  // fires and everything downstream of a real edit runs. Returns the field's editor.
  FieldEditor* type(const QString& key, double value) const {
    FieldEditor* e = window->fieldEditor(key);
    if (!e) qFatal("no editor for %s", qPrintable(key));
    e->spinBox()->setFocus();
    e->spinBox()->setValue(value * e->spec().display_scale);
    return e;
  }
};

}  // namespace dualcrane::testing
