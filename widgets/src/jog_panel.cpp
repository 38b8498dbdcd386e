// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/jog_panel.hpp"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QTextEdit>
#include <algorithm>
#include <cmath>

#include "drive_names.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"
#include "joystick_input.hpp"
#include "theme.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

using namespace drivers;

namespace {

// Fields where the arrow keys move a cursor or step a number: there they keep doing so.
bool isEditor(const QObject* o) {
  return qobject_cast<const QLineEdit*>(o) || qobject_cast<const QAbstractSpinBox*>(o) ||
         qobject_cast<const QPlainTextEdit*>(o) || qobject_cast<const QTextEdit*>(o);
}

int direction(int key) {
  return key == Qt::Key_Left ? -1 : key == Qt::Key_Right ? 1 : 0;
}

// Page Up raises the hooks, Page Down lowers them.
int hoistDirection(int key) {
  return key == Qt::Key_PageUp ? 1 : key == Qt::Key_PageDown ? -1 : 0;
}

// Which hooks a Page Up / Page Down moves: Shift crane 1's, Ctrl crane 2's, else both.
int hoistCranes(Qt::KeyboardModifiers m) {
  if (m & Qt::ShiftModifier) return JogPanel::Crane1Hook;
  if (m & Qt::ControlModifier) return JogPanel::Crane2Hook;
  return JogPanel::BothHooks;
}

}  // namespace

JogPanel::JogPanel(DriveAdapter* adapter, QWidget* parent) : QGroupBox(parent), adapter_(adapter) {
  setObjectName(QStringLiteral("jogPanel"));
  back_ = new QPushButton(QStringLiteral("◀"), this);
  back_->setObjectName(QStringLiteral("jogBackButton"));
  forward_ = new QPushButton(QStringLiteral("▶"), this);
  forward_->setObjectName(QStringLiteral("jogForwardButton"));
  for (QPushButton* b : {back_, forward_}) {
    // Held, not clicked: no auto-repeat, and no focus taken (the arrow keys keep jogging).
    b->setFocusPolicy(Qt::NoFocus);
    b->setMinimumWidth(56);
    QFont f = b->font();
    f.setPointSizeF(f.pointSizeF() * 1.3);
    b->setFont(f);
  }
  connect(back_, &QPushButton::pressed, this, [this] { press(-1); });
  connect(forward_, &QPushButton::pressed, this, [this] { press(1); });
  connect(back_, &QPushButton::released, this, [this] {
    if (held_ < 0 && key_held_ == 0) release();
  });
  connect(forward_, &QPushButton::released, this, [this] {
    if (held_ > 0 && key_held_ == 0) release();
  });
  speed_ = new QSlider(Qt::Horizontal, this);
  speed_->setObjectName(QStringLiteral("jogSpeedSlider"));
  speed_->setRange(5, 100);
  speed_->setSingleStep(5);
  speed_->setPageStep(10);
  speed_->setValue(50);
  speed_->setFocusPolicy(Qt::NoFocus);  // the arrows jog; the slider is set with the mouse
  speed_label_ = new QLabel(this);
  speed_value_ = new QLabel(this);
  speed_value_->setMinimumWidth(40);
  connect(speed_, &QSlider::valueChanged, this, [this] {
    speed_value_->setText(QStringLiteral("%1 %").arg(speed_->value()));
    if (held_ != 0 || joy_jogging_) send();  // a new speed while held takes effect at once
    if (hoist_held_ != 0) sendHoists();
  });
  status_ = wrapped_label(this, QStringLiteral("jogStatusLabel"));
  refusal_ = wrapped_label(this, QStringLiteral("jogRefusalLabel"));
  refusal_->setStyleSheet(theme::text_style(theme::kError));
  // Its line kept whether it says something or not: nothing below moves when it appears.
  refusal_->setMinimumHeight(refusal_->fontMetrics().lineSpacing() + 2);
  joy_device_ = named<QLineEdit>(this, QStringLiteral("joystickDeviceField"));
  joy_button_ = named<QPushButton>(this, QStringLiteral("joystickButton"));
  joy_button_->setCheckable(true);
  joy_button_->setFocusPolicy(Qt::TabFocus);
  joy_ = new JoystickInput(this);
  hoist_label_ = new QLabel(this);
  raise_ = named<QPushButton>(this, QStringLiteral("hoistRaiseButton"));
  raise_->setText(QStringLiteral("▲"));
  lower_ = named<QPushButton>(this, QStringLiteral("hoistLowerButton"));
  lower_->setText(QStringLiteral("▼"));
  for (QPushButton* b : {raise_, lower_}) {
    b->setFocusPolicy(Qt::NoFocus);  // held, like ◀ / ▶
    b->setMinimumWidth(56);
    b->setFont(back_->font());
  }
  hoist_cranes_ = named<QComboBox>(this, QStringLiteral("hoistCranesBox"));
  hoist_cranes_->setFocusPolicy(Qt::NoFocus);
  hoist_cranes_->addItems({QString(), QString(), QString()});  // texts: retranslate()
  hoist_keys_ = wrapped_label(this, QStringLiteral("hoistKeysLabel"));
  connect(raise_, &QPushButton::pressed, this,
          [this] { pressHoists(1, hoist_cranes_->currentIndex()); });
  connect(lower_, &QPushButton::pressed, this,
          [this] { pressHoists(-1, hoist_cranes_->currentIndex()); });
  for (QPushButton* b : {raise_, lower_}) {
    connect(b, &QPushButton::released, this, [this] {
      if (hoist_key_held_ == 0) releaseHoists();
    });
  }
  connect(joy_button_, &QPushButton::toggled, this, &JogPanel::setJoystickOpen);
  connect(joy_, &JoystickInput::command, this, [this](double c, bool) { joystickCommand(c); });
  connect(joy_, &JoystickInput::lost, this, &JogPanel::joystickLost);

  auto* grid = new QGridLayout(this);
  grid->addWidget(back_, 0, 0);
  grid->addWidget(forward_, 0, 1);
  grid->addWidget(speed_label_, 0, 2);
  grid->addWidget(speed_, 0, 3);
  grid->addWidget(speed_value_, 0, 4);
  grid->setColumnStretch(3, 1);
  grid->addWidget(raise_, 1, 0);
  grid->addWidget(lower_, 1, 1);
  grid->addWidget(hoist_label_, 1, 2);
  grid->addWidget(hoist_cranes_, 1, 3, 1, 2);
  grid->addWidget(hoist_keys_, 2, 0, 1, 5);
  grid->addWidget(status_, 3, 0, 1, 5);
  grid->addWidget(refusal_, 4, 0, 1, 5);
  joy_label_ = new QLabel(this);
  grid->addWidget(joy_label_, 5, 0, 1, 2);
  grid->addWidget(joy_device_, 5, 2, 1, 2);
  grid->addWidget(joy_button_, 5, 4);
  setHoists(false);

  heartbeat_.setInterval(resendIntervalMs());
  connect(&heartbeat_, &QTimer::timeout, this, [this] {
    if (held_ != 0 || joy_jogging_) send();
    if (hoist_held_ != 0) sendHoists();
  });
  connect(adapter_, &DriveAdapter::stateChanged, this, &JogPanel::refresh);
  qApp->installEventFilter(this);
  retranslate();
  speed_value_->setText(QStringLiteral("%1 %").arg(speed_->value()));
  refresh();
}

JogPanel::~JogPanel() {
  qApp->removeEventFilter(this);
}

double JogPanel::fraction() const {
  return speed_->value() / 100.0;
}

void JogPanel::setFraction(double f) {
  speed_->setValue(static_cast<int>(std::lround(std::clamp(f, 0.05, 1.0) * 100.0)));
}

int JogPanel::resendIntervalMs() const {
  const double heartbeat = adapter_->drivesConfig().jog_heartbeat_ms;
  return std::clamp(static_cast<int>(heartbeat / 3.0), 10, 150);
}

// A press of either axis: refused in words unless a jog is allowed now; else the heartbeat
// that repeats the held command runs.
bool JogPanel::beginHold() {
  const auto p = adapter_->jogPermission();
  if (!p.ok) {
    showRefusal(p.why);
    refresh();
    return false;
  }
  refusal_->clear();
  heartbeat_.setInterval(resendIntervalMs());
  heartbeat_.start();
  return true;
}

void JogPanel::press(int dir) {
  if (dir == 0 || !beginHold()) return;
  held_ = dir > 0 ? 1 : -1;
  send();
  refresh();
}

void JogPanel::showRefusal(const QString& why) {
  refusal_->setText(tr("⚠ Jog refused: %1.").arg(why));
  refusal_->setToolTip(refusal_->text());
  emit refused(why);
}

void JogPanel::release() {
  key_held_ = 0;
  if (held_ == 0) return;
  held_ = 0;
  if (hoist_held_ == 0) heartbeat_.stop();
  joy_jogging_ = false;  // the stick goes back to the centre before it jogs again
  // A shaped stop; sent only where it means something (a jog on or starting).
  const ControllerState st = adapter_->snapshot().state;
  if (st == ControllerState::Jogging || st == ControllerState::Armed) emit jogCommand(0.0);
  refresh();
}

void JogPanel::send() {
  emit jogCommand(held_ != 0 ? held_ * fraction() : joy_cmd_ * fraction());
}

void JogPanel::pressHoists(int dir, int cranes) {
  if (dir == 0 || !hoists_ || !beginHold()) return;
  hoist_held_ = dir > 0 ? 1 : -1;
  hoist_which_ = std::clamp(cranes, 0, 2);
  sendHoists();
  refresh();
}

void JogPanel::releaseHoists() {
  hoist_key_held_ = 0;
  if (hoist_held_ == 0) return;
  hoist_held_ = 0;
  if (held_ == 0 && !joy_jogging_) heartbeat_.stop();
  const ControllerState st = adapter_->snapshot().state;
  if (st == ControllerState::Jogging || st == ControllerState::Armed) emit hoistJogCommand(0, 0);
  refresh();
}

void JogPanel::sendHoists() {
  const double c = hoist_held_ * fraction();
  emit hoistJogCommand(hoist_which_ == Crane2Hook ? 0.0 : c, hoist_which_ == Crane1Hook ? 0.0 : c);
}

void JogPanel::setHoists(bool shown) {
  if (!shown) releaseHoists();
  hoists_ = shown;
  for (QWidget* w :
       std::initializer_list<QWidget*>{raise_, lower_, hoist_label_, hoist_cranes_, hoist_keys_})
    w->setVisible(shown);
  refresh();
}

void JogPanel::setJoystickOpen(bool open) {
  if (!open) {
    const bool was = joy_->isOpen();
    joy_->close();
    joystickCommand(0.0);
    if (was) emit logLine(tr("Joystick closed."), false);
    return;
  }
  const QString path = joy_device_->text().trimmed();
  QString error;
  if (path.isEmpty()) {
    error = tr("no device given (e.g. /dev/input/event5)");
  } else if (joy_->open(path, {}, &error)) {
    emit logLine(tr("Joystick %1 open: jogs while its trigger (dead-man) is held.").arg(path),
                 false);
    return;
  }
  emit logLine(tr("Joystick not opened: %1").arg(error), true);
  const QSignalBlocker block(joy_button_);
  joy_button_->setChecked(false);
}

void JogPanel::joystickCommand(double command) {
  const double before = joy_cmd_;
  joy_cmd_ = std::clamp(command, -1.0, 1.0);
  if (held_ != 0) return;  // the buttons and keys have it meanwhile
  if (joy_cmd_ == 0.0) {
    if (joy_jogging_) {
      joy_jogging_ = false;
      if (hoist_held_ == 0) heartbeat_.stop();
      const ControllerState st = adapter_->snapshot().state;
      if (st == ControllerState::Jogging || st == ControllerState::Armed) emit jogCommand(0.0);
    }
    refresh();
    return;
  }
  if (!joy_jogging_) {
    // A jog starts only from the centre: a stick left deflected after a stop stays still.
    if (before != 0.0) return;
    const auto p = adapter_->jogPermission();
    if (!p.ok) {
      showRefusal(p.why);
      return;
    }
    refusal_->clear();
    joy_jogging_ = true;
    heartbeat_.setInterval(resendIntervalMs());
    heartbeat_.start();
  }
  send();
  refresh();
}

void JogPanel::joystickLost() {
  emit logLine(tr("Joystick lost: shaped stop of both trolleys."), true);
  joystickCommand(0.0);
  joy_->close();
  const QSignalBlocker block(joy_button_);
  joy_button_->setChecked(false);
}

QString JogPanel::statusText() const {
  const Snapshot& s = adapter_->snapshot();
  const auto p = adapter_->jogPermission();
  QStringList parts;
  if (s.state == ControllerState::Jogging || s.state == ControllerState::Decelerating) {
    const auto& r1 = s.drives[0].predicted_rest_m;
    const auto& r2 = s.drives[1].predicted_rest_m;
    if (r1 && r2) {
      parts << tr("Will stop at x1 = %1 m, x2 = %2 m").arg(*r1, 0, 'f', 3).arg(*r2, 0, 'f', 3);
    }
    const auto& h = s.hoist_jog_command;
    if (h[0] != 0 || h[1] != 0) {
      const double c = h[0] != 0 ? h[0] : h[1];
      const QString hooks = h[0] == 0   ? tr("crane 2's hook")
                            : h[1] == 0 ? tr("crane 1's hook")
                                        : tr("both hooks");
      parts << (c > 0 ? tr("Raising %1 at %2 % of the hoist jog speed")
                      : tr("Lowering %1 at %2 % of the hoist jog speed"))
                   .arg(hooks)
                   .arg(std::fabs(c) * 100, 0, 'f', 0);
    }
    if (s.jog_at_travel_limit) parts << tr("held at travel limit");
    if (parts.isEmpty())
      parts << tr("Jogging at %1 % of the jog speed").arg(s.jog_command * 100, 0, 'f', 0);
  } else if (p.ok) {
    parts << tr(
        "Hold ◀ / ▶ or the Left / Right arrow keys to jog both trolleys; let go for a "
        "shaped stop.");
  } else {
    parts << tr("Jog locked: %1").arg(p.why);
  }
  return parts.join(QStringLiteral(" · "));
}

void JogPanel::refresh() {
  const auto p = adapter_->jogPermission();
  // The jog ended under the operator's hand (a stop, a fault, its heartbeat missed): nothing
  // more is sent until the next press.
  if ((held_ != 0 || joy_jogging_ || hoist_held_ != 0) && !p.ok) {
    held_ = 0;
    key_held_ = 0;
    joy_jogging_ = false;
    hoist_held_ = 0;
    hoist_key_held_ = 0;
    heartbeat_.stop();
  }
  back_->setEnabled(p.ok);
  forward_->setEnabled(p.ok);
  raise_->setEnabled(p.ok);
  lower_->setEnabled(p.ok);
  const QString why = p.ok ? QString() : tr("Locked: %1").arg(p.why);
  back_->setToolTip(why.isEmpty() ? tr("Hold to jog both trolleys towards travel min") : why);
  forward_->setToolTip(why.isEmpty() ? tr("Hold to jog both trolleys towards travel max") : why);
  raise_->setToolTip(why.isEmpty() ? tr("Hold to raise the chosen hooks (the ropes shorten)")
                                   : why);
  lower_->setToolTip(why.isEmpty() ? tr("Hold to lower the chosen hooks (the ropes pay out)")
                                   : why);
  status_->setText(statusText());
  const ControllerState st = adapter_->snapshot().state;
  const bool moving = st == ControllerState::Jogging || st == ControllerState::Decelerating;
  // Every cycle's snapshot comes here: the style is re-applied only when it changes.
  const QString style = moving ? theme::text_style(theme::kOk, true)
                        : p.ok ? theme::text_style(theme::kMuted)
                               : theme::text_style(theme::kWarning);
  if (style != status_->styleSheet()) status_->setStyleSheet(style);
}

bool JogPanel::takesKey(QObject* watched, int key) const {
  const bool jogKey = direction(key) != 0 || (hoists_ && hoistDirection(key) != 0);
  if (!jogKey || !isVisible()) return false;
  auto* w = qobject_cast<QWidget*>(watched);
  if (!w || w->window() != window()) return false;
  return !isEditor(w);
}

bool JogPanel::eventFilter(QObject* watched, QEvent* e) {
  switch (e->type()) {
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
      if (keyEvent(watched, static_cast<QKeyEvent*>(e))) return true;
      break;
    case QEvent::WindowDeactivate:
      if (watched == window()) {
        release();
        releaseHoists();
      }
      break;
    case QEvent::ApplicationStateChange:
      if (QGuiApplication::applicationState() != Qt::ApplicationActive) {
        release();
        releaseHoists();
      }
      break;
    default:
      break;
  }
  return QGroupBox::eventFilter(watched, e);
}

// A jog key pressed or let go: true when the panel took it. The trolleys' arrows and the
// hoists' Page Up / Page Down are held independently (both may be held at once).
bool JogPanel::keyEvent(QObject* watched, QKeyEvent* k) {
  const bool hoistKey = hoistDirection(k->key()) != 0;
  int& heldKey = hoistKey ? hoist_key_held_ : key_held_;
  if (k->type() == QEvent::KeyRelease && heldKey != 0 && k->key() == heldKey) {
    // The held key let go, wherever the focus went meanwhile.
    if (!k->isAutoRepeat()) hoistKey ? releaseHoists() : release();
    return true;
  }
  if (!takesKey(watched, k->key())) return false;
  if (k->type() == QEvent::KeyPress && !k->isAutoRepeat() && heldKey == 0) {
    heldKey = k->key();
    if (hoistKey) {
      pressHoists(hoistDirection(k->key()), hoistCranes(k->modifiers()));
      if (hoist_held_ == 0) hoist_key_held_ = 0;  // refused
    } else {
      press(direction(k->key()));
      if (held_ == 0) key_held_ = 0;
    }
  }
  return true;  // auto-repeats too: the focused widget does not step meanwhile
}

void JogPanel::hideEvent(QHideEvent* e) {
  release();
  releaseHoists();
  QGroupBox::hideEvent(e);
}

void JogPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QGroupBox::changeEvent(e);
}

void JogPanel::retranslate() {
  setTitle(tr("Jog (hold to run)"));
  speed_label_->setText(tr("Speed"));
  speed_->setToolTip(
      tr("Jog speed, a fraction of the drives' jog speed limit (also the "
         "joystick's full deflection)"));
  hoist_label_->setText(tr("Hooks of"));
  hoist_cranes_->setItemText(BothHooks, tr("both cranes"));
  hoist_cranes_->setItemText(Crane1Hook, tr("crane 1 only"));
  hoist_cranes_->setItemText(Crane2Hook, tr("crane 2 only"));
  hoist_cranes_->setToolTip(tr("Which hooks ▲ / ▼ move"));
  hoist_keys_->setText(
      tr("Hold ▲ / ▼ or PgUp / PgDn to raise / lower both hooks (Shift: crane 1's only, "
         "Ctrl: crane 2's only); one hook alone is shaped, as it swings the load."));
  joy_label_->setText(tr("Joystick"));
  joy_device_->setPlaceholderText(tr("/dev/input/eventN (off)"));
  joy_button_->setText(tr("Use joystick"));
  joy_button_->setToolTip(
      tr("Proportional jog from a Linux evdev joystick: X axis, trigger as "
         "dead-man"));
  refresh();
}

}  // namespace dualcrane
