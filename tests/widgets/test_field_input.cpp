// SPDX-License-Identifier: GPL-3.0-or-later
// What a typed number becomes (issue 7, item 6): nothing until Enter or leaving the field, so
// "30" never passes through 3; "12,5" is 12.5 and never 125; "1e1" is 10 and never 11; a text
// that is not one number is refused at the field, visibly, and changes nothing.
#include <QApplication>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QVBoxLayout>
#include <QtTest>

#include "dualcrane/params.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/number_text.hpp"

using namespace dualcrane;

namespace {

FieldSpec ropeSpec() {
  for (const ParamInfo& p : crane_param_table()) {
    if (p.key == "rope_length") return field_spec_from(p, QStringLiteral("crane."));
  }
  qFatal("no rope_length in the table");
}

// A field and a neighbour to move the focus to, in an active window.
struct Form {
  QWidget window;
  FieldEditor* field = nullptr;
  QLineEdit* other = nullptr;
  Form() {
    auto* lay = new QVBoxLayout(&window);
    field = new FieldEditor(ropeSpec(), &window);
    other = new QLineEdit(&window);
    lay->addWidget(field);
    lay->addWidget(other);
    field->setValue(10.0);
    window.show();
    window.activateWindow();
  }
  QDoubleSpinBox* spin() const { return field->spinBox(); }
  // Replaces the number with `text` the way a user types it, key by key.
  void type(const QString& text) const {
    spin()->setFocus();
    spin()->selectAll();
    QTest::keyClicks(spin(), text);
  }
  QString shownIssue() const {
    for (QLabel* l : field->findChildren<QLabel*>()) {
      if (l != field->label() && l->isVisible() && l->text().startsWith(QStringLiteral("⚠")))
        return l->text();
    }
    return {};
  }
};

}  // namespace

class TestFieldInput : public QObject {
  Q_OBJECT

 private slots:
  void numbersAreReadStrictly_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<bool>("number");
    QTest::addColumn<double>("value");
    QTest::addColumn<bool>("incomplete");
    QTest::newRow("point") << "12.5" << true << 12.5 << false;
    QTest::newRow("decimal comma") << "12,5" << true << 12.5 << false;
    QTest::newRow("exponent") << "1e1" << true << 10.0 << false;
    QTest::newRow("negative exponent") << "2.5E-3" << true << 0.0025 << false;
    QTest::newRow("signs and spaces") << " -0.5 " << true << -0.5 << false;
    QTest::newRow("plus") << "+3" << true << 3.0 << false;
    QTest::newRow("trailing separator") << "12," << true << 12.0 << false;
    QTest::newRow("thousands or decimals?") << "1,000" << false << 0.0 << false;
    QTest::newRow("two separators") << "1,234.5" << false << 0.0 << false;
    QTest::newRow("two points") << "1.2.3" << false << 0.0 << false;
    QTest::newRow("group space") << "1 000" << false << 0.0 << false;
    QTest::newRow("letters") << "abc" << false << 0.0 << false;
    QTest::newRow("unit typed along") << "10m" << false << 0.0 << false;
    QTest::newRow("too large") << "1e400" << false << 0.0 << false;
    QTest::newRow("empty") << "" << false << 0.0 << true;
    QTest::newRow("sign only") << "-" << false << 0.0 << true;
    QTest::newRow("exponent pending") << "1e" << false << 0.0 << true;
    QTest::newRow("exponent sign pending") << "1e-" << false << 0.0 << true;
  }
  void numbersAreReadStrictly() {
    QFETCH(QString, text);
    QFETCH(bool, number);
    QFETCH(double, value);
    QFETCH(bool, incomplete);
    const NumberText r = parse_number_text(text);
    QCOMPARE(r.value.has_value(), number);
    if (number) QCOMPARE(*r.value, value);
    QCOMPARE(r.incomplete(), incomplete);
    if (!number && !incomplete) QVERIFY2(!r.problem.isEmpty(), "a refusal says why");
  }

  void typingCommitsOnlyOnEnter() {
    Form f;
    QVERIFY(QTest::qWaitForWindowActive(&f.window));
    QSignalSpy edited(f.field, &FieldEditor::edited);
    f.type(QStringLiteral("30"));
    // "3" was on screen for a moment; nothing downstream saw it, nor 30 yet.
    QCOMPARE(edited.count(), 0);
    QCOMPARE(f.field->value(), 10.0);
    QVERIFY(f.field->hasPendingEdit());
    QTest::keyClick(f.spin(), Qt::Key_Return);
    QCOMPARE(edited.count(), 1);
    QCOMPARE(edited.at(0).at(1).toDouble(), 30.0);
    QVERIFY(!f.field->hasPendingEdit());
  }

  void leavingTheFieldCommitsToo() {
    Form f;
    QVERIFY(QTest::qWaitForWindowActive(&f.window));
    QSignalSpy edited(f.field, &FieldEditor::edited);
    f.type(QStringLiteral("7.25"));
    QCOMPARE(edited.count(), 0);
    f.other->setFocus();
    QTRY_COMPARE(edited.count(), 1);
    QCOMPARE(f.field->value(), 7.25);
    QVERIFY(!f.field->hasPendingEdit());
  }

  void aDecimalCommaAndAnExponentAreWhatTheySay() {
    Form f;
    QVERIFY(QTest::qWaitForWindowActive(&f.window));
    f.type(QStringLiteral("12,5"));
    QTest::keyClick(f.spin(), Qt::Key_Return);
    QCOMPARE(f.field->value(), 12.5);  // never 125
    f.type(QStringLiteral("1e1"));
    QTest::keyClick(f.spin(), Qt::Key_Return);
    QCOMPARE(f.field->value(), 10.0);  // never 11
    f.type(QStringLiteral("0.10555"));
    QTest::keyClick(f.spin(), Qt::Key_Return);
    QCOMPARE(f.field->value(), 0.10555);  // not rounded to the table's decimals
    QVERIFY2(f.spin()->text().startsWith(QStringLiteral("0.10555")), qPrintable(f.spin()->text()));
    QVERIFY(f.field->inputProblem().isEmpty());
  }

  void aTextThatIsNotOneNumberIsRefusedVisibly() {
    Form f;
    QVERIFY(QTest::qWaitForWindowActive(&f.window));
    QSignalSpy edited(f.field, &FieldEditor::edited);
    QSignalSpy input(f.field, &FieldEditor::inputStateChanged);
    for (const char* bad : {"1,000", "abc", "1.2.3"}) {
      f.type(QString::fromLatin1(bad));
      QTest::keyClick(f.spin(), Qt::Key_Return);
      QCOMPARE(edited.count(), 0);
      QCOMPARE(f.field->value(), 10.0);
      QVERIFY2(f.field->inputProblem().contains(QString::fromLatin1(bad)),
               qPrintable(f.field->inputProblem()));
      QVERIFY2(f.field->inputProblem().contains(QStringLiteral("keeps 10")),
               qPrintable(f.field->inputProblem()));
      QVERIFY2(!f.shownIssue().isEmpty(), "the refusal is shown at the field");
      QVERIFY(!f.field->hasPendingEdit());
    }
    QVERIFY(f.field->inputProblem().contains(QStringLiteral("not a number")) ||
            f.field->inputProblem().contains(QStringLiteral("separator")));
    QVERIFY(input.count() > 0);
    // A good value clears it.
    f.type(QStringLiteral("11"));
    QTest::keyClick(f.spin(), Qt::Key_Return);
    QCOMPARE(f.field->value(), 11.0);
    QVERIFY(f.field->inputProblem().isEmpty());
    QVERIFY(f.shownIssue().isEmpty());
  }

  void arrowKeysStillStepAtOnce() {
    Form f;
    QVERIFY(QTest::qWaitForWindowActive(&f.window));
    QSignalSpy edited(f.field, &FieldEditor::edited);
    f.spin()->setFocus();
    QTest::keyClick(f.spin(), Qt::Key_Up);
    QCOMPARE(edited.count(), 1);
    QVERIFY(f.field->value() > 10.0);
  }
};

QTEST_MAIN(TestFieldInput)
#include "test_field_input.moc"
