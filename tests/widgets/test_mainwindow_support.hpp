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
  // fires and everything downstream of a real edit runs.
  void type(const QString& key, double value) const {
    FieldEditor* e = window->fieldEditor(key);
    if (!e) qFatal("no editor for %s", qPrintable(key));
    e->spinBox()->setFocus();
    e->spinBox()->setValue(value * e->spec().display_scale);
  }
};

}  // namespace dualcrane::testing
