// SPDX-License-Identifier: GPL-3.0-or-later
// The cranes' ratings where the engineer looks (issue 24): the Case panel's "Ratings" editors
// come from crane_rating_table(), the rated loads are optional, a refused value is said at its
// field and changes nothing, the case round-trips through save and open, the hook-load plot's
// limit follows an edit, and the comparison table's utilisation per crane is the lift plan's.
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QLabel>
#include <QSignalSpy>
#include <QtTest>
#include <cmath>

#include "dualcrane/config.hpp"
#include "dualcrane/lift_plan.hpp"
#include "dualcrane/widgets/comparison_model.hpp"
#include "dualcrane/widgets/comparison_table.hpp"
#include "dualcrane/widgets/metrics_panel.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "dualcrane/widgets/parameter_panel.hpp"
#include "dualcrane/widgets/preview_compute.hpp"
#include "dualcrane/widgets/rating_group.hpp"
#include "dualcrane/widgets/tension_plot.hpp"
#include "test_mainwindow_support.hpp"

using namespace dualcrane;
using dualcrane::testing::Studio;

namespace {

Config paper_case() {
  return load_config(std::string(DUALCRANE_PRESETS_DIR) + "/paper-simulation.json");
}

Config rated_paper_case() {
  Config c = paper_case();
  c.crane.rating.rated_loads = std::array<double, 2>{6876.0, 6876.0};
  return c;
}

QString rating_key(const ParamInfo& info) {
  return QStringLiteral("crane.") + QString::fromStdString(info.key);
}

}  // namespace

class TestRatings : public QObject {
  Q_OBJECT

 private slots:
  void editorsComeFromTheRatingTable() {
    ParameterPanel p(QStringLiteral("crane."));
    QVERIFY(p.ratingGroup());
    for (const ParamInfo& info : crane_rating_table()) {
      FieldEditor* e = p.editor(rating_key(info));
      QVERIFY2(e, info.key.c_str());
      QCOMPARE(e->spec().decimals, info.decimals);
      QCOMPARE(e->spec().min, info.min);
      QCOMPARE(e->spec().max, info.max);
      QCOMPARE(e->spec().min_exclusive, info.min_exclusive);
      QCOMPARE(e->labelText(), QString::fromStdString(info.label));
      QCOMPARE(e->spinBox()->suffix().trimmed(), QString::fromStdString(info.unit));
      // The allowed range, from the table the core validates with, is in the tooltip.
      QVERIFY2(e->spinBox()->toolTip().contains(range_text(e->spec()).toHtmlEscaped()),
               qPrintable(e->spinBox()->toolTip()));
      QCOMPARE(e->value(),
               info.key == "tandem_derating" ? CraneRating{}.tandem_derating : info.default_value);
    }
    // A design carries no load: no ratings under it.
    ParameterPanel d(QStringLiteral("design."));
    QVERIFY(!d.ratingGroup());
    QVERIFY(!d.editor(QStringLiteral("design.rated_loads.0")));
  }

  // Unchecked, the cranes are not rated and their loads wait, greyed, for checking it again.
  void theRatedLoadsAreOptional() {
    ParameterPanel p(QStringLiteral("crane."));
    RatingGroup* g = p.ratingGroup();
    FieldEditor* r1 = p.editor(QStringLiteral("crane.rated_loads.0"));
    QVERIFY(!g->ratedBox()->isChecked());
    QVERIFY(!p.params().rating.rated_loads);
    QVERIFY(!r1->isEnabled());
    QSignalSpy edited(&p, &ParameterPanel::edited);
    g->ratedBox()->setChecked(true);
    QCOMPARE(edited.count(), 1);
    QVERIFY(r1->isEnabled());
    const double table_default = find_rating_info("rated_loads.0")->default_value;
    QCOMPARE(p.params().rating.rated_loads.value()[0], table_default);
    r1->spinBox()->setValue(6876.0);
    p.editor(QStringLiteral("crane.tandem_derating"))->spinBox()->setValue(0.75);
    QCOMPARE(p.params().rating.rated_loads.value()[0], 6876.0);
    QCOMPARE(p.params().rating.rated_loads.value()[1], table_default);
    QCOMPARE(p.params().rating.tandem_derating, 0.75);
    g->ratedBox()->setChecked(false);
    QVERIFY(!p.params().rating.rated_loads);
    QCOMPARE(p.params().rating.tandem_derating, 0.75);
    g->ratedBox()->setChecked(true);
    QCOMPARE(p.params().rating.rated_loads.value()[0], 6876.0);
    // Loading is not an edit, and shows what the file has.
    const int before = static_cast<int>(edited.count());
    CraneParams c;
    c.rating.rated_loads = std::array<double, 2>{1000.0, 2000.5};
    p.setParams(c);
    QCOMPARE(edited.count(), before);
    QCOMPARE(p.editor(QStringLiteral("crane.rated_loads.1"))->value(), 2000.5);
    QVERIFY(p.params().rating == c.rating);
  }

  // Open, edit, save, reopen: the ratings as typed; an unrated case saves no rated_loads.
  void aRatingRoundTripsThroughSaveAndOpen() {
    Studio s(false);
    s->setConfig(paper_case());
    s->cranePanel()->ratingGroup()->ratedBox()->setChecked(true);
    s.type(QStringLiteral("crane.rated_loads.0"), 6876.0);
    s.type(QStringLiteral("crane.rated_loads.1"), 7000.0);
    s.type(QStringLiteral("crane.tandem_derating"), 0.75);
    QVERIFY(s->editedConfigValid());
    const QString path = s.dir.filePath(QStringLiteral("rated.json"));
    QString error;
    QVERIFY2(s->saveConfig(path, &error), qPrintable(error));
    const Config saved = load_config(path.toStdString());
    QCOMPARE(saved.crane.rating.rated_loads.value()[0], 6876.0);
    QCOMPARE(saved.crane.rating.rated_loads.value()[1], 7000.0);
    QCOMPARE(saved.crane.rating.tandem_derating, 0.75);
    Studio other(false);
    QVERIFY2(other->openConfig(path, &error), qPrintable(error));
    QVERIFY(other->cranePanel()->ratingGroup()->ratedBox()->isChecked());
    QVERIFY(other->editedConfig().crane.rating == saved.crane.rating);
    QCOMPARE(other->fieldEditor(QStringLiteral("crane.rated_loads.1"))->value(), 7000.0);
    // Unrated again: the file has no rated_loads.
    other->cranePanel()->ratingGroup()->ratedBox()->setChecked(false);
    const QString unrated = s.dir.filePath(QStringLiteral("unrated.json"));
    QVERIFY2(other->saveConfig(unrated, &error), qPrintable(error));
    QVERIFY(!load_config(unrated.toStdString()).crane.rating.rated_loads);
  }

  // Out of range: said at the field with its value and range, and the case previewed stays.
  void aRefusedRatingChangesNothing() {
    Studio s(false);
    s->setConfig(rated_paper_case());
    QVERIFY(s.waitSettled());
    const CraneParams kept = s->lastValidConfig().value().crane;
    for (const auto& [key, bad] :
         {std::pair{"crane.tandem_derating", 1.5}, std::pair{"crane.rated_loads.1", -10.0}}) {
      const std::uint64_t shown = s->shownPreview()->generation;
      FieldEditor* e = s.type(QString::fromLatin1(key), bad);
      QVERIFY(!s->editedConfigValid());
      QVERIFY2(e->hasIssue(), key);
      QVERIFY2(e->issue().contains(QString::number(bad)), qPrintable(e->issue()));
      QVERIFY2(e->issue().contains(e->labelText()), qPrintable(e->issue()));
      QCOMPARE(QString::fromStdString(s->issues().front().field), QString::fromLatin1(key));
      QVERIFY(s->lastValidConfig().value().crane == kept);
      QVERIFY(s.waitSettled());
      QCOMPARE(s->shownPreview()->generation, shown);
      QVERIFY(s->shownPreview()->config.crane == kept);
      // Put back, the field is clear again.
      s.type(QString::fromLatin1(key), key == std::string("crane.tandem_derating") ? 0.8 : 6876.0);
      QVERIFY(s->editedConfigValid());
      QVERIFY(!e->hasIssue());
      QVERIFY(s.waitSettled());
      QVERIFY(s->shownPreview()->config.crane == kept);
    }
  }

  // The hook-load plot's limit line is the edited rating x derating.
  void theHookLoadLimitFollowsAnEdit() {
    Studio s(false);
    s->setConfig(rated_paper_case());
    QVERIFY(s.waitSettled());
    QVERIFY(std::abs(s->tensionPlot()->curve(1, 3)->data()->begin()->value - 6.876 * 0.8) < 1e-9);
    s.type(QStringLiteral("crane.rated_loads.1"), 9000.0);
    QVERIFY(s.waitSettled());
    QVERIFY(std::abs(s->tensionPlot()->curve(1, 3)->data()->begin()->value - 9.0 * 0.8) < 1e-9);
    QVERIFY(std::abs(s->tensionPlot()->curve(0, 3)->data()->begin()->value - 6.876 * 0.8) < 1e-9);
    s->cranePanel()->ratingGroup()->ratedBox()->setChecked(false);
    QVERIFY(s.waitSettled());
    QCOMPARE(s->tensionPlot()->curve(1, 3)->data()->size(), 0);
  }

  // Each shaper's utilisation is the lift plan's for that shaper (its own simulation with
  // samples), the chosen ZVD and a shaper the table runs metrics-only alike.
  void utilisationIsTheLiftPlans() {
    const Config c = rated_paper_case();
    auto r = std::make_shared<PreviewResult>(compute_preview(c));
    ComparisonModel m;
    m.setPreview(r);
    for (ShaperType t : {ShaperType::ZVD, ShaperType::ZV, ShaperType::Unshaped}) {
      Config planned = c;
      planned.shaper.type = t;
      const LiftPlan plan = plan_lift(planned);
      const int row = m.rowOf(t);
      QVERIFY(row >= 0);
      for (int i = 0; i < 2; ++i) {
        const QModelIndex at = m.index(row, ComparisonModel::kUse1 + i);
        const double u = plan.cranes[static_cast<std::size_t>(i)].utilisation;
        const double shown = m.data(at, ComparisonModel::SortRole).toDouble();
        QVERIFY2(std::abs(shown - 100 * u) < 1e-6, qPrintable(QString::number(shown)));
        QCOMPARE(m.data(at, Qt::DisplayRole).toString(), QString::number(100 * u, 'f', 1));
        const QVariant colour = m.data(at, Qt::ForegroundRole);
        QCOMPARE(colour.isValid(), u > 1);
      }
    }
    // The paper's ZVD move overloads both cranes at 0.8 of 6876 N (docs/cli.md).
    const int zvd = m.rowOf(ShaperType::ZVD);
    QVERIFY(m.data(m.index(zvd, ComparisonModel::kUse1), ComparisonModel::SortRole).toDouble() >
            100);
    QVERIFY(!m.headerData(ComparisonModel::kUse2, Qt::Horizontal, Qt::ToolTipRole)
                 .toString()
                 .isEmpty());
    const std::string csv = m.toCsv();
    QVERIFY(csv.find("utilisation_1,utilisation_2") != std::string::npos);
  }

  // Rated, the table shows U1 and U2 (scrolled to on a small screen, where the case's editors
  // keep their width) and the shaper names stay whole; unrated, the columns are hidden.
  void theUtilisationColumnsComeWithTheRating() {
    for (const QSize size : {QSize(1280, 720), QSize(1680, 1050)}) {
      Studio s;
      s->resize(size);
      s->setConfig(rated_paper_case());
      QVERIFY(s.waitSettled());
      QApplication::processEvents();
      ComparisonTable* t = s->comparisonTable();
      QHeaderView* h = t->horizontalHeader();
      QVERIFY(t->utilisationShown());
      QVERIFY(!h->isSectionHidden(ComparisonModel::kUse1));
      QVERIFY(!h->isSectionHidden(ComparisonModel::kUse2));
      QFont bold = t->font();
      bold.setBold(true);
      const int shaper = h->sectionSize(ComparisonModel::kShaper);
      for (int row = 0; row < t->model()->rowCount(); ++row) {
        const QString name = t->model()->index(row, ComparisonModel::kShaper).data().toString();
        QVERIFY2(QFontMetrics(bold).horizontalAdvance(name) < shaper, qPrintable(name));
      }
      // Every column reachable: on screen, or by scrolling the table sideways.
      const int viewport = t->viewport()->width();
      if (size.width() >= 1680) QVERIFY(h->length() <= viewport);
      t->scrollTo(t->model()->index(0, ComparisonModel::kUse2));
      QApplication::processEvents();
      const int x = h->sectionViewportPosition(ComparisonModel::kUse2);
      QVERIFY2(x >= 0 && x + h->sectionSize(ComparisonModel::kUse2) <= viewport,
               qPrintable(QStringLiteral("U2 at %1 of %2").arg(x).arg(viewport)));
      s->cranePanel()->ratingGroup()->ratedBox()->setChecked(false);
      QVERIFY(s.waitSettled());
      QVERIFY(!t->utilisationShown());
      QVERIFY(h->isSectionHidden(ComparisonModel::kUse1));
    }
  }

  // Where the operator looks first: the results' summary has each crane's utilisation for the
  // chosen shaper and the unshaped move, the lift plan's figures, over 100 % in red; unrated,
  // no such rows.
  void theSummaryShowsEachCranesUtilisation() {
    Studio s(false);
    s->setConfig(rated_paper_case());
    QVERIFY(s.waitSettled());
    MetricsPanel* p = s->metricsPanel();
    const LiftPlan plan = plan_lift(rated_paper_case());
    Config unshaped = rated_paper_case();
    unshaped.shaper.type = ShaperType::Unshaped;
    const LiftPlan raw = plan_lift(unshaped);
    for (int i = 0; i < 2; ++i) {
      const auto m = static_cast<MetricsPanel::Metric>(MetricsPanel::kUtil1 + i);
      const auto k = static_cast<std::size_t>(i);
      QCOMPARE(p->shapedText(m), shown_number(100 * plan.cranes[k].utilisation, 3) + " %");
      QCOMPARE(p->unshapedText(m), shown_number(100 * raw.cranes[k].utilisation, 3) + " %");
      QVERIFY(plan.cranes[k].utilisation > 1);  // the paper's ZVD move at 0.8 of 6876 N
    }
    const auto utilRowShown = [p] {
      for (QLabel* l : p->findChildren<QLabel*>())
        if (l->text().startsWith(QStringLiteral("Utilisation"))) return !l->isHidden();
      return false;
    };
    QVERIFY(utilRowShown());
    s->setConfig(paper_case());
    QVERIFY(s.waitSettled());
    QVERIFY(!utilRowShown());
  }

  void unratedCranesHaveABlankUtilisation() {
    auto r = std::make_shared<PreviewResult>(compute_preview(paper_case()));
    ComparisonModel m;
    m.setPreview(r);
    for (int row = 0; row < m.rowCount(); ++row) {
      for (int col : {ComparisonModel::kUse1, ComparisonModel::kUse2}) {
        QCOMPARE(m.data(m.index(row, col), Qt::DisplayRole).toString(), QString());
        QVERIFY(!m.data(m.index(row, col), Qt::ForegroundRole).isValid());
      }
    }
  }
};

QTEST_MAIN(TestRatings)
#include "test_ratings.moc"
