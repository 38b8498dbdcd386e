// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QToolButton>

#include "dualcrane/drivers/controller.hpp"

namespace dualcrane {

// The drives' state next to the E-STOP, visible from every tab: an operator must never have
// to look for whether the trolleys can move. First line: the controller's state (and a latched
// stop) with the stop reason; second line: each trolley's drive state. Clicking it opens the
// drive console.
class DriveStateChip : public QToolButton {
  Q_OBJECT

 public:
  explicit DriveStateChip(QWidget* parent = nullptr);
  void setSnapshot(const drivers::Snapshot& s);
  drivers::ControllerState state() const { return snap_.state; }

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void restyle();
  drivers::Snapshot snap_;
  QString colour_;
};

}  // namespace dualcrane
