// SPDX-License-Identifier: GPL-3.0-or-later
#include "drive_state_chip.hpp"

#include <QEvent>

#include "drive_names.hpp"
#include "dualcrane/widgets/driver_text.hpp"
#include "theme.hpp"

namespace dualcrane {

using drivers::ControllerState;
using drivers::StopReason;

DriveStateChip::DriveStateChip(QWidget* parent) : QToolButton(parent) {
  setObjectName(QStringLiteral("driveStateChip"));
  setAutoRaise(false);
  setFocusPolicy(Qt::NoFocus);
  setToolButtonStyle(Qt::ToolButtonTextOnly);
  restyle();
}

void DriveStateChip::setSnapshot(const drivers::Snapshot& s) {
  snap_ = s;
  restyle();
}

void DriveStateChip::restyle() {
  QString text, colour;
  const drivers::Snapshot& s = snap_;
  switch (s.state) {
    case ControllerState::Disconnected:
      text = tr("Drives: not connected");
      colour = theme::css(theme::kMuted);
      break;
    case ControllerState::Connecting:
      text = tr("Drives: connecting…");
      colour = theme::css(theme::kMuted);
      break;
    case ControllerState::Connected:
      text = tr("Drives: connected, not armed");
      colour = theme::css(theme::kInfo);
      break;
    case ControllerState::Arming:
      text = tr("Drives: arming…");
      colour = theme::css(theme::kWarning);
      break;
    case ControllerState::Armed:
      text = tr("Drives: ARMED");
      colour = theme::css(theme::kWarning);
      break;
    case ControllerState::Running:
    case ControllerState::Jogging:
      text = tr("Drives: MOVING");
      colour = theme::css(theme::kOk);
      break;
    case ControllerState::Stopping:
    case ControllerState::Decelerating:
      text = tr("Drives: stopping…");
      colour = theme::css(theme::kError);
      break;
    case ControllerState::Stopped:
      text = tr("Drives: STOPPED");
      colour = theme::css(theme::kError);
      break;
  }
  const bool stopped = s.state == ControllerState::Stopped || s.state == ControllerState::Stopping;
  const bool latched = s.stop_latched || s.estop_latched;
  if (latched && !stopped) {
    // Disconnected (or connecting) with a stop still latched for the next connect.
    text = s.estop_latched ? tr("Drives: E-STOP latched") : tr("Drives: stop latched");
    colour = theme::css(theme::kError);
  }
  if (s.stop_reason != StopReason::None && (stopped || latched)) {
    text += QStringLiteral(" · ") + stop_reason_name(s.stop_reason);
  }
  QString drives;
  if (s.state == ControllerState::Disconnected) {
    drives = tr("T1 · T2 not connected");
  } else {
    QStringList parts;
    for (std::size_t i = 0; i < 2; ++i) {
      const auto& d = s.drives[i];
      parts << tr("T%1 %2").arg(i + 1).arg(d.link_up ? drive_state_name(d.state) : tr("LINK DOWN"));
    }
    drives = parts.join(QStringLiteral(" · "));
  }
  const QString full = text + QLatin1Char('\n') + drives;
  if (full != this->text()) setText(full);
  QString tip = tr("State of both trolley drives. Click for the drive console.");
  if (!s.stop_text.empty()) tip += QLatin1Char('\n') + tr("Stop: %1").arg(driver_text(s.stop_text));
  if (tip != toolTip()) setToolTip(tip);
  if (colour != colour_) {
    colour_ = colour;
    setStyleSheet(QStringLiteral("QToolButton { color: white; background: %1; font-weight: bold;"
                                 " border-radius: 4px; padding: 2px 10px; margin-right: 8px; }")
                      .arg(colour));
  }
}

void DriveStateChip::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) restyle();
  QToolButton::changeEvent(e);
}

}  // namespace dualcrane
