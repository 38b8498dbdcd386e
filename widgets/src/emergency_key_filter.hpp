// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>

namespace dualcrane {

// F12 stops the drives from anywhere in the application, including modal dialogs and popups
// that would swallow a window shortcut: installed on the QApplication, it sees every key press
// first. A stop is always safe to send, so nothing is asked.
class EmergencyKeyFilter : public QObject {
  Q_OBJECT

 public:
  static constexpr int kKey = Qt::Key_F12;
  explicit EmergencyKeyFilter(QObject* parent = nullptr);

 signals:
  void triggered();

 protected:
  bool eventFilter(QObject* watched, QEvent* e) override;
};

}  // namespace dualcrane
