// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QList>
#include <QMessageBox>
#include <QString>

class QDialog;
class QObject;
class QWidget;

// Dialogs that never block the E-STOP.
//
// Qt's modal dialogs (QDialog::exec(), the static QMessageBox and QFileDialog functions) block
// mouse input to every other window, the main window's E-STOP button included. These run a
// dialog to completion the same way (the call returns when it is closed), but without Qt's
// modality: while it is open, every other window shown at that moment ignores the operator's
// input (mouse, keys, shortcuts), except for the widgets and actions marked live, so the
// E-STOP button can still be clicked and its shortcut still works. F12 works everywhere.
namespace dualcrane {

// Marks `o` (a widget with everything inside it, or an action) as taking input while a dialog
// is open.
void set_always_live(QObject* o);

// Like QDialog::exec(): shows `dialog` and returns its result once it is closed.
int run_dialog(QDialog& dialog);
// The dialogs run_dialog() has open now, innermost last.
QList<QDialog*> open_dialogs();

QMessageBox::StandardButton ask_question(
    QWidget* parent, const QString& title, const QString& text,
    QMessageBox::StandardButtons buttons = QMessageBox::Yes | QMessageBox::No,
    QMessageBox::StandardButton default_button = QMessageBox::NoButton);
void show_warning(QWidget* parent, const QString& title, const QString& text);
void show_information(QWidget* parent, const QString& title, const QString& text);
// Rich text, no icon, one Close button (the shortcut list, the About box).
void show_rich_text(QWidget* parent, const QString& title, const QString& html);

// Empty when cancelled. A save dialog asks before replacing an existing file.
QString open_file_name(QWidget* parent, const QString& caption, const QString& dir,
                       const QString& filter);
// `default_suffix` (e.g. "json") is added to a name typed without one.
QString save_file_name(QWidget* parent, const QString& caption, const QString& path,
                       const QString& filter, QString* selected_filter = nullptr,
                       const QString& default_suffix = {});

}  // namespace dualcrane
