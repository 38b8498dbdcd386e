// SPDX-License-Identifier: GPL-3.0-or-later
// The Move box's result of the last motion (issue 24): the hold its field sets goes into the
// plan, and after a move on the built-in simulated drives the measured peak and residual swing
// and both hook loads stand beside the model's prediction. At 1280×720; with DUALCRANE_SHOT_DIR
// set the Drives tab after the move is written there, in English and in Chinese. The run then
// stands first in the Runs tab, and replays against the model.
#include <qcustomplot.h>

#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QScrollArea>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QtTest>
#include <cmath>

#include "dualcrane/widgets/move_panel.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "dualcrane/widgets/run_history_panel.hpp"
#include "dualcrane/widgets/run_result_text.hpp"
#include "panel_screen.hpp"
#include "test_mainwindow_support.hpp"

using namespace dualcrane;
using drivers::ControllerState;
using drivers::RunSummary;

namespace {

RunResult knownResult(double peak, std::optional<double> residual) {
  RunResult r;
  r.peak_swing_deg = peak;
  r.residual_swing_deg = residual;
  r.hold_s = 12;
  r.hook_peak_n = {std::optional<double>(35210), std::optional<double>(36420)};
  r.hook_limit_n = {std::optional<double>(55008), std::nullopt};
  return r;
}

bool shotsWanted() {
  return !qEnvironmentVariableIsEmpty("DUALCRANE_SHOT_DIR");
}

}  // namespace

class TestMoveResult : public QObject {
  Q_OBJECT

 private slots:
  // Predicted and measured side by side, each crane's limit beside its loads, and what the
  // operator is to do when the hold was too short for a residual.
  void theTableHasPredictedBesideMeasured() {
    const QString html = run_result_html(QStringLiteral("Case move"), knownResult(1.93, 0.0061),
                                         knownResult(1.95, 0.0064));
    for (const QString& part :
         {QStringLiteral("predicted"), QStringLiteral("measured"), QStringLiteral("1.93°"),
          QStringLiteral("1.95°"), QStringLiteral("0.00610°"), QStringLiteral("0.00640°"),
          QStringLiteral("35.21 kN"), QStringLiteral("36.42 kN"),
          QStringLiteral("Hook 1 ≤ 55.01 kN"), QStringLiteral("Residual over 12.0 s")}) {
      QVERIFY2(html.contains(part), qPrintable(part + QStringLiteral(" missing: ") + html));
    }
    const QString jog =
        run_result_html(QStringLiteral("Jog"), std::nullopt, knownResult(0.8, std::nullopt));
    QVERIFY2(jog.contains(QStringLiteral("Residual (no hold)")), qPrintable(jog));
    QVERIFY2(jog.contains(QStringLiteral("—")), qPrintable(jog));  // no prediction for a jog
    QVERIFY(run_result_html(QStringLiteral("Jog"), std::nullopt, std::nullopt).isEmpty());
  }

  void aMoveShowsItsMeasuredResultBesideThePrediction_data() {
    QTest::addColumn<QString>("language");
    QTest::newRow("en") << QStringLiteral("en");
    if (shotsWanted()) QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
  }
  void aMoveShowsItsMeasuredResultBesideThePrediction() {
    QFETCH(QString, language);
    testing::Studio s(false);
    MainWindow& w = *s.window;
    QVERIFY(w.setLanguage(language));
    w.resize(1280, 720);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(
        QTest::qWaitFor([&] { return w.shownPreview() != nullptr; }, testing::kPreviewTimeoutMs));
    // A short trapezoid (ZVD-shaped, the case's default), held 3 s: over half a swing period.
    MovePanel* m = w.movePanel();
    m->profileCombo()->setCurrentIndex(
        m->profileCombo()->findData(static_cast<int>(MoveProfile::Trapezoid)));
    for (const auto& [key, v] :
         {std::pair{"move.distance", 0.5}, std::pair{"move.max_velocity", 0.5},
          std::pair{"move.max_acceleration", 0.5}}) {
      w.fieldEditor(QString::fromLatin1(key))->spinBox()->setValue(v);
    }
    DriveConsole* dc = w.driveConsole();
    auto* hold = dc->findChild<QDoubleSpinBox*>(QStringLiteral("holdField"));
    QVERIFY(hold);
    hold->setValue(3.0);
    const auto* pc = w.previewController();
    QVERIFY(QTest::qWaitFor(
        [&] { return w.shownPreview()->generation == pc->requestedGeneration() && pc->isIdle(); },
        testing::kPreviewTimeoutMs));
    w.tabs()->setCurrentIndex(testing::kDrivesTab);
    QVERIFY(testing::connectAndArm(*dc));
    QVERIFY(QTest::qWaitFor([&] { return dc->canStart(); }, testing::kDrivesTimeoutMs));
    const auto plan = dc->currentPlan();
    QVERIFY(plan);
    QCOMPARE(plan->hold_s, 3.0);
    QSignalSpy done(dc->adapter(), &DriveAdapter::moveFinished);
    dc->startMove();
    QVERIFY(done.wait(3 * testing::kDrivesTimeoutMs));
    const auto run = done.takeFirst().at(0).value<RunSummary>();
    QVERIFY2(run.completed, run.stop_message.c_str());
    QVERIFY(run.measured && run.measured->residual_swing_deg && run.measured->peak_swing_deg);
    auto* label = dc->findChild<QLabel*>(QStringLiteral("moveResultLabel"));
    QVERIFY(label);
    const QString text = label->text();
    // Both columns filled: the measured figures as the run reported them, a prediction beside
    // each (the built-in rig has a swing sensor and a hook-load register on each trolley).
    QVERIFY2(text.contains(shown_number(*run.measured->peak_swing_deg) + QStringLiteral("°")),
             qPrintable(text));
    QVERIFY2(text.contains(shown_number(*run.measured->residual_swing_deg) + QStringLiteral("°")),
             qPrintable(text));
    QVERIFY2(!text.contains(QStringLiteral("—")), qPrintable(text));
    QVERIFY(run.measured->hold_s >= 2.5);
    shoot(w, label, QStringLiteral("move-result-%1").arg(language));
    if (QTest::currentTestFailed()) return;

    // The Runs tab lists it, newest first, and replays it against the model: on the built-in
    // rig (the model itself behind the drives) the measured θ1 follows the replayed one.
    auto* views = dc->findChild<QTabWidget*>(QStringLiteral("driveViews"));
    QVERIFY(views);
    RunHistoryPanel* history = dc->runHistory();
    views->setCurrentWidget(dc->findChild<QWidget*>(QStringLiteral("runHistoryScroll")));
    QTableWidget* table = history->table();
    QVERIFY(table->rowCount() >= 1);
    QCOMPARE(table->item(0, 2)->text(), QStringLiteral("zvd"));
    QCOMPARE(table->item(0, 1)->text(),
             shown_number(*run.measured->residual_swing_deg) + QStringLiteral("°"));
    history->open(0);
    QVERIFY(QTest::qWaitFor([&] { return !history->busy(); }, testing::kDrivesTimeoutMs));
    QApplication::processEvents();
    QVERIFY2(history->plot()->graph(0)->dataCount() > 100, qPrintable(history->statusText()));
    QVERIFY(history->plot()->graph(1)->dataCount() > 100);
    double worst = 0;
    auto model = history->plot()->graph(0)->data();
    auto measured = history->plot()->graph(1)->data();
    for (int k = 0; k < model->size(); ++k)
      worst = std::max(worst, std::abs(model->at(k)->value - measured->at(k)->value));
    QVERIFY2(worst < 0.05 * *run.measured->peak_swing_deg + 0.01,
             qPrintable(history->statusText()));
    // The record's residuals beside the replay.
    QVERIFY2(history->statusText().contains(shown_number(*run.measured->residual_swing_deg)),
             qPrintable(history->statusText()));
    shoot(w, history, QStringLiteral("run-history-%1").arg(language));
  }

 private:
  void shoot(MainWindow& w, QWidget* show, const QString& name) {
    if (!shotsWanted()) return;
    for (QWidget* p = show->parentWidget(); p; p = p->parentWidget()) {
      if (auto* scroll = qobject_cast<QScrollArea*>(p)) scroll->ensureWidgetVisible(show, 0, 0);
    }
    QApplication::processEvents();
    const QString dir = QString::fromLocal8Bit(qgetenv("DUALCRANE_SHOT_DIR"));
    QDir().mkpath(dir);
    w.grab().save(QStringLiteral("%1/%2.png").arg(dir, name));
  }
};

int main(int argc, char** argv) {
  return dualcrane::testing::runOnPanelScreen<TestMoveResult>(QSize(1280, 720), argc, argv);
}

#include "test_move_result.moc"
