// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QGroupBox>
#include <QString>
#include <QTimer>

#include "dualcrane/drivers/controller.hpp"

class QComboBox;
class QKeyEvent;
class QLabel;
class QLineEdit;
class QPushButton;
class QSlider;

namespace dualcrane {

class DriveAdapter;
class JoystickInput;

// Hold-to-run jog of both trolleys together: ◀ / ▶ buttons and the Left / Right arrow keys
// jog at the chosen fraction of the jog speed while held; letting go is a shaped stop. While a
// direction is held the command is re-sent well within the controller's jog heartbeat (so its
// dead-man timeout does not fire); losing the window, the application's focus or the panel
// itself (another tab) lets go. Auto-repeated keys change nothing. Jogs only where the
// controller's table allows it (armed); otherwise the panel says why and sends nothing.
// Optionally a joystick (Linux evdev, off by default) jogs proportionally, scaled by the same
// speed fraction, while its dead-man button is held; letting go of either, or losing the
// device, is a shaped stop, and after any stop the stick must come back to the centre first.
// With hoist drives (setHoists) the hooks jog the same way: ▲ / ▼ buttons for the cranes chosen
// beside them, and Page Up / Page Down (both hooks; with Shift crane 1's only, with Ctrl crane
// 2's only), at the same speed fraction, re-sent the same way, let go the same way.
class JogPanel : public QGroupBox {
  Q_OBJECT

 public:
  JogPanel(DriveAdapter* adapter, QWidget* parent = nullptr);
  ~JogPanel() override;

  // -1 (towards travel min) or +1: jog at the chosen fraction until release().
  void press(int direction);
  void release();
  int held() const { return held_; }
  // +1 raises, -1 lowers the hooks of `cranes` (HoistCranes) at the chosen fraction until
  // releaseHoists(); refused (and said) as press() is, and without hoist drives.
  enum HoistCranes { BothHooks = 0, Crane1Hook = 1, Crane2Hook = 2 };
  void pressHoists(int direction, int cranes);
  void releaseHoists();
  int hoistHeld() const { return hoist_held_; }
  // Whether the drives have hoists: the hoist row is shown, Page Up / Page Down taken.
  void setHoists(bool shown);
  bool hoistsShown() const { return hoists_; }
  QPushButton* raiseButton() const { return raise_; }
  QPushButton* lowerButton() const { return lower_; }
  QComboBox* hoistCranesBox() const { return hoist_cranes_; }
  // The chosen fraction of the jog speed, 0.05..1.
  double fraction() const;
  void setFraction(double f);
  // What the status line says: where the trolleys will stop, a travel limit holding the jog
  // back, or why jogging is locked.
  QString statusText() const;
  // The heartbeat's period: a third of the drives' jog_heartbeat_ms (at most 150 ms).
  int resendIntervalMs() const;

  QPushButton* backButton() const { return back_; }
  QPushButton* forwardButton() const { return forward_; }
  QSlider* speedSlider() const { return speed_; }
  QLabel* statusLabel() const { return status_; }
  // The last refused jog, in words, next to the buttons until a jog is allowed again.
  QLabel* refusalLabel() const { return refusal_; }
  void showRefusal(const QString& why);
  QLineEdit* joystickField() const { return joy_device_; }
  QPushButton* joystickButton() const { return joy_button_; }
  // A joystick's command as JoystickInput reports it (also what tests feed in).
  void joystickCommand(double command);
  void joystickLost();

  // Whether a key event anywhere in the application is a jog key the panel takes: Left /
  // Right (and with hoists Page Up / Page Down) while the panel is shown in the active window
  // and the focus is not in a text or number field (where those keys move the cursor).
  bool takesKey(QObject* watched, int key) const;

 public slots:
  void refresh();  // from the adapter's latest snapshot

 signals:
  // The command to send now (press, re-send while held, 0 on release).
  void jogCommand(double command);
  // The hoists' command to send now, per crane -1..1 (+ raises), likewise.
  void hoistJogCommand(double crane1, double crane2);
  // A press the controller's table refuses, with the reason in words.
  void refused(const QString& why);
  void logLine(const QString& text, bool problem);

 protected:
  bool eventFilter(QObject* watched, QEvent* e) override;
  void changeEvent(QEvent* e) override;
  void hideEvent(QHideEvent* e) override;

 private:
  void retranslate();
  void send();
  void sendHoists();
  // Either axis's press: false (and the refusal shown) unless a jog is allowed now; else the
  // heartbeat runs.
  bool beginHold();
  bool keyEvent(QObject* watched, QKeyEvent* k);
  void setJoystickOpen(bool open);

  DriveAdapter* adapter_;
  QPushButton* back_ = nullptr;
  QPushButton* forward_ = nullptr;
  QSlider* speed_ = nullptr;
  QLabel* speed_label_ = nullptr;
  QLabel* speed_value_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* refusal_ = nullptr;
  QLabel* joy_label_ = nullptr;
  QTimer heartbeat_;
  int held_ = 0;      // the direction held now (0: none)
  int key_held_ = 0;  // the arrow key held now (0: none)
  QLineEdit* joy_device_ = nullptr;
  QPushButton* joy_button_ = nullptr;
  JoystickInput* joy_ = nullptr;
  double joy_cmd_ = 0;        // the stick's command, -1..1 (0 without its dead-man)
  bool joy_jogging_ = false;  // the stick's command is being sent (armed, not since stopped)
  QLabel* hoist_label_ = nullptr;
  QPushButton* raise_ = nullptr;
  QPushButton* lower_ = nullptr;
  QComboBox* hoist_cranes_ = nullptr;
  QLabel* hoist_keys_ = nullptr;
  bool hoists_ = false;
  int hoist_held_ = 0;      // +1 raising, -1 lowering, 0: none
  int hoist_which_ = 0;     // the HoistCranes of the held command
  int hoist_key_held_ = 0;  // Page Up / Page Down held now (0: none)
};

}  // namespace dualcrane
