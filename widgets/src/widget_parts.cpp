// SPDX-License-Identifier: GPL-3.0-or-later
#include "widget_parts.hpp"

#include <QColor>
#include <QLabel>
#include <QPalette>

namespace dualcrane {

QLabel* wrapped_label(QWidget* parent, const QString& name) {
  auto* label = new QLabel(parent);
  if (!name.isEmpty()) label->setObjectName(name);
  label->setWordWrap(true);
  return label;
}

QLabel* message_label(QWidget* parent, const QColor& colour) {
  QLabel* label = wrapped_label(parent);
  label->setVisible(false);
  QPalette p = label->palette();
  p.setColor(QPalette::WindowText, colour);
  label->setPalette(p);
  return label;
}

}  // namespace dualcrane
