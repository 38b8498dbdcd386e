// SPDX-License-Identifier: GPL-3.0-or-later
#include "wheel_guard.hpp"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QEvent>
#include <QPointer>
#include <QWidget>

namespace dualcrane {

namespace {

bool guarded(const QObject* o) {
  return qobject_cast<const QAbstractSpinBox*>(o) || qobject_cast<const QComboBox*>(o);
}

// Strong focus (click and Tab) but not the wheel's: a notch over the field must not focus it.
void drop_wheel_focus(QWidget* w) {
  if ((w->focusPolicy() & Qt::WheelFocus) == Qt::WheelFocus) w->setFocusPolicy(Qt::StrongFocus);
}

class WheelGuard : public QObject {
 public:
  using QObject::QObject;

 protected:
  bool eventFilter(QObject* o, QEvent* e) override {
    if (e->type() == QEvent::Polish && guarded(o)) {
      drop_wheel_focus(static_cast<QWidget*>(o));
    } else if (e->type() == QEvent::Wheel && guarded(o) && !static_cast<QWidget*>(o)->hasFocus()) {
      // Ignored and filtered: QApplication hands a wheel from the mouse on to the parent, the
      // scroll area's viewport in the end.
      e->ignore();
      return true;
    }
    return QObject::eventFilter(o, e);
  }
};

}  // namespace

void install_wheel_guard() {
  static QPointer<WheelGuard> guard;
  if (guard || !qApp) return;
  guard = new WheelGuard(qApp);
  qApp->installEventFilter(guard);
  // Widgets polished before the first call keep their policy otherwise.
  for (QWidget* w : QApplication::allWidgets()) {
    if (guarded(w)) drop_wheel_focus(w);
  }
}

}  // namespace dualcrane
