// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

#include "dualcrane/widgets/issue_sink.hpp"

namespace dualcrane {

// What the panels that edit the case (crane, shaper design, move) have in common: an edit says
// edited(), a refused value is shown where it was typed (IssueSink), and the texts follow the
// language: retranslate(), which the panel's constructor calls once its widgets exist.
class CasePanel : public QWidget, public IssueSink {
  Q_OBJECT

 public:
  explicit CasePanel(QWidget* parent) : QWidget(parent) {}

 signals:
  void edited();

 protected:
  void changeEvent(QEvent* e) override;
  virtual void retranslate() = 0;
};

}  // namespace dualcrane
