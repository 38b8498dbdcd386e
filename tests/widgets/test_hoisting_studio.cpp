// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 23, the studio's part of hoisting: the Move panel edits move.hoist (editors from
// hoist_param_table(), checked by validate(Config), round-tripping through the file), the
// animation reads out each rope at the sample shown, and the Sensitivity tab draws the plant's
// period along the hoist. Numbers are checked against the hoist's own kinematics and the
// periods of the crane with fixed ropes, not against the widgets.
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QGroupBox>
#include <QLabel>
#include <QSignalSpy>
#include <QtTest>
#include <cmath>

#include "dualcrane/angles.hpp"
#include "dualcrane/config.hpp"
#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/scenario.hpp"
#include "dualcrane/widgets/animation_view.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"
#include "dualcrane/widgets/drive_console.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/hoist_group.hpp"
#include "dualcrane/widgets/move_panel.hpp"
#include "dualcrane/widgets/sensitivity_plot.hpp"
#include "test_mainwindow_support.hpp"

using namespace dualcrane;

namespace {

Config tandem_hoisting() {
  return load_config(DUALCRANE_PRESETS_DIR "/tandem-hoisting.json");
}

const QString kSpeed = QStringLiteral("move.hoist.speed");
const QString kTarget1 = QStringLiteral("move.hoist.rope_lengths_to.0");

// The period of the preset's crane hanging still from ropes of length l.
double fixed_rope_period(double l) {
  CraneParams p = tandem_hoisting().crane;
  set_rope_lengths(p, l, l);
  return compute_periods(p).linearized_s;
}

}  // namespace

class TestHoistingStudio : public QObject {
  Q_OBJECT

 private slots:
  // One editor per row of the core's hoist table, with its range in the tooltip.
  void hoistEditorsComeFromTheTable() {
    MovePanel m;
    for (const ParamInfo& info : hoist_param_table()) {
      FieldEditor* e = m.editor(QStringLiteral("move.hoist.") + QString::fromStdString(info.key));
      QVERIFY2(e, info.key.c_str());
      QCOMPARE(e->spec().max, info.max);
      QCOMPARE(e->spec().min_exclusive, info.min_exclusive);
      QVERIFY2(e->spinBox()->toolTip().contains(QString::number(info.max, 'g', 6)),
               info.key.c_str());
    }
  }

  // Open, edit, save, open again: the hoist and the rope schedule survive.
  void theHoistRoundTripsThroughTheFile() {
    const Config c = tandem_hoisting();
    QVERIFY(c.move.hoist);
    MovePanel m;
    m.setConfig(c);
    QVERIFY(m.hoistGroup()->isChecked());
    Config out = c;
    out.move.hoist.reset();
    m.applyTo(out);
    QVERIFY(out.move.hoist);
    QCOMPARE(*out.move.hoist, *c.move.hoist);

    m.editor(kTarget1)->spinBox()->setValue(7.5);
    m.hoistGroup()->profileCombo()->setCurrentIndex(1);  // S-curve
    QVERIFY(m.editor(QStringLiteral("move.hoist.jerk"))->isVisibleTo(&m));
    m.editor(QStringLiteral("move.hoist.jerk"))->spinBox()->setValue(0.8);
    QComboBox* schedule = m.hoistGroup()->scheduleCombo();
    schedule->setCurrentIndex(schedule->findData(static_cast<int>(RopeScheduleMode::Warp)));
    m.applyTo(out);
    QVERIFY(validate(out).empty());
    const Config reopened = parse_config(to_json_text(out), "saved");
    QVERIFY(reopened.move.hoist);
    QCOMPARE(reopened.move.hoist->rope_lengths_to[0], 7.5);
    QCOMPARE(reopened.move.hoist->rope_lengths_to[1], 6.0);
    QVERIFY(reopened.move.hoist->scurve);
    QCOMPARE(reopened.move.hoist->jerk, 0.8);
    QCOMPARE(reopened.shaper.rope_schedule, RopeScheduleMode::Warp);

    MovePanel again;
    again.setConfig(reopened);
    QCOMPARE(again.editor(kTarget1)->value(), 7.5);
    QCOMPARE(again.hoistGroup()->scheduleCombo()->currentData().toInt(),
             static_cast<int>(RopeScheduleMode::Warp));
  }

  // Unchecked: no move.hoist in the config or the file; checked again, nothing was lost.
  void disablingRemovesTheHoist() {
    MovePanel m;
    m.setConfig(tandem_hoisting());
    m.editor(kSpeed)->spinBox()->setValue(0.3);
    m.hoistGroup()->setChecked(false);
    Config out = tandem_hoisting();
    m.applyTo(out);
    QVERIFY(!out.move.hoist);
    QVERIFY(!QString::fromStdString(to_json_text(out)).contains(QStringLiteral("\"hoist\"")));
    QVERIFY(!parse_config(to_json_text(out)).move.hoist);
    m.hoistGroup()->setChecked(true);
    m.applyTo(out);
    QVERIFY(out.move.hoist);
    QCOMPARE(out.move.hoist->speed, 0.3);
  }

  // A hoist speed of 9 m/s is refused at its field with the table's range; the case the
  // studio previews and would save stays the valid one.
  void anOutOfRangeValueIsRefusedAtItsField() {
    testing::Studio s;
    s->setConfig(tandem_hoisting());
    QVERIFY(s.waitSettled());
    FieldEditor* e = s.type(kSpeed, 9.0);
    QVERIFY(!s->editedConfigValid());
    QVERIFY2(e->issue().contains(QStringLiteral("Hoist speed")), qPrintable(e->issue()));
    QVERIFY2(e->issue().contains(QStringLiteral("9")), qPrintable(e->issue()));
    QVERIFY2(e->issue().contains(QStringLiteral("≤ 5")), qPrintable(e->issue()));
    QVERIFY(s->lastValidConfig());
    QCOMPARE(s->lastValidConfig()->move.hoist->speed, 0.4);
    QCOMPARE(s->shownPreview()->config.move.hoist->speed, 0.4);
    // Targets the payload cannot hang from (both ropes 0.5 m, shorter than the 2 m between
    // a trolley and its attachment point): said in the hoist group, the valid case kept.
    s.type(kSpeed, 0.4);
    QVERIFY(s->editedConfigValid());
    s.type(kTarget1, 0.5);
    s.type(QStringLiteral("move.hoist.rope_lengths_to.1"), 0.5);
    QVERIFY(!s->editedConfigValid());
    const QString why = s->movePanel()->hoistGroup()->issueText();
    QVERIFY2(why.contains(QStringLiteral("cannot hang at rest")), qPrintable(why));
    // The last valid case: crane 1's 0.5 m (a tilted payload still hangs), crane 2's 6 m.
    QCOMPARE(s->lastValidConfig()->move.hoist->rope_lengths_to[1], 6.0);
  }

  // While hoisting, the readout is each rope's length at the time shown and its change from
  // the start. The preset's hoist: 10 -> 6 m from t = 1 s at 0.4 m/s², 0.4 m/s, so at t = 6 s
  // each rope has run 0.2 m accelerating and 0.4 m/s × 4 s cruising: 8.20 m, −1.80 m.
  void theAnimationReadsOutTheRopes() {
    Config c = tandem_hoisting();
    c.shaper.type = ShaperType::Unshaped;
    c.simulation.duration = 15;
    c.simulation.record_samples = true;
    const CaseResult r = run_case(c);
    AnimationView v;
    v.resize(900, 600);
    v.setCrane(c.crane);
    v.setRuns(&r.sim, &r.sim);
    v.setTime(6.0);
    QCOMPARE(v.ropeText(AnimationView::Run::Shaped),
             QStringLiteral("rope 1: 8.20 m (−1.80 m)   rope 2: 8.20 m (−1.80 m)"));
    v.setTime(14.0);  // after the hoist's end at 12 s
    QCOMPARE(v.ropeText(AnimationView::Run::Unshaped),
             QStringLiteral("rope 1: 6.00 m (−4.00 m)   rope 2: 6.00 m (−4.00 m)"));
    // Drawn too: the view paints without failing at every instant.
    QVERIFY(!v.grab().isNull());

    // Fixed ropes: no rope line, as before.
    Config fixed = c;
    fixed.move.hoist.reset();
    const CaseResult f = run_case(fixed);
    v.setRuns(&f.sim, &f.sim);
    QVERIFY(v.ropeText(AnimationView::Run::Shaped).isEmpty());
  }

  // The Sensitivity tab's curve runs from the hoist's start (1 s) to its end (12 s) and from
  // the period of the crane on 10 m ropes to that on 6 m ropes; without hoisting it is gone.
  void thePeriodAlongTheHoistEndsAtTheFixedRopePeriods() {
    testing::Studio s;
    s->setConfig(tandem_hoisting());
    QVERIFY(s.waitSettled());
    QVERIFY(s->shownPreview()->computed_off_gui_thread);
    const SensitivityPlot* plot = s->sensitivityPlot();
    QVERIFY(plot->showsHoistPeriods());
    const auto data = plot->hoistPeriodCurve()->data();
    QVERIFY(data->size() > 10);
    const QCPGraphData first = *data->constBegin();
    const QCPGraphData last = *(data->constEnd() - 1);
    QCOMPARE(first.key, 1.0);
    QVERIFY(std::abs(last.key - 12.0) < 1e-9);
    const double t10 = fixed_rope_period(10), t6 = fixed_rope_period(6);
    QVERIFY(t10 > t6 + 1.0);  // the curve has somewhere to go
    QVERIFY2(std::abs(first.value - t10) < 1e-9 * t10, qPrintable(QString::number(first.value)));
    QVERIFY2(std::abs(last.value - t6) < 1e-9 * t6, qPrintable(QString::number(last.value)));
    // Falls all the way: shorter ropes, shorter period.
    double previous = first.value;
    for (auto it = data->constBegin() + 1; it != data->constEnd(); ++it) {
      QVERIFY(it->value <= previous + 1e-12);
      previous = it->value;
    }
    // The rest angle at the ends: the level payload's ropes, sin θ1 = (D − 2a) / 2l with
    // D = 6 m, a = 1 m, so 11.54° on 10 m ropes and 19.47° on 6 m ones.
    const auto rest = plot->hoistRestCurve()->data();
    QVERIFY(std::abs(std::abs(rest->constBegin()->value) - std::asin(0.2) * kDegPerRad) < 1e-9);
    QVERIFY(std::abs(std::abs((rest->constEnd() - 1)->value) - std::asin(1.0 / 3) * kDegPerRad) <
            1e-9);

    Config plain = tandem_hoisting();
    plain.move.hoist.reset();
    s->setConfig(plain);
    QVERIFY(s.waitSettled());
    QVERIFY(!plot->showsHoistPeriods());
    QVERIFY(s->shownPreview()->hoist_periods.empty());
  }

  // Hoist drives (the drives file's "role": "hoist"): a panel each beside the trolleys', their
  // rope shown, and the case's move with hoisting admitted and run on all four: the ropes end
  // where the case's hoist takes them.
  void theHoistDrivesHaveTheirPanelsAndRunTheHoist() {
    testing::Studio s;
    s->setConfig(tandem_hoisting());
    QVERIFY(s.waitSettled());
    s->tabs()->setCurrentIndex(testing::kDrivesTab);  // it takes the case's plan when shown
    DriveConsole& dc = *s->driveConsole();
    QFile f(QStringLiteral(":/drives/sim-hoists.json"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const auto cfg = drivers::parse_drives_config(f.readAll().toStdString(), "sim-hoists.json");
    QString error;
    QVERIFY2(dc.setDrivesConfig(cfg, &error), qPrintable(error));
    auto* hoist1 = dc.findChild<QGroupBox*>(QStringLiteral("driveBox3"));
    auto* hoist2 = dc.findChild<QGroupBox*>(QStringLiteral("driveBox4"));
    QVERIFY(hoist1 && hoist2);
    QTRY_VERIFY(!hoist1->isHidden() && !hoist2->isHidden());
    QCOMPARE(hoist2->title(), QStringLiteral("Hoist 2"));
    auto* state3 = dc.findChild<QLabel*>(QStringLiteral("state3"));
    auto* detail4 = dc.findChild<QLabel*>(QStringLiteral("detail4"));
    QCOMPARE(state3->text(), QStringLiteral("Not connected"));

    QVERIFY(testing::connectAndArm(dc));
    QTRY_COMPARE_WITH_TIMEOUT(state3->text(), QStringLiteral("Operation enabled"),
                              testing::kDrivesTimeoutMs);
    QTRY_VERIFY2_WITH_TIMEOUT(detail4->text().contains(QStringLiteral("rope 10.000 m;")),
                              qPrintable(detail4->text()), testing::kDrivesTimeoutMs);
    QTRY_VERIFY2_WITH_TIMEOUT(dc.canStart(), qPrintable(dc.readinessText()), 30000);
    QSignalSpy ended(dc.adapter(), &DriveAdapter::moveFinished);
    dc.startMove();
    QVERIFY(ended.wait(60000) || ended.count() > 0);
    const auto summary = ended.takeFirst().at(0).value<drivers::RunSummary>();
    QVERIFY2(summary.completed, summary.stop_message.c_str());
    const drivers::Snapshot snap = dc.adapter()->snapshot();
    QCOMPARE(snap.hoists.size(), std::size_t{2});
    for (const drivers::DriveSnapshot& h : snap.hoists) {
      QVERIFY(h.rope_length_m);
      QVERIFY2(std::abs(*h.rope_length_m - 6.0) < 0.01,
               qPrintable(QString::number(*h.rope_length_m)));
    }
    QTRY_VERIFY2_WITH_TIMEOUT(detail4->text().contains(QStringLiteral("rope 6.00")),
                              qPrintable(detail4->text()), testing::kDrivesTimeoutMs);
    dc.disconnectDrives();
  }
};

QTEST_MAIN(TestHoistingStudio)
#include "test_hoisting_studio.moc"
