// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>
#include <QWidget>

#include "dualcrane/params.hpp"

class QDoubleSpinBox;
class QHBoxLayout;
class QLabel;

namespace dualcrane {

// What an editor needs to know about one number; built from crane_param_table() for the crane
// and design values so the editors, their ranges and decimals come from one place.
struct FieldSpec {
  QString key;       // dotted config path, e.g. "crane.rope_length"
  QByteArray label;  // source text; translated in `context` when shown
  const char* context = "dualcrane::ParamTable";
  QString symbol;           // e.g. "l"; shown after the label
  QString unit;             // e.g. "m", shown as the spin box suffix
  double min = 0, max = 0;  // shown in the tooltip only: validation belongs to the core
  bool min_exclusive = false;
  bool has_range = false;
  int decimals = 2;          // at least this many; more when a loaded value needs them
  double display_scale = 1;  // shown value = config value * scale (e.g. 100 for a % field)
  QByteArray description;    // source text for the tooltip
};

FieldSpec field_spec_from(const ParamInfo& info, const QString& prefix);
QString range_text(const FieldSpec& s);  // "0 < l ≤ 100 m"

// A refused value in the UI language: "<label> = <value> is out of range (allowed: <range>)"
// from the issue's field, value, unit and allowed range (the label and symbol from `spec`,
// else the dotted field), the value as the core read it, never rounded (number_text:
// rope_length = 500.0000001 must not read 500). Issues that are not one range keep the core's
// sentence.
QString issue_text(const ValidationIssue& issue, const FieldSpec* spec = nullptr);

class ValueSpinBox;  // field_editor.cpp

// One number: its label, a spin box with the unit, and the reason when the value is refused.
// The spin box accepts anything finite so that a bad value can be typed, then refused *here*
// with the core's message, rather than clamped silently.
//
// Typing changes nothing until the text is committed by Enter or by leaving the field (the
// arrow keys and PgUp/PgDn commit at once): "30" never passes through 3. The text is read by
// parse_number_text(): "12,5" is 12.5, "1e1" is 10, and a text that is not one number is
// refused at the field, which keeps its last value and says so.
class FieldEditor : public QWidget {
  Q_OBJECT

 public:
  explicit FieldEditor(FieldSpec spec, QWidget* parent = nullptr);

  const FieldSpec& spec() const { return spec_; }
  QString key() const { return spec_.key; }
  QLabel* label() const { return label_; }  // placed by the owning form
  QDoubleSpinBox* spinBox() const;

  double value() const;         // in config units
  void setValue(double value);  // in config units; emits nothing
  // Tool buttons etc. shown right of the spin box.
  void addTrailingWidget(QWidget* w);

  void setIssue(const QString& message);  // empty clears
  QString issue() const { return issue_; }
  bool hasIssue() const { return !issue_.isEmpty(); }

  // Text typed but not committed yet (Enter or leaving the field commits it).
  bool hasPendingEdit() const { return pending_; }
  // The last committed text was not a number; the field kept its value. Cleared by the next
  // edit of the field.
  QString inputProblem() const { return input_problem_; }
  // The translated label, for messages that name the field.
  QString labelText() const;

  void retranslate();

 signals:
  void edited(const QString& key, double value);
  // hasPendingEdit() or inputProblem() changed.
  void inputStateChanged();

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void updateToolTip();
  void updateMessage();
  void onTextEdited(const QString& text);
  void onEditingFinished();
  void setInputState(bool pending, const QString& problem);

  FieldSpec spec_;
  QLabel* label_ = nullptr;
  ValueSpinBox* spin_ = nullptr;
  QLabel* error_ = nullptr;
  QHBoxLayout* row_ = nullptr;
  QString issue_;
  bool pending_ = false;
  QString typed_;  // the text of the pending edit
  QString input_problem_;
};

}  // namespace dualcrane
