// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDialog>

class QDoubleSpinBox;
class QLabel;

namespace dualcrane {

// Works out a payload's moment of inertia from the size of a rectangular block.
class InertiaDialog : public QDialog {
  Q_OBJECT

 public:
  InertiaDialog(double mass, double width, double height, QWidget* parent = nullptr);
  double inertia() const;
  // inertia() to the digits the dialog shows: what the J field receives.
  double shownInertia() const;
  double width() const;
  double height() const;

 private:
  void update();

  double mass_;
  QDoubleSpinBox* width_ = nullptr;
  QDoubleSpinBox* height_ = nullptr;
  QLabel* result_ = nullptr;
};

}  // namespace dualcrane
