// SPDX-License-Identifier: GPL-3.0-or-later
// The parameter editors come from the core's metadata table, keep loaded values exact, refuse
// bad values at the field with the core's reason, and help with a block's inertia.
#include <QApplication>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalSpy>
#include <QTimer>
#include <QtTest>

#include "dualcrane/config.hpp"
#include "dualcrane/widgets/block_inertia.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/inertia_dialog.hpp"
#include "dualcrane/widgets/move_panel.hpp"
#include "dualcrane/widgets/parameter_panel.hpp"
#include "dualcrane/widgets/soft_modal.hpp"

using namespace dualcrane;

class TestParameterPanel : public QObject {
  Q_OBJECT

 private slots:
  void oneEditorPerTableRowWithUnitRangeAndDecimals() {
    ParameterPanel p(QStringLiteral("crane."));
    const auto& table = crane_param_table();
    // One per row, and crane 2's own rope below the rope length.
    QCOMPARE(p.editors().size(), static_cast<qsizetype>(table.size()) + 1);
    QVERIFY(p.editor(QStringLiteral("crane.rope_lengths.1")));
    for (const ParamInfo& info : table) {
      FieldEditor* e = p.editor(QStringLiteral("crane.") + QString::fromStdString(info.key));
      QVERIFY2(e, info.key.c_str());
      QCOMPARE(e->spec().decimals, info.decimals);
      QVERIFY(e->spinBox()->decimals() >= info.decimals);
      QCOMPARE(e->value(), info.default_value);
      if (!info.unit.empty())
        QVERIFY2(!e->spinBox()->suffix().trimmed().isEmpty(), info.key.c_str());
      // The allowed range, from the same table the core validates with, is in the tooltip.
      QVERIFY2(e->spinBox()->toolTip().contains(QString::number(info.max, 'g', 6)),
               info.key.c_str());
    }
    QVERIFY(p.editor(QStringLiteral("crane.rope_length"))
                ->spinBox()
                ->suffix()
                .contains(QStringLiteral("m")));
    QVERIFY(p.editor(QStringLiteral("crane.payload_inertia"))
                ->spinBox()
                ->suffix()
                .contains(QStringLiteral("kg·m²")));
  }

  // Crane 2's rope follows the rope length until edited apart; then the rope length is
  // crane 1's own (issue 23), and both show what the crane has.
  void eachCraneHasItsOwnRope() {
    ParameterPanel p(QStringLiteral("crane."));
    FieldEditor* l = p.editor(QStringLiteral("crane.rope_length"));
    FieldEditor* l2 = p.editor(QStringLiteral("crane.rope_lengths.1"));
    QCOMPARE(l2->value(), 10.0);
    l->spinBox()->setValue(9.0);
    QCOMPARE(rope_lengths(p.params())[1], 9.0);
    QVERIFY(equal_ropes(p.params()));
    l2->spinBox()->setValue(8.0);
    QCOMPARE(rope_lengths(p.params())[0], 9.0);
    QCOMPARE(rope_lengths(p.params())[1], 8.0);
    l->spinBox()->setValue(9.5);
    QCOMPARE(rope_lengths(p.params())[0], 9.5);
    QCOMPARE(rope_lengths(p.params())[1], 8.0);
    CraneParams c;
    set_rope_lengths(c, 10, 9);
    p.setParams(c);
    QCOMPARE(l->value(), 10.0);
    QCOMPARE(l2->value(), 9.0);
  }

  void loadedValuesAreNotRounded() {
    // The paper's experiment: b = 0.105 m, more decimals than a coarse editor would show.
    ParameterPanel p(QStringLiteral("crane."));
    CraneParams c;
    c.com_offset = 0.105;
    c.payload_mass = 1.2345;
    p.setParams(c);
    QCOMPARE(p.params().com_offset, 0.105);
    QCOMPARE(p.editor(QStringLiteral("crane.com_offset"))->value(), 0.105);
    QCOMPARE(p.editor(QStringLiteral("crane.payload_mass"))->value(), 1.2345);
  }

  void anEditChangesOnlyThatValue() {
    ParameterPanel p(QStringLiteral("design."));
    CraneParams c;
    c.com_offset = 0.105;
    p.setParams(c);
    QSignalSpy edited(&p, &ParameterPanel::edited);
    p.editor(QStringLiteral("design.rope_length"))->spinBox()->setValue(7.5);
    QCOMPARE(edited.count(), 1);
    QCOMPARE(p.params().rope_length, 7.5);
    QCOMPARE(p.params().com_offset, 0.105);
    // setParams is silent: loading a file is not an edit.
    p.setParams(CraneParams{});
    QCOMPARE(edited.count(), 1);
  }

  void issuesLandOnTheirFieldOnly() {
    ParameterPanel p(QStringLiteral("crane."));
    CraneParams c;
    c.gravity = -1;
    const auto issues = validate(c, "crane.");
    QVERIFY(!issues.empty());
    for (const auto& i : issues)
      QVERIFY(p.showIssue(QString::fromStdString(i.field), QString::fromStdString(i.message)));
    QVERIFY(p.editor(QStringLiteral("crane.gravity"))->hasIssue());
    QVERIFY(!p.editor(QStringLiteral("crane.rope_length"))->hasIssue());
    QVERIFY(!p.showIssue(QStringLiteral("design.gravity"), QStringLiteral("not mine")));
    p.clearIssues();
    QVERIFY(!p.editor(QStringLiteral("crane.gravity"))->hasIssue());
  }

  void blockInertiaFormula() {
    QCOMPARE(block_inertia(1000, 2, 2), 1000.0 * 8 / 12);
    QCOMPARE(block_inertia(12, 3, 0), 9.0);
    QCOMPARE(block_inertia(0, 5, 5), 0.0);
    InertiaDialog d(600, 1.0, 2.0);
    QCOMPARE(d.inertia(), 600.0 * 5 / 12);
  }

  void inertiaHelperProposesTheAttachmentBlockAndSetsJ() {
    ParameterPanel p(QStringLiteral("crane."));
    CraneParams c;  // m = 1000 kg, a = 1 m, b = 1 m
    c.com_offset = 0.5;
    p.setParams(c);
    QSignalSpy edited(&p, &ParameterPanel::edited);
    // The dialog runs without Qt's modality (the E-STOP stays clickable): find it by name.
    QTimer::singleShot(0, [] {
      const auto open = open_dialogs();
      if (!open.isEmpty()) open.last()->accept();
    });
    p.openInertiaHelper();
    QCOMPARE(edited.count(), 1);
    // Ropes at the block's top corners: w = 2a = 2 m, h = 2b = 1 m; J = 416.67 kg·m², taken
    // to the six digits the dialog shows.
    const double j = block_inertia(1000, 2.0, 1.0);
    QVERIFY(std::abs(p.params().payload_inertia - j) <= 1e-6 * j);
    QCOMPARE(p.editor(QStringLiteral("crane.payload_inertia"))->value(), 416.667);
  }

  void moveFieldsFollowTheProfile() {
    MovePanel m;
    Config c;
    c.move.profile = MoveProfile::SCurve;
    c.move.max_jerk = 0.7;
    m.setConfig(c);
    QVERIFY(m.editor(QStringLiteral("move.max_jerk"))->isVisibleTo(&m));
    QVERIFY(!m.editor(QStringLiteral("move.alpha"))->isVisibleTo(&m));
    Config out;
    m.applyTo(out);
    QCOMPARE(out.move.profile, MoveProfile::SCurve);
    QCOMPARE(out.move.max_jerk, 0.7);
    // A refused value on a field the profile hides is still shown, on the profile.
    c.move.profile = MoveProfile::Exponential;
    m.setConfig(c);
    QVERIFY(m.showIssue(QStringLiteral("move.max_jerk"), QStringLiteral("jerk problem")));
    bool shown = false;
    for (QLabel* l : m.findChildren<QLabel*>())
      shown = shown || (l->isVisibleTo(&m) && l->text().contains(QStringLiteral("jerk problem")));
    QVERIFY(shown);
  }
};

QTEST_MAIN(TestParameterPanel)
#include "test_mainwindow_params.moc"
