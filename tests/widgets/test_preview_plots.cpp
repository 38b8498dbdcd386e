// SPDX-License-Identifier: GPL-3.0-or-later
// The plot adapters draw what the simulation says, in the units they claim: degrees from
// equilibrium, kN, the frequency ratio of the operating point.
#include <QTableWidget>
#include <QtTest>
#include <cmath>
#include <numbers>

#include "dualcrane/widgets/comparison_model.hpp"
#include "dualcrane/widgets/config_files.hpp"
#include "dualcrane/widgets/impulse_table.hpp"
#include "dualcrane/widgets/metrics_panel.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "dualcrane/widgets/preview_compute.hpp"
#include "dualcrane/widgets/sensitivity_plot.hpp"
#include "dualcrane/widgets/swing_plot.hpp"
#include "dualcrane/widgets/tension_plot.hpp"
#include "dualcrane/widgets/trolley_plot.hpp"

using namespace dualcrane;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

double value_at(QCPGraph* g, double t) {
  auto it = g->data()->findBegin(t, false);
  return it == g->data()->constEnd() ? std::nan("") : it->value;
}

double peak(QCPGraph* g) {
  double m = 0;
  for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it)
    m = std::max(m, std::abs(it->value));
  return m;
}

}  // namespace

class TestPreviewPlots : public QObject {
  Q_OBJECT

  std::shared_ptr<const PreviewResult> r_;

 private slots:
  void initTestCase() {
    r_ = std::make_shared<const PreviewResult>(
        compute_preview(load_config_file(QStringLiteral(":/presets/paper-simulation.json"))));
  }

  void trolleyPlotShowsReferenceAndShapedCommand() {
    TrolleyPlot p;
    p.showPreview(*r_);
    const auto n = static_cast<int>(r_->shaped.sim.samples.size());
    for (int row = 0; row < 3; ++row) {
      QCOMPARE(p.curve(row, 0)->data()->size(), n);
      QCOMPARE(p.curve(row, 1)->data()->size(), n);
    }
    // Both reach the paper's α = 10 m; the shaped one later, by about the shaper's duration.
    QVERIFY(std::abs(value_at(p.curve(0, 0), 39.0) - 10.0) < 1e-3);
    QVERIFY(std::abs(value_at(p.curve(0, 1), 39.0) - 10.0) < 1e-3);
    QVERIFY(value_at(p.curve(0, 1), 5.0) < value_at(p.curve(0, 0), 5.0));
    // The paper's x(t) = α(1 − e^(−βt²)) at t = 3 s, from first principles.
    const double x3 = 10.0 * (1 - std::exp(-0.08 * 9));
    QVERIFY(std::abs(value_at(p.curve(0, 0), 3.0) - x3) < 1e-6);
  }

  void swingPlotShowsDeviationsInDegrees() {
    SwingPlot p;
    p.showPreview(*r_);
    // Both runs start at rest in the equilibrium: zero deviation.
    for (int row = 0; row < 3; ++row) QVERIFY(std::abs(value_at(p.curve(row, 0), 0.0)) < 1e-9);
    // The largest plotted |θ1 − θ1d| is the reported θ1max, in degrees.
    QVERIFY(std::abs(peak(p.curve(0, 0)) - r_->unshaped.sim.metrics.theta1_max * kDeg) < 1e-9);
    QVERIFY(std::abs(peak(p.curve(0, 1)) - r_->shaped.sim.metrics.theta1_max * kDeg) < 1e-9);
    QVERIFY(std::abs(peak(p.curve(2, 0)) - r_->unshaped.sim.metrics.theta3_max * kDeg) < 1e-9);
    // The title carries the equilibrium: asin((D − 2a)/(2l)) = asin(0.2) = 11.54°.
    QVERIFY2(p.title().contains(QStringLiteral("11.54")), qPrintable(p.title()));
  }

  void tensionPlotShowsHookLoadsInKilonewtons() {
    TensionPlot p;
    p.showPreview(*r_);
    // At rest each rope carries m g / (2 cos θ1d): 1000 · 9.8 / (2 cos asin 0.2) N.
    const double static_kn = 1000 * 9.8 / (2 * std::cos(std::asin(0.2))) / 1000;
    QVERIFY(std::abs(value_at(p.curve(0, 2), 0.0) - static_kn) < 1e-6);
    QVERIFY(std::abs(value_at(p.curve(1, 2), 0.0) - static_kn) < 1e-6);
    QVERIFY(std::abs(value_at(p.curve(0, 1), 0.0) - static_kn) < 1e-6);
    double top = 0;
    for (int row = 0; row < 2; ++row) top = std::max(top, peak(p.curve(row, 1)));
    QVERIFY(std::abs(top - r_->shaped.sim.metrics.tension_max / 1000) < 1e-9);
  }

  void sensitivityMarksTheOperatingPoint() {
    SensitivityPlot p;
    p.showPreview(*r_);
    // Designed for the plant's exact period: the operating point is ω/ωd = 1, V ≈ 0.
    QVERIFY(std::abs(p.operatingRatio() - 1.0) < 1e-12);
    QVERIFY(p.operatingVibration() < 1e-6);
    QCOMPARE(p.operatingPoint()->data()->size(), 1);
    QVERIFY(p.chosenCurve()->data()->size() > 100);
    QVERIFY(std::abs(value_at(p.chosenCurve(), 0.0) - 100.0) < 1e-6);  // V(0) = 100 %

    // Designed with eq. 16 instead: the plant's true frequency sits off the design one.
    Config c = r_->config;
    c.shaper.period_model = PeriodModel::Formula16;
    const PreviewResult r16 = compute_preview(c);
    SensitivityPlot q;
    q.showPreview(r16);
    const double expected =
        r16.shaped.plant_periods.formula16_s / r16.shaped.plant_periods.linearized_s;
    QVERIFY(std::abs(q.operatingRatio() - expected) < 1e-12);
    QVERIFY(q.operatingRatio() > 1.01);
    QVERIFY(q.operatingVibration() > 1e-3);
    QVERIFY(std::abs(q.operatingVibration() -
                     residual_vibration(
                         r16.shaped.shaper,
                         2 * std::numbers::pi / r16.shaped.plant_periods.linearized_s, 0)) < 1e-12);
  }

  void comparisonTableIsThePapersTableOne() {
    ComparisonModel m;
    m.setPreview(r_);
    QCOMPARE(m.rowCount(), static_cast<int>(all_shaper_types().size()) + 1);
    QCOMPARE(m.columnCount(), static_cast<int>(ComparisonModel::kColumns));
    const int u = m.rowOf(ShaperType::Unshaped);
    QCOMPARE(m.data(m.index(u, ComparisonModel::kDelay), ComparisonModel::SortRole).toDouble(),
             0.0);
    QCOMPARE(m.data(m.index(u, ComparisonModel::kTheta1Max), ComparisonModel::SortRole).toDouble(),
             r_->unshaped.sim.metrics.theta1_max * kDeg);
    // Displayed with the table's three significant digits.
    QCOMPARE(m.data(m.index(u, ComparisonModel::kTheta1Max), Qt::DisplayRole).toString(),
             shown_number(r_->unshaped.sim.metrics.theta1_max * kDeg, 3));
    const int z = m.rowOf(ShaperType::ZVD);
    QCOMPARE(m.data(m.index(z, ComparisonModel::kLoadMax), ComparisonModel::SortRole).toDouble(),
             r_->shaped.sim.metrics.tension_max / 1000);
    const std::string csv = m.toCsv();
    QVERIFY(csv.rfind("shaper,ok,theta1_max_deg", 0) == 0);
    QCOMPARE(std::count(csv.begin(), csv.end(), '\n'), static_cast<long>(m.rowCount() + 1));
  }

  void impulseTableListsTheChosenShaper() {
    ImpulseTable t;
    t.showPreview(*r_);
    const auto& imp = r_->shaped.shaper.impulses;
    QCOMPARE(t.table()->rowCount(), static_cast<int>(imp.size()));
    // ZVD for period T: 0, T/2, T with 1/4, 1/2, 1/4 (Singhose's ZVD), as shown to six decimals.
    QCOMPARE(imp.size(), 3u);
    const double T = r_->shaped.design_period_s;
    QCOMPARE(t.table()->item(1, 0)->text(), QString::number(T / 2, 'f', 4));
    QCOMPARE(t.table()->item(1, 1)->text(), QStringLiteral("0.500000"));
    QCOMPARE(t.table()->item(2, 1)->text(), QStringLiteral("0.250000"));
    QVERIFY(r_->insensitivity > 0 && r_->insensitivity < 1);
    QVERIFY2(t.summaryText().contains(QString::number(r_->insensitivity, 'f', 3)),
             qPrintable(t.summaryText()));
  }

  void metricsPanelComparesShapedWithUnshaped() {
    MetricsPanel p;
    p.showPreview(*r_);
    QCOMPARE(p.unshapedText(MetricsPanel::kTheta1Max),
             shown_number(r_->unshaped.sim.metrics.theta1_max * kDeg, 3) + QStringLiteral("°"));
    QCOMPARE(p.shapedText(MetricsPanel::kLoadMin),
             shown_number(r_->shaped.sim.metrics.tension_min / 1000, 3) + QStringLiteral(" kN"));
    QVERIFY(!p.warningsText().contains(QStringLiteral("slack")));
  }
};

QTEST_MAIN(TestPreviewPlots)
#include "test_preview_plots.moc"
