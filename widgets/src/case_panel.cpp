// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/case_panel.hpp"

#include <QEvent>

namespace dualcrane {

void CasePanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

}  // namespace dualcrane
