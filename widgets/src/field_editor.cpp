// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/field_editor.hpp"

#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

#include "dualcrane/messages.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "theme.hpp"
#include "wheel_guard.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

namespace {

constexpr int kMaxDecimals = 9;

// Enough decimals to show `v` exactly (up to kMaxDecimals), never fewer than the table asks
// for: rounding a loaded 0.105 m to 0.11 m would change the physics behind the user's back.
int decimals_for(double v, int at_least) {
  for (int d = std::max(0, at_least); d < kMaxDecimals; ++d) {
    const double p = std::pow(10.0, d);
    if (std::abs(std::round(v * p) / p - v) <= 1e-12 * std::max(1.0, std::abs(v))) return d;
  }
  return kMaxDecimals;
}

// Arrow keys step by about a hundredth of the typical magnitude, so one press is a visible but
// small change whatever the unit.
double step_for(double typical, int decimals) {
  const double floor_step = std::pow(10.0, -decimals);
  if (!(std::abs(typical) > 0)) return floor_step;
  return std::max(floor_step, std::pow(10.0, std::floor(std::log10(std::abs(typical))) - 2));
}

// A limit, exactly: the core's number_text, so a range reads the same in every front end.
QString number(double v) {
  return QString::fromStdString(number_text(v));
}

// The table speaks ASCII ("kg m^2") for the CLI; the GUI can afford the real symbols.
QString pretty_unit(QString u) {
  u.replace(QLatin1String("^2"), QStringLiteral("²"));
  u.replace(QLatin1String("^3"), QStringLiteral("³"));
  u.replace(QLatin1Char(' '), QStringLiteral("·"));
  return u;
}

}  // namespace

// The spin box of a FieldEditor. It reads typed text with parse_number_text() instead of the
// locale's rules (which take "12,5" for 125 and drop the "e" of "1e1"), shows a value with as
// many decimals as it needs (never fewer than the table asks for). The wheel changes it only
// when it has the focus (install_wheel_guard(), the studio's one rule for every field).
class ValueSpinBox : public QDoubleSpinBox {
 public:
  ValueSpinBox(int min_decimals, QWidget* parent)
      : QDoubleSpinBox(parent), min_decimals_(min_decimals) {
    // Rounding happens at the 9th decimal only; what is shown is up to textFromValue().
    setDecimals(kMaxDecimals);
  }
  QLineEdit* edit() const { return lineEdit(); }
  QString stripped(QString text) const {
    if (!prefix().isEmpty() && text.startsWith(prefix())) text.remove(0, prefix().size());
    if (!suffix().isEmpty() && text.endsWith(suffix())) text.chop(suffix().size());
    return text.trimmed();
  }

 protected:
  // Anything may be typed (a keystroke refused here would silently change the number being
  // typed); only a text that is one number in range is acceptable, the rest is refused at
  // the field when committed.
  QValidator::State validate(QString& text, int&) const override {
    const NumberText r = parse_number_text(stripped(text));
    if (r.value && *r.value >= minimum() && *r.value <= maximum()) return QValidator::Acceptable;
    return QValidator::Intermediate;
  }
  void fixup(QString&) const override {}
  double valueFromText(const QString& text) const override {
    const NumberText r = parse_number_text(stripped(text));
    return r.value ? *r.value : value();
  }
  QString textFromValue(double v) const override {
    return QString::number(v, 'f', decimals_for(v, min_decimals_));
  }

 private:
  int min_decimals_;
};

FieldSpec field_spec_from(const ParamInfo& info, const QString& prefix) {
  FieldSpec s;
  s.key = prefix + QString::fromStdString(info.key);
  s.label = QByteArray::fromStdString(info.label);
  s.symbol = QString::fromStdString(info.symbol);
  s.unit = pretty_unit(QString::fromStdString(info.unit));
  s.min = info.min;
  s.max = info.max;
  s.min_exclusive = info.min_exclusive;
  s.has_range = true;
  s.decimals = info.decimals;
  s.description = QByteArray::fromStdString(info.description);
  return s;
}

QString range_text(const FieldSpec& s) {
  if (!s.has_range) return {};
  const QString sym = s.symbol.isEmpty() ? QStringLiteral("x") : s.symbol;
  const QString unit = s.unit.isEmpty() ? QString() : QStringLiteral(" ") + s.unit;
  const double k = s.display_scale;
  const QString lo =
      number(s.min * k) + (s.min_exclusive ? QStringLiteral(" < ") : QStringLiteral(" ≤ "));
  if (!std::isfinite(s.max)) {
    return sym + (s.min_exclusive ? QStringLiteral(" > ") : QStringLiteral(" ≥ ")) +
           number(s.min * k) + unit;
  }
  return lo + sym + QStringLiteral(" ≤ ") + number(s.max * k) + unit;
}

namespace {

// Fields no editor shows, named in words: the custom impulses' elements (the impulse table
// numbers its rows from 1) and their sum, with the config key beside the words for whoever
// edits the file. Anything else is its config key.
QString field_words(const std::string& field) {
  const QString f = QString::fromStdString(field);
  static const QRegularExpression element(
      QStringLiteral("^shaper\\.(times|amplitudes)\\[(\\d+)\\]$"));
  const QRegularExpressionMatch m = element.match(f);
  if (m.hasMatch()) {
    const QString row = QString::number(m.captured(2).toLongLong() + 1);
    return m.captured(1) == QLatin1String("times")
               ? QCoreApplication::translate("dualcrane::FieldEditor", "time of impulse %1 (%2)")
                     .arg(row, f)
               : QCoreApplication::translate("dualcrane::FieldEditor",
                                             "amplitude of impulse %1 (%2)")
                     .arg(row, f);
  }
  if (f == QLatin1String("shaper.amplitudes"))
    return QCoreApplication::translate("dualcrane::FieldEditor", "sum of the amplitudes (%1)")
        .arg(f);
  return f;
}

}  // namespace

QString issue_text(const ValidationIssue& issue, const FieldSpec* spec) {
  const QString message = QString::fromStdString(issue.message);
  if (issue.allowed.empty()) return message;
  const QString label = spec ? QCoreApplication::translate(spec->context, spec->label.constData())
                             : field_words(issue.field);
  const QString unit = pretty_unit(QString::fromStdString(issue.unit));
  // bounds_text() speaks ASCII ("0 < value <= 500 m"); here the value is the field's symbol.
  QString allowed = QString::fromStdString(issue.allowed);
  const QString symbol =
      spec && !spec->symbol.isEmpty()
          ? spec->symbol
          : QCoreApplication::translate("dualcrane::FieldEditor", "value", "in 0 < value <= 5");
  allowed.replace(QLatin1String("value"), symbol);
  allowed.replace(QLatin1String("<="), QStringLiteral("≤"));
  allowed.replace(QLatin1String(">="), QStringLiteral("≥"));
  if (!unit.isEmpty()) allowed.replace(QString::fromStdString(issue.unit), unit);
  if (!std::isfinite(issue.value)) {
    return QCoreApplication::translate("dualcrane::FieldEditor",
                                       "%1 = %2 is not a finite number (allowed: %3)")
        .arg(label, number(issue.value), allowed);
  }
  const QString value = unit.isEmpty() ? number(issue.value) : number(issue.value) + ' ' + unit;
  return QCoreApplication::translate("dualcrane::FieldEditor",
                                     "%1 = %2 is out of range (allowed: %3)")
      .arg(label, value, allowed);
}

FieldEditor::FieldEditor(FieldSpec spec, QWidget* parent)
    : QWidget(parent), spec_(std::move(spec)) {
  install_wheel_guard();
  label_ = new QLabel(this);
  spin_ = new ValueSpinBox(spec_.decimals, this);
  spin_->setObjectName(spec_.key);
  // Wide enough for any typed value: the core decides what is allowed and says why.
  spin_->setRange(-1e12, 1e12);
  // valueChanged() only when the text is committed (Enter, focus out, arrow keys).
  spin_->setKeyboardTracking(false);
  spin_->setAccelerated(true);
  spin_->setFocusPolicy(Qt::StrongFocus);
  spin_->setAlignment(Qt::AlignRight);
  spin_->setMinimumWidth(110);
  if (!spec_.unit.isEmpty()) spin_->setSuffix(QStringLiteral(" ") + spec_.unit);
  label_->setBuddy(spin_);

  error_ = message_label(this, theme::kError);
  error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  QFont ef = error_->font();
  ef.setPointSizeF(ef.pointSizeF() * 0.9);
  error_->setFont(ef);

  auto* col = new QVBoxLayout(this);
  col->setContentsMargins(0, 0, 0, 0);
  col->setSpacing(2);
  row_ = new QHBoxLayout;
  row_->setContentsMargins(0, 0, 0, 0);
  row_->setSpacing(4);
  row_->addWidget(spin_, 1);
  col->addLayout(row_);
  col->addWidget(error_);

  connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double) {
    setInputState(false, {});
    emit edited(spec_.key, value());
  });
  connect(spin_->edit(), &QLineEdit::textEdited, this, &FieldEditor::onTextEdited);
  connect(spin_, &QAbstractSpinBox::editingFinished, this, &FieldEditor::onEditingFinished);
  retranslate();
}

QDoubleSpinBox* FieldEditor::spinBox() const {
  return spin_;
}

void FieldEditor::onTextEdited(const QString& text) {
  typed_ = text;
  setInputState(true, {});
}

void FieldEditor::onEditingFinished() {
  if (!pending_) return;
  // A committed number arrives through valueChanged(); still pending here means the text was
  // the value already shown, or was refused and the field kept its value.
  const NumberText r = parse_number_text(spin_->stripped(typed_));
  const double kept = spin_->value();
  if (r.value && std::abs(*r.value - kept) <= 1e-9 * std::max(1.0, std::abs(kept))) {
    setInputState(false, {});
    return;
  }
  const QString what = spin_->stripped(typed_);
  QString why = r.problem;
  if (why.isEmpty() && r.value) {
    why = tr("“%1” is outside what the field can hold").arg(what);
  } else if (why.isEmpty()) {
    why = what.isEmpty() ? tr("the field was left empty") : tr("“%1” is not a number").arg(what);
  }
  setInputState(false, tr("%1; the field keeps %2").arg(why, spin_->text().trimmed()));
}

void FieldEditor::setInputState(bool pending, const QString& problem) {
  if (pending == pending_ && problem == input_problem_) return;
  pending_ = pending;
  input_problem_ = problem;
  updateMessage();
  emit inputStateChanged();
}

QString FieldEditor::labelText() const {
  return QCoreApplication::translate(spec_.context, spec_.label.constData());
}

double FieldEditor::value() const {
  return spin_->value() / spec_.display_scale;
}

void FieldEditor::setValue(double v) {
  const double shown = v * spec_.display_scale;
  {
    const QSignalBlocker block(spin_);
    spin_->setSingleStep(step_for(shown, spec_.decimals));
    spin_->setValue(shown);
  }
  setInputState(false, {});
}

void FieldEditor::addTrailingWidget(QWidget* w) {
  row_->addWidget(w);
}

void FieldEditor::setIssue(const QString& message) {
  if (message == issue_) return;
  issue_ = message;
  updateMessage();
}

void FieldEditor::updateMessage() {
  QStringList lines;
  if (!input_problem_.isEmpty()) lines << input_problem_;
  if (!issue_.isEmpty()) lines << issue_;
  QPalette p = spin_->palette();
  if (lines.isEmpty()) {
    p = QPalette();
    error_->clear();
    error_->setVisible(false);
  } else {
    p.setColor(QPalette::Base, theme::kErrorBack);
    error_->setText(QStringLiteral("⚠ ") + lines.join(QStringLiteral("\n⚠ ")));
    error_->setVisible(true);
  }
  spin_->setPalette(p);
  spin_->setAccessibleDescription(lines.join(QLatin1Char('\n')));
  updateToolTip();
}

void FieldEditor::retranslate() {
  const QString text = QCoreApplication::translate(spec_.context, spec_.label.constData());
  label_->setText(spec_.symbol.isEmpty()
                      ? text
                      : QStringLiteral("%1 <i>%2</i>").arg(text.toHtmlEscaped(), spec_.symbol));
  spin_->setAccessibleName(text);
  updateToolTip();
}

void FieldEditor::updateToolTip() {
  QStringList lines;
  const QString title = QCoreApplication::translate(spec_.context, spec_.label.constData());
  lines << QStringLiteral("<b>%1</b>").arg(title.toHtmlEscaped());
  if (!spec_.description.isEmpty()) {
    lines << QCoreApplication::translate(spec_.context, spec_.description.constData())
                 .toHtmlEscaped();
  }
  const QString range = range_text(spec_);
  if (!range.isEmpty()) {
    lines << QCoreApplication::translate("dualcrane::FieldEditor", "Allowed: %1")
                 .arg(range.toHtmlEscaped());
  }
  lines << QStringLiteral("<tt>%1</tt>").arg(spec_.key);
  lines << QCoreApplication::translate("dualcrane::FieldEditor",
                                       "Enter or leaving the field applies a typed value; a "
                                       "decimal comma is read as a point.");
  for (const QString& m : {input_problem_, issue_}) {
    if (!m.isEmpty()) lines << theme::coloured(m.toHtmlEscaped(), theme::kError);
  }
  const QString tip = lines.join(QStringLiteral("<br>"));
  spin_->setToolTip(tip);
  label_->setToolTip(tip);
}

void FieldEditor::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

}  // namespace dualcrane
