// SPDX-License-Identifier: GPL-3.0-or-later
// The studio's robust design (Robustness tab): the box it builds is the CLI's, so its design is
// the core's (and the CLI's) to the bit; a cancel leaves the case as it was; a box outside a
// parameter's range is refused with the field, the value and the range; "Use as the case's
// shaper" makes the sequence the case's custom shaper.
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QtTest>
#include <cmath>

#include "dualcrane/config.hpp"
#include "dualcrane/robust_design.hpp"
#include "dualcrane/widgets/robust_design_panel.hpp"
#include "dualcrane/widgets/robustness_panel.hpp"
#include "test_mainwindow_support.hpp"

using dualcrane::Config;
using dualcrane::RobustDesignPanel;
using dualcrane::ShaperType;

namespace {

constexpr int kDesignTimeoutMs = 60000;

Config paperPreset() {
  return dualcrane::load_config(DUALCRANE_PRESETS_DIR "/paper-simulation.json");
}

// `p` set to the paper preset, rope length ± 5 % and the given limit.
void ropeBox(RobustDesignPanel& p, double limit_deg) {
  p.setConfig(paperPreset());
  p.clearUncertainties();
  QVERIFY(p.addUncertainty(QStringLiteral("rope_length"), true, 5.0));
  p.setMaxResidual(limit_deg);
}

}  // namespace

class TestRobustDesignPanel : public QObject {
  Q_OBJECT

 private slots:
  // What `dualcrane design paper-simulation.json --uncertainty crane.rope_length=±5%
  // --max-residual 0.1` runs: the same spec through parse_uncertainty, the same options, on
  // the same config; the studio's sequence and every figure beside it are the same numbers.
  void designEqualsTheCoreOnTheSameBox() {
    RobustDesignPanel p;
    ropeBox(p, 0.1);
    QCOMPARE(p.specs(), QStringList{QStringLiteral("crane.rope_length=±5%")});
    QSignalSpy done(&p, &RobustDesignPanel::designFinished);
    QSignalSpy progress(&p, &RobustDesignPanel::progressChanged);
    p.design();
    QVERIFY(p.isRunning());  // returns at once: the design runs off the GUI thread
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, kDesignTimeoutMs);
    QVERIFY2(done.at(0).at(0).toBool(), qPrintable(done.at(0).at(1).toString()));
    QVERIFY(progress.count() >= 3);
    QCOMPARE(progress.last().at(0).toInt(), 100);

    const Config c = paperPreset();
    dualcrane::RobustDesignOptions opt;
    opt.box_field = "--uncertainty";
    opt.max_residual_field = "--max-residual";
    opt.max_residual_deg = 0.1;
    const auto cli = dualcrane::design_robust_shaper(
        c, {dualcrane::parse_uncertainty("crane.rope_length=±5%", c.crane, "--uncertainty")}, opt);
    const auto& mine = p.result();
    QCOMPARE(mine.box.size(), 1u);
    QCOMPARE(mine.box[0].lo, cli.box[0].lo);
    QCOMPARE(mine.box[0].hi, cli.box[0].hi);
    const auto& a = mine.result.shaper.impulses;
    const auto& b = cli.result.shaper.impulses;
    QCOMPARE(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      QVERIFY(std::abs(a[i].time - b[i].time) <= 1e-12);
      QVERIFY(std::abs(a[i].amplitude - b[i].amplitude) <= 1e-12);
    }
    QCOMPARE(mine.result.worst_residual_deg, cli.result.worst_residual_deg);
    QCOMPARE(mine.simulations, cli.simulations);
    QCOMPARE(mine.classical.size(), cli.classical.size());
    for (std::size_t i = 0; i < cli.classical.size(); ++i)
      QCOMPARE(mine.classical[i].worst_residual_deg, cli.classical[i].worst_residual_deg);
    // Shown: the impulses, and the designed row above one row per classical shaper.
    QCOMPARE(p.findChild<QTableWidget*>("designedImpulses")->rowCount(),
             static_cast<int>(a.size()));
    QCOMPARE(p.resultTable()->rowCount(), static_cast<int>(cli.classical.size()) + 1);
    QVERIFY(p.useButton()->isEnabled());
  }

  // Cancelled at once: reported, no result, and a late callback of the stopped job never
  // arrives; the window's case keeps its shaper.
  void cancelStopsAndLeavesTheCaseUnchanged() {
    dualcrane::testing::Studio s;
    QVERIFY(s.waitSettled());
    const Config before = s->editedConfig();
    RobustDesignPanel* p = s->robustnessPanel()->robustDesign();
    p->clearUncertainties();
    QVERIFY(p->addUncertainty(QStringLiteral("rope_length"), true, 5.0));
    QVERIFY(p->addUncertainty(QStringLiteral("trolley_spacing"), false, 0.3));
    QSignalSpy done(p, &RobustDesignPanel::designFinished);
    p->design();
    QVERIFY(p->isRunning());
    p->cancel();
    QCOMPARE(done.count(), 1);
    QVERIFY(!done.at(0).at(0).toBool());
    QVERIFY(!p->isRunning());
    QTest::qWait(1500);
    QCOMPARE(done.count(), 1);
    QVERIFY(!p->hasResult());
    QVERIFY(!p->useButton()->isEnabled());
    QCOMPARE(dualcrane::to_json_text(s->editedConfig()), dualcrane::to_json_text(before));
  }

  // Rope ± 60 % of 10 m reaches 4 m..16 m, inside the range; ± 2000 % reaches below 0: refused
  // at the row with the field, the value and the range, and nothing runs.
  void outOfRangeBoxIsRefusedWithFieldValueAndRange() {
    RobustDesignPanel p;
    p.setConfig(paperPreset());
    p.clearUncertainties();
    QVERIFY(p.addUncertainty(QStringLiteral("rope_length"), true, 2000.0));
    QString error;
    QVERIFY(p.box(&error).empty());
    QVERIFY2(error.contains(QStringLiteral("crane.rope_length = -190 m")), qPrintable(error));
    QVERIFY2(error.contains(QStringLiteral("allowed:")), qPrintable(error));
    QVERIFY(p.findChild<QLabel*>("boxIssue")->text().contains(QStringLiteral("rope_length")));
    QSignalSpy done(&p, &RobustDesignPanel::designFinished);
    p.design();
    QCOMPARE(done.count(), 1);
    QVERIFY(!done.at(0).at(0).toBool());
    QVERIFY(!p.isRunning());
    QVERIFY(p.statusText().contains(QStringLiteral("rope_length")));
    // Absolute widths are checked the same way: a spacing ± 100 m leaves its range.
    p.clearUncertainties();
    QVERIFY(p.addUncertainty(QStringLiteral("trolley_spacing"), false, 100.0));
    QVERIFY(p.box(&error).empty());
    QVERIFY2(error.contains(QStringLiteral("crane.trolley_spacing")), qPrintable(error));
    QVERIFY(!p.addUncertainty(QStringLiteral("no_such_key"), true, 5.0));
  }

  // The window takes the design as its case's custom shaper, through validate(Config).
  void useAsTheCasesShaperMakesItTheCustomShaper() {
    dualcrane::testing::Studio s;
    QVERIFY(s.waitSettled());
    QVERIFY(s->editedConfig().shaper.type != ShaperType::Custom);
    RobustDesignPanel* p = s->robustnessPanel()->robustDesign();
    p->clearUncertainties();
    QVERIFY(p->addUncertainty(QStringLiteral("rope_length"), true, 5.0));
    QSignalSpy done(p, &RobustDesignPanel::designFinished);
    p->design();
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, kDesignTimeoutMs);
    QVERIFY2(done.at(0).at(0).toBool(), qPrintable(done.at(0).at(1).toString()));
    QVERIFY(p->useButton()->isEnabled());
    QSignalSpy used(p, &RobustDesignPanel::useAsShaper);
    p->useButton()->click();
    QCOMPARE(used.count(), 1);
    const Config c = s->editedConfig();
    QVERIFY2(c.shaper.type == ShaperType::Custom, qPrintable(s->statusBar()->currentMessage()));
    const auto& imp = p->result().result.shaper.impulses;
    QCOMPARE(c.shaper.times.size(), imp.size());
    for (std::size_t i = 0; i < imp.size(); ++i) {
      QCOMPARE(c.shaper.times[i], imp[i].time);
      QCOMPARE(c.shaper.amplitudes[i], imp[i].amplitude);
    }
    QVERIFY(s->editedConfigValid());
    QVERIFY(s.waitSettled());
    QCOMPARE(s->lastValidConfig()->shaper.type, ShaperType::Custom);
  }
};

QTEST_MAIN(TestRobustDesignPanel)
#include "test_robust_design_panel.moc"
