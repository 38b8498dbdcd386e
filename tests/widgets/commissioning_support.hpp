// SPDX-License-Identifier: GPL-3.0-or-later
// Commissioning mode entered as an engineer enters it: the Drives tab's button, then Yes.
#pragma once

#include <QAbstractButton>
#include <QMessageBox>
#include <QPushButton>
#include <QTest>
#include <QTimer>

#include "dualcrane/widgets/commissioning_box.hpp"
#include "dualcrane/widgets/soft_modal.hpp"

namespace dualcrane::testing {

// Clicks `button` of the question the next click opens (once it is open).
inline void answerNextQuestion(QMessageBox::StandardButton button) {
  QTimer::singleShot(0, [button] {
    for (QDialog* d : open_dialogs())
      if (auto* box = qobject_cast<QMessageBox*>(d))
        if (QAbstractButton* b = box->button(button)) b->click();
  });
}

// Then the window is active again, as after any question answered (keyboard focus needs it).
inline void enterCommissioning(CommissioningBox* box) {
  answerNextQuestion(QMessageBox::Yes);
  box->button()->click();
  QWidget* top = box->window();
  if (top->isVisible()) {
    top->activateWindow();
    (void)QTest::qWaitForWindowActive(top);
  }
}

}  // namespace dualcrane::testing
