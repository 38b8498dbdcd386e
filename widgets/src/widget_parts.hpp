// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

class QColor;
class QLabel;
class QWidget;

namespace dualcrane {

// The parts the studio's panels are built from, made one way everywhere.

// A child widget of `parent` with the object name the tests, the screenshot tool and the
// style sheets find it by.
template <class W>
W* named(QWidget* parent, const QString& name) {
  auto* w = new W(parent);
  w->setObjectName(name);
  return w;
}

// A label that wraps its text rather than widening its panel; `name` as for named().
QLabel* wrapped_label(QWidget* parent, const QString& name = {});

// A wrapped label in `colour` (theme::kError for a refusal, theme::kWarning for a notice),
// hidden until there is something to say.
QLabel* message_label(QWidget* parent, const QColor& colour);

}  // namespace dualcrane
