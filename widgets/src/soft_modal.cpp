// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/soft_modal.hpp"

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QEvent>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeyEvent>
#include <QPointer>
#include <QShortcut>
#include <QWidget>
#include <algorithm>

#include "emergency_key_filter.hpp"

namespace dualcrane {

namespace {

const char* const kLive = "dualcraneAlwaysLive";

QList<QPointer<QDialog>>& registry() {
  static QList<QPointer<QDialog>> open;
  return open;
}

bool live(const QObject* o) {
  for (const QObject* p = o; p; p = p->parent()) {
    if (p->property(kLive).toBool()) return true;
    if (p->isWidgetType() && static_cast<const QWidget*>(p)->isWindow()) break;
  }
  return false;
}

bool input_event(QEvent::Type t) {
  switch (t) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    case QEvent::Wheel:
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
    case QEvent::Shortcut:
    case QEvent::ContextMenu:
    case QEvent::TouchBegin:
    case QEvent::TouchUpdate:
    case QEvent::TouchEnd:
    case QEvent::TabletPress:
    case QEvent::TabletRelease:
    case QEvent::DragEnter:
    case QEvent::Drop:
      return true;
    default:
      return false;
  }
}

// While a dialog is open: the windows that were there before it take no input but the live
// one's. Installed on the application, so it sees every event first (F12 passes untouched).
class InputGate : public QObject {
 public:
  explicit InputGate(QList<QPointer<QWidget>> gated) : gated_(std::move(gated)) {
    qApp->installEventFilter(this);
  }
  ~InputGate() override { qApp->removeEventFilter(this); }

 protected:
  bool eventFilter(QObject* watched, QEvent* e) override {
    if (!input_event(e->type()) || live(watched)) return false;
    if (e->type() == QEvent::KeyPress || e->type() == QEvent::KeyRelease) {
      if (static_cast<QKeyEvent*>(e)->key() == EmergencyKeyFilter::kKey) return false;
    }
    return inGatedWindow(watched);
  }

 private:
  bool gatedWindow(const QWidget* w) const {
    if (!w) return false;
    const QWidget* top = w->window();
    return std::any_of(gated_.begin(), gated_.end(),
                       [top](const QPointer<QWidget>& g) { return g && g == top; });
  }
  bool inGatedWindow(QObject* o) const {
    if (o->isWidgetType()) return gatedWindow(static_cast<QWidget*>(o));
    if (auto* a = qobject_cast<QAction*>(o)) {
      for (QObject* w : a->associatedObjects()) {
        if (w->isWidgetType() && gatedWindow(static_cast<QWidget*>(w))) return true;
      }
      return false;
    }
    if (auto* s = qobject_cast<QShortcut*>(o)) {
      return s->parent() && s->parent()->isWidgetType() &&
             gatedWindow(static_cast<QWidget*>(s->parent()));
    }
    return false;
  }

  QList<QPointer<QWidget>> gated_;
};

QMessageBox::StandardButton message_box(QWidget* parent, QMessageBox::Icon icon,
                                        const QString& title, const QString& text,
                                        QMessageBox::StandardButtons buttons,
                                        QMessageBox::StandardButton def) {
  QMessageBox box(icon, title, text, buttons, parent);
  if (def != QMessageBox::NoButton) box.setDefaultButton(def);
  const int r = run_dialog(box);
  if (box.clickedButton()) return box.standardButton(box.clickedButton());
  return static_cast<QMessageBox::StandardButton>(r);
}

}  // namespace

void set_always_live(QObject* o) {
  o->setProperty(kLive, true);
}

QList<QDialog*> open_dialogs() {
  QList<QDialog*> out;
  for (const auto& d : registry()) {
    if (d) out << d.data();
  }
  return out;
}

int run_dialog(QDialog& dialog) {
  QList<QPointer<QWidget>> gated;
  for (QWidget* w : QApplication::topLevelWidgets()) {
    if (w != &dialog && w->isVisible() && !(w->windowType() == Qt::Popup)) gated << w;
  }
  const InputGate gate(gated);
  // Qt's modality is what would block the E-STOP: this dialog has none.
  dialog.setModal(false);
  dialog.setWindowModality(Qt::NonModal);
  QEventLoop loop;
  QObject::connect(&dialog, &QDialog::finished, &loop, &QEventLoop::quit);
  registry().append(&dialog);
  dialog.show();
  dialog.raise();
  dialog.activateWindow();
  if (dialog.isVisible()) loop.exec(QEventLoop::DialogExec);
  registry().removeAll(&dialog);
  registry().removeAll(nullptr);
  return dialog.result();
}

QMessageBox::StandardButton ask_question(QWidget* parent, const QString& title, const QString& text,
                                         QMessageBox::StandardButtons buttons,
                                         QMessageBox::StandardButton default_button) {
  return message_box(parent, QMessageBox::Question, title, text, buttons, default_button);
}

void show_warning(QWidget* parent, const QString& title, const QString& text) {
  message_box(parent, QMessageBox::Warning, title, text, QMessageBox::Ok, QMessageBox::Ok);
}

void show_information(QWidget* parent, const QString& title, const QString& text) {
  message_box(parent, QMessageBox::Information, title, text, QMessageBox::Ok, QMessageBox::Ok);
}

void show_rich_text(QWidget* parent, const QString& title, const QString& html) {
  QMessageBox box(QMessageBox::NoIcon, title, html, QMessageBox::Close, parent);
  box.setTextFormat(Qt::RichText);
  run_dialog(box);
}

QString open_file_name(QWidget* parent, const QString& caption, const QString& dir,
                       const QString& filter) {
  QFileDialog d(parent, caption, dir, filter);
  // A native dialog could be modal behind Qt's back.
  d.setOption(QFileDialog::DontUseNativeDialog);
  d.setAcceptMode(QFileDialog::AcceptOpen);
  d.setFileMode(QFileDialog::ExistingFile);
  if (run_dialog(d) != QDialog::Accepted || d.selectedFiles().isEmpty()) return {};
  return d.selectedFiles().constFirst();
}

QString save_file_name(QWidget* parent, const QString& caption, const QString& path,
                       const QString& filter, QString* selected_filter,
                       const QString& default_suffix) {
  QFileDialog d(parent, caption, path, filter);
  if (!default_suffix.isEmpty()) d.setDefaultSuffix(default_suffix);
  d.setOption(QFileDialog::DontUseNativeDialog);
  // Its own overwrite question would be a modal QMessageBox: asked below instead.
  d.setOption(QFileDialog::DontConfirmOverwrite);
  d.setAcceptMode(QFileDialog::AcceptSave);
  d.setFileMode(QFileDialog::AnyFile);
  for (;;) {
    if (run_dialog(d) != QDialog::Accepted || d.selectedFiles().isEmpty()) return {};
    const QString chosen = d.selectedFiles().constFirst();
    if (selected_filter) *selected_filter = d.selectedNameFilter();
    if (!QFileInfo::exists(chosen)) return chosen;
    const auto answer = ask_question(
        parent, caption,
        QCoreApplication::translate("dualcrane::SoftModal", "%1 already exists. Replace it?")
            .arg(QFileInfo(chosen).fileName()),
        QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
    if (answer == QMessageBox::Yes) return chosen;
  }
}

}  // namespace dualcrane
