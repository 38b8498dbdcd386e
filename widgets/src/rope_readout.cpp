// SPDX-License-Identifier: GPL-3.0-or-later
#include "rope_readout.hpp"

#include <QCoreApplication>
#include <cmath>

namespace dualcrane {

QString rope_readout_text(int crane, double l, double l0) {
  // Rounded first, so a change below half a centimetre reads +0.00, never −0.00.
  const double change = std::round((l - l0) * 100.0) / 100.0;
  const QString magnitude = QString::number(std::abs(change), 'f', 2);
  const QString signed_change =
      (change < 0 ? QStringLiteral("−") : QStringLiteral("+")) + magnitude;
  return QCoreApplication::translate("dualcrane::AnimationView", "rope %1: %2 m (%3 m)")
      .arg(crane)
      .arg(QString::number(l, 'f', 2), signed_change);
}

}  // namespace dualcrane
