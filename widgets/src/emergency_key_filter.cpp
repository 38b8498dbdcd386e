// SPDX-License-Identifier: GPL-3.0-or-later
#include "emergency_key_filter.hpp"

#include <QKeyEvent>

namespace dualcrane {

EmergencyKeyFilter::EmergencyKeyFilter(QObject* parent) : QObject(parent) {}

bool EmergencyKeyFilter::eventFilter(QObject* watched, QEvent* e) {
  if (e->type() == QEvent::KeyPress) {
    auto* k = static_cast<QKeyEvent*>(e);
    if (k->key() == kKey) {
      if (!k->isAutoRepeat()) emit triggered();
      return true;
    }
  }
  return QObject::eventFilter(watched, e);
}

}  // namespace dualcrane
