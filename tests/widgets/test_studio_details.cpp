// SPDX-License-Identifier: GPL-3.0-or-later
// The small things of issue 12's walkthrough, on the operator panel's 1280×720 screen: the
// robustness plot and the animation's time slider get their room, menus have one mnemonic per
// letter and show a shortcut once, the block helper names itself and its J fits its field,
// figures read at significant digits and only the strictly best is marked, the other shapers'
// curves are named, the live plot's legend stays off the traces, the shipped drives files are
// offered, and the title and a first start say what is loaded and what to do.
#include <qcustomplot.h>

#include <QAbstractButton>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QFile>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QScreen>
#include <QSlider>
#include <QStatusBar>
#include <QStyle>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <QtTest>
#include <memory>
#include <set>

#include "dualcrane/widgets/animation_view.hpp"
#include "dualcrane/widgets/comparison_model.hpp"
#include "dualcrane/widgets/comparison_table.hpp"
#include "dualcrane/widgets/config_files.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"
#include "dualcrane/widgets/drive_console.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/inertia_dialog.hpp"
#include "dualcrane/widgets/main_window.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "dualcrane/widgets/parameter_panel.hpp"
#include "dualcrane/widgets/preview_controller.hpp"
#include "dualcrane/widgets/robustness_panel.hpp"
#include "dualcrane/widgets/sensitivity_plot.hpp"
#include "dualcrane/widgets/soft_modal.hpp"
#include "panel_screen.hpp"

using namespace dualcrane;

namespace {

constexpr int kScreenW = 1280, kScreenH = 720;
constexpr int kTimeoutMs = 30000;

enum { kSensitivityTab = 3, kAnimationTab = 4, kRobustnessTab = 5, kDrivesTab = 6 };

// `w`'s rectangle in `top`'s coordinates.
QRect rectIn(const QWidget* w, const QWidget* top) {
  return {w->mapTo(top, QPoint(0, 0)), w->size()};
}

// The Alt+letter of a menu text ("Save &as…" → 'a'), 0 without one.
QChar mnemonic(const QString& text) {
  for (int i = 0; i + 1 < text.size(); ++i) {
    if (text[i] != QLatin1Char('&')) continue;
    if (text[i + 1] == QLatin1Char('&')) {
      ++i;
      continue;
    }
    return text[i + 1].toLower();
  }
  return {};
}

// Every menu under `menu`'s actions, depth first.
void collectMenus(const QList<QAction*>& actions, QList<QMenu*>& out) {
  for (QAction* a : actions) {
    if (QMenu* m = a->menu()) {
      out << m;
      collectMenus(m->actions(), out);
    }
  }
}

}  // namespace

class TestStudioDetails : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;

  MainWindow& w() { return *window_; }
  void showTab(int tab) {
    w().tabs()->setCurrentIndex(tab);
    QApplication::processEvents();
    QApplication::processEvents();
  }
  bool settled() const {
    const auto* c = window_->previewController();
    return window_->shownPreview() &&
           window_->shownPreview()->generation == c->requestedGeneration() && c->isIdle();
  }
  [[nodiscard]] bool waitSettled() const {
    return QTest::qWaitFor([this] { return settled(); }, kTimeoutMs);
  }
  // As a user types it: through the spin box, so everything downstream of an edit runs.
  void type(const QString& key, double value) {
    FieldEditor* e = w().fieldEditor(key);
    QVERIFY2(e, qPrintable(key));
    e->spinBox()->setFocus();
    e->spinBox()->setValue(value * e->spec().display_scale);
  }

 private slots:
  void init() {
    QCOMPARE(QGuiApplication::primaryScreen()->geometry().size(), QSize(kScreenW, kScreenH));
    MainWindowOptions o;
    o.settings_path = dir_.filePath(QStringLiteral("details.ini"));
    QFile::remove(o.settings_path);  // a first start every time
    o.restore_session = false;
    o.persist = false;
    o.translation_paths << QStringLiteral(DUALCRANE_I18N_DIR);
    window_ = std::make_unique<MainWindow>(o);
    w().driveConsole()->adapter()->setRunLogDirectory(dir_.filePath(QStringLiteral("runs")));
    // The size the studio chooses on this screen by itself.
    w().show();
    QVERIFY(QTest::qWaitForWindowExposed(&w()));
    QVERIFY(waitSettled());
    QVERIFY(w().screen()->availableGeometry().contains(w().frameGeometry()));
  }
  void cleanup() {
    if (window_) w().setWindowModified(false);
    window_.reset();
  }

  void theRobustnessPlotIsOnScreenAndTallEnough() {
    showTab(kRobustnessTab);
    QCustomPlot* plot = w().robustnessPanel()->sweepPlot();
    QVERIFY(plot->isVisible());
    const QRect r = rectIn(plot, &w());
    QVERIFY2(w().rect().contains(r), qPrintable(QStringLiteral("plot at %1,%2 %3×%4 in %5×%6")
                                                    .arg(r.x())
                                                    .arg(r.y())
                                                    .arg(r.width())
                                                    .arg(r.height())
                                                    .arg(w().width())
                                                    .arg(w().height())));
    // Not hidden behind the scroll area's edge either.
    QCOMPARE(plot->visibleRegion().boundingRect(), plot->rect());
    QVERIFY2(r.height() >= 250, qPrintable(QString::number(r.height())));
    QVERIFY2(r.width() >= 250, qPrintable(QString::number(r.width())));
    // Its form is still reachable below it: the Run button is on screen too.
    auto* run = w().robustnessPanel()->findChild<QPushButton*>(QStringLiteral("runButton"));
    QVERIFY(w().rect().contains(rectIn(run, &w())));
    QCOMPARE(run->visibleRegion().boundingRect(), run->rect());
  }

  // Every column of the comparison table on screen, its header whole and every shaper's name
  // whole, in both languages, without scrolling the table sideways.
  void everyComparisonColumnIsOnScreen_data() { dualcrane::testing::addLanguageRows(); }
  void everyComparisonColumnIsOnScreen() {
    QFETCH(QString, language);
    QVERIFY(w().setLanguage(language));
    showTab(0);
    ComparisonTable* table = w().comparisonTable();
    QVERIFY(table->isVisible());
    QCOMPARE(table->visibleRegion().boundingRect(), table->rect());
    QVERIFY(w().rect().contains(rectIn(table, &w())));
    QHeaderView* h = table->horizontalHeader();
    const int viewport = table->viewport()->width();
    QVERIFY2(
        h->length() <= viewport,
        qPrintable(QStringLiteral("columns %1 px, viewport %2 px").arg(h->length()).arg(viewport)));
    const QAbstractItemModel* m = table->model();
    const int headerMargin = 2 * table->style()->pixelMetric(QStyle::PM_HeaderMargin, nullptr, h);
    const int cellMargin =
        2 * (table->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, table) + 1);
    QFont bold = table->font();
    bold.setBold(true);  // the current shaper's row
    const QFontMetrics fm(bold);
    for (int c = 0; c < m->columnCount(); ++c) {
      // The utilisations are hidden for unrated cranes (test_ratings).
      if (h->isSectionHidden(c)) continue;
      const QString header = m->headerData(c, Qt::Horizontal, Qt::DisplayRole).toString();
      const int x = h->sectionViewportPosition(c);
      const int width = h->sectionSize(c);
      QVERIFY2(x >= 0 && x + width <= viewport, qPrintable(QStringLiteral("%1 at %2..%3 of %4")
                                                               .arg(header)
                                                               .arg(x)
                                                               .arg(x + width)
                                                               .arg(viewport)));
      // The sort arrow takes room beside the text of the sorted column.
      const int arrow = c == h->sortIndicatorSection()
                            ? table->style()->pixelMetric(QStyle::PM_HeaderMarkSize, nullptr, h)
                            : 0;
      for (const QString& line : header.split(QLatin1Char('\n'))) {
        QVERIFY2(fm.horizontalAdvance(line) + headerMargin + arrow <= width,
                 qPrintable(QStringLiteral("header “%1” needs %2 px, has %3")
                                .arg(line)
                                .arg(fm.horizontalAdvance(line) + headerMargin + arrow)
                                .arg(width)));
      }
      // Shortened headers say the whole name in their tooltip.
      QVERIFY(!m->headerData(c, Qt::Horizontal, Qt::ToolTipRole).toString().isEmpty());
      for (int r = 0; r < m->rowCount(); ++r) {
        const QString text = m->index(r, c).data(Qt::DisplayRole).toString();
        QVERIFY2(fm.horizontalAdvance(text) + cellMargin <= width,
                 qPrintable(QStringLiteral("“%1” needs %2 px, has %3")
                                .arg(text)
                                .arg(fm.horizontalAdvance(text) + cellMargin)
                                .arg(width)));
      }
    }
  }

  void theAnimationTimeSliderHasRoom() {
    showTab(kAnimationTab);
    auto* slider = w().animationView()->findChild<QSlider*>(QStringLiteral("timeSlider"));
    QVERIFY(slider && slider->isVisible());
    QVERIFY2(slider->width() >= 200, qPrintable(QString::number(slider->width())));
    QVERIFY(w().rect().contains(rectIn(slider, &w())));
  }

  void everyMenuHasOneMnemonicPerLetterAndShowsAShortcutOnce_data() {
    dualcrane::testing::addLanguageRows();
  }
  void everyMenuHasOneMnemonicPerLetterAndShowsAShortcutOnce() {
    QFETCH(QString, language);
    QVERIFY(w().setLanguage(language));
    QList<QMenu*> menus;
    collectMenus(w().menuBar()->actions(), menus);
    menus << w().driveConsole()->loadMenu();
    QVERIFY(menus.size() >= 8);  // File, presets, recent, export, View, language, Drives, Help
    // The menu bar and every menu; the tabs share Alt with the menu bar.
    QList<QPair<QString, QList<QAction*>>> groups;
    groups.append({QStringLiteral("menu bar"), w().menuBar()->actions()});
    for (QMenu* m : menus)
      groups.append({m->title().isEmpty() ? m->objectName() : m->title(), m->actions()});
    QSet<QChar> bar;
    for (QAction* a : w().menuBar()->actions()) bar.insert(mnemonic(a->text()));
    for (int i = 0; i < w().tabs()->count(); ++i) {
      const QChar c = mnemonic(w().tabs()->tabText(i));
      QVERIFY2(c.isNull() || !bar.contains(c),
               qPrintable(w().tabs()->tabText(i) + QStringLiteral(" clashes with the menu bar")));
    }
    for (const auto& [name, actions] : groups) {
      std::map<QChar, QString> seen;
      for (QAction* a : actions) {
        if (a->isSeparator() || !a->isVisible()) continue;
        const QChar c = mnemonic(a->text());
        if (!c.isNull()) {
          const auto [it, fresh] = seen.emplace(c, a->text());
          QVERIFY2(fresh, qPrintable(QStringLiteral("%1: “%2” and “%3” share Alt+%4")
                                         .arg(name, it->second, a->text(), c)));
        }
        // The menu draws the first shortcut beside the text: the text must not say it again.
        if (!a->shortcut().isEmpty()) {
          const QString key = a->shortcut().toString(QKeySequence::NativeText);
          QVERIFY2(
              !a->text().contains(key),
              qPrintable(
                  QStringLiteral("%1: “%2” repeats its shortcut %3").arg(name, a->text(), key)));
        }
      }
    }
  }

  void theBlockHelperNamesItselfAndItsJFitsTheField() {
    type(QStringLiteral("crane.payload_mass"), 2000.0);
    QVERIFY(waitSettled());
    auto* button = w().cranePanel()->findChild<QToolButton*>(QStringLiteral("inertiaBlockButton"));
    QVERIFY(button);
    QCOMPARE(button->text(), QStringLiteral("Block…"));
    QVERIFY(!button->toolTip().isEmpty());
    // A 2 m × 0 m block of 2000 kg: J = 2000 · 4 / 12 = 666.67 kg·m², a repeating decimal.
    bool accepted = false;
    QTimer::singleShot(0, this, [&] {
      // It runs without Qt's modality (the E-STOP stays clickable): found by the registry.
      for (QDialog* d : open_dialogs()) {
        auto* dlg = qobject_cast<InertiaDialog*>(d);
        if (!dlg) continue;
        const auto spins = dlg->findChildren<QDoubleSpinBox*>();
        if (spins.size() < 2) return;
        spins[0]->setValue(2.0);
        spins[1]->setValue(0.0);
        accepted = true;
        dlg->accept();
      }
    });
    button->click();
    QVERIFY(accepted);
    FieldEditor* j = w().fieldEditor(QStringLiteral("crane.payload_inertia"));
    QVERIFY(std::abs(j->value() - 2000.0 * 4.0 / 12.0) < 1e-3);
    QLineEdit* edit = j->spinBox()->findChild<QLineEdit*>();
    const QString text = edit->text();
    QVERIFY2(text.endsWith(QStringLiteral("kg·m²")), qPrintable(text));
    const int need = edit->fontMetrics().horizontalAdvance(text);
    QVERIFY2(need <= edit->width(), qPrintable(QStringLiteral("“%1” needs %2 px, the field has %3")
                                                   .arg(text)
                                                   .arg(need)
                                                   .arg(edit->width())));
  }

  void figuresReadAtSignificantDigits() {
    QCOMPARE(shown_number(0.006), QStringLiteral("0.00600"));
    QCOMPARE(shown_number(0.014), QStringLiteral("0.0140"));
    QCOMPARE(shown_number(46.783693953624685, QStringLiteral("s"), 4), QStringLiteral("46.78 s"));
    QCOMPARE(shown_number(9.996), QStringLiteral("10.0"));
    QCOMPARE(shown_number(-1234.5), QStringLiteral("-1235"));
    QCOMPARE(shown_number(0.0), QStringLiteral("0"));
    QCOMPARE(shown_number(std::nan("")), QStringLiteral("—"));
  }

  void onlyTheStrictlyBestShaperIsMarked() {
    // Residual swings of 0.006° and 0.014° (the walkthrough's pair), then a tie at 3 digits.
    constexpr double kRad = 3.14159265358979323846 / 180.0;
    auto preview = std::make_shared<PreviewResult>();
    preview->config.shaper.type = ShaperType::ZV;
    const auto add = [&](ShaperType t, double res_deg) {
      ComparisonRow r;
      r.type = t;
      r.ok = true;
      r.metrics.theta1_res = res_deg * kRad;
      r.metrics.theta1_max = 1.0 * kRad;  // all alike: a tie, nobody is best
      r.metrics.theta3_max = (t == ShaperType::ZVD ? 0.5 : 0.7) * kRad;
      preview->comparison.push_back(r);
    };
    add(ShaperType::Unshaped, 2.0);
    add(ShaperType::ZV, 0.014);
    add(ShaperType::ZVD, 0.006);
    ComparisonModel m;
    m.setPreview(preview);
    const int zv = m.rowOf(ShaperType::ZV), zvd = m.rowOf(ShaperType::ZVD);
    QCOMPARE(m.data(m.index(zv, ComparisonModel::kTheta1Res), Qt::DisplayRole).toString(),
             QStringLiteral("0.0140"));
    QCOMPARE(m.data(m.index(zvd, ComparisonModel::kTheta1Res), Qt::DisplayRole).toString(),
             QStringLiteral("0.00600"));
    QVERIFY(m.isBest(zvd, ComparisonModel::kTheta1Res));
    QVERIFY(!m.isBest(zv, ComparisonModel::kTheta1Res));
    QVERIFY(m.data(m.index(zvd, ComparisonModel::kTheta1Res), Qt::ForegroundRole).isValid());
    QVERIFY(!m.data(m.index(zv, ComparisonModel::kTheta1Res), Qt::ForegroundRole).isValid());
    for (int row : {zv, zvd}) QVERIFY(!m.isBest(row, ComparisonModel::kTheta1Max));
    QVERIFY(m.isBest(zvd, ComparisonModel::kTheta3Max));

    // 0.006101° and 0.006104° both read 0.00610: alike to the reader, so neither is marked.
    preview->comparison[1].metrics.theta1_res = 0.006101 * kRad;
    preview->comparison[2].metrics.theta1_res = 0.006104 * kRad;
    m.setPreview(preview);
    QVERIFY(!m.isBest(zv, ComparisonModel::kTheta1Res));
    QVERIFY(!m.isBest(zvd, ComparisonModel::kTheta1Res));
  }

  void noTooltipShowsARawDouble() {
    // Seven or more decimals is a double printed as it is stored, not a figure for reading.
    const QRegularExpression raw(QStringLiteral("\\d\\.\\d{7,}"));
    for (int tab = 0; tab < w().tabs()->count(); ++tab) {
      showTab(tab);
      for (QWidget* c : w().findChildren<QWidget*>()) {
        if (!c->isVisible()) continue;
        QVERIFY2(!raw.match(c->toolTip()).hasMatch(),
                 qPrintable(c->objectName() + QStringLiteral(": ") + c->toolTip()));
      }
    }
    const ComparisonModel* m = w().comparisonTable()->comparisonModel();
    for (int r = 0; r < m->rowCount(); ++r) {
      for (int c = 0; c < m->columnCount(); ++c) {
        for (int role : {int(Qt::DisplayRole), int(Qt::ToolTipRole)}) {
          const QString t = m->data(m->index(r, c), role).toString();
          QVERIFY2(!raw.match(t).hasMatch(), qPrintable(t));
        }
      }
    }
  }

  void theOtherShapersCurvesAreNamed() {
    showTab(kSensitivityTab);
    SensitivityPlot* plot = w().sensitivityPlot();
    plot->replot();
    const auto labels = plot->otherLabels();
    int others = 0;
    for (const ComparisonRow& row : w().shownPreview()->comparison) {
      if (!row.sensitivity.empty() && row.type != w().shownPreview()->config.shaper.type) ++others;
    }
    QVERIFY(others >= 5);
    QCOMPARE(labels.size(), others);
    QSet<QString> names;
    for (QCPItemText* t : labels) {
      QVERIFY(!t->text().isEmpty());
      names.insert(t->text());
      // On the plot, not beyond its axes.
      QVERIFY2(plot->axisRect()->rect().contains(t->position->pixelPosition().toPoint()),
               qPrintable(t->text()));
    }
    QCOMPARE(names.size(), others);
  }

  // No name on the sensitivity plot covers another, the legend or the operating point's
  // label, in either language (in Chinese the legend's “工作点” once covered a curve's name).
  void theSensitivityLabelsDoNotOverlap_data() { dualcrane::testing::addLanguageRows(); }
  void theSensitivityLabelsDoNotOverlap() {
    QFETCH(QString, language);
    QVERIFY(w().setLanguage(language));
    showTab(kSensitivityTab);
    SensitivityPlot* plot = w().sensitivityPlot();
    plot->replot();
    const auto rectOf = [](const QCPItemText* t) {
      return QRectF(t->topLeft->pixelPosition(), t->bottomRight->pixelPosition()).normalized();
    };
    QList<QPair<QString, QRectF>> boxes;
    QVERIFY(plot->legend->visible());
    boxes.append({QStringLiteral("legend"), plot->legend->outerRect()});
    QVERIFY(plot->operatingLabel()->visible());
    boxes.append({plot->operatingLabel()->text(), rectOf(plot->operatingLabel())});
    for (QCPItemText* t : plot->otherLabels()) boxes.append({t->text(), rectOf(t)});
    QVERIFY(boxes.size() >= 7);
    const QRectF area = plot->axisRect()->rect();
    for (int i = 0; i < boxes.size(); ++i) {
      QVERIFY2(area.contains(boxes[i].second), qPrintable(boxes[i].first));
      for (int j = i + 1; j < boxes.size(); ++j) {
        QVERIFY2(!boxes[i].second.intersects(boxes[j].second),
                 qPrintable(boxes[i].first + QStringLiteral(" overlaps ") + boxes[j].first));
      }
    }
  }

  void theLiveDrivePlotsLegendStaysOffTheTraces() {
    showTab(kDrivesTab);
    auto* plot = w().driveConsole()->findChild<QCustomPlot*>(QStringLiteral("livePlot"));
    QVERIFY(plot);
    plot->replot();
    QVERIFY(plot->legend->visible());
    QVERIFY(plot->legend->itemCount() >= 5);
    // Anywhere inside the axis rect some trace passes; outside it none does.
    QVERIFY(!plot->legend->outerRect().intersects(plot->axisRect()->rect()));
    QVERIFY(plot->rect().contains(plot->legend->outerRect()));
  }

  void theShippedDrivesFilesAreOffered() {
    QMenu* menu = w().driveConsole()->loadMenu();
    QStringList offered;
    QAction* sim = nullptr;
    for (QAction* a : menu->actions()) {
      const QString path = a->data().toString();
      if (path.isEmpty()) continue;
      offered << QFileInfo(path).fileName();
      if (offered.last() == QLatin1String("sim.json")) sim = a;
    }
    offered.sort();
    QCOMPARE(
        offered,
        (QStringList{
            QStringLiteral("drivesim-abb_drives.json"), QStringLiteral("drivesim-cia402_pv.json"),
            QStringLiteral("drivesim-hoists.json"), QStringLiteral("drivesim-profidrive_tel1.json"),
            QStringLiteral("drivesim-rope-sensors.json"), QStringLiteral("drivesim-rtu.json"),
            QStringLiteral("drivesim-tcp.json"), QStringLiteral("example-acs880-tcp.json"),
            QStringLiteral("example-g120-rtu.json"), QStringLiteral("sim-hoists.json"),
            QStringLiteral("sim.json")}));
    QVERIFY(menu->findChild<QAction*>(QStringLiteral("otherDrivesFile")));
    // The dialog starts where the examples are, installed or in the source tree.
    QVERIFY2(QFile::exists(drives_files_folder() + QStringLiteral("/sim.json")),
             qPrintable(drives_files_folder()));
    // Choosing one applies it: sim.json keeps trolley 2 at 5 m and more, the default 20 ms.
    QVERIFY(sim);
    sim->trigger();
    const auto cfg = w().driveConsole()->drivesConfig();
    QCOMPARE(cfg.drives[1].limits.travel_min_m, 5.0);
    QCOMPARE(cfg.drives[0].limits.travel_max_m, 20.0);
    QVERIFY(w().driveConsole()->logText().contains(QStringLiteral("sim.json")));
  }

  void theTitleNamesThePresetAndAFirstStartSaysWhatToDo() {
    const QString preset = preset_title(QStringLiteral("paper-simulation"));
    QVERIFY2(w().windowTitle().startsWith(preset), qPrintable(w().windowTitle()));
    QVERIFY(!w().windowTitle().contains(QStringLiteral("untitled")));
    QVERIFY(!w().isWindowModified());
    // A first start: the hint above the case, whole (word-wrapped, not cut).
    auto* hint = w().findChild<QLabel*>(QStringLiteral("firstStartHint"));
    QVERIFY(hint && hint->isVisible());
    QCOMPARE(hint->text(), MainWindow::firstStartHint());
    QVERIFY(hint->heightForWidth(hint->width()) <= hint->height());
    type(QStringLiteral("crane.rope_length"), 9.0);
    QVERIFY(w().isWindowModified());
    QVERIFY(w().windowTitle().startsWith(preset));
    QVERIFY(hint->isVisible());  // editing moves nothing
    // Opening the other preset: its name in the title, and the hint has done its job.
    w().setWindowModified(false);
    QVERIFY(w().openConfig(QStringLiteral(":/presets/paper-experiment.json")));
    QVERIFY2(w().windowTitle().startsWith(preset_title(QStringLiteral("paper-experiment"))),
             qPrintable(w().windowTitle()));
    QVERIFY(!hint->isVisible());
  }
};

int main(int argc, char** argv) {
  return dualcrane::testing::runOnPanelScreen<TestStudioDetails>(QSize(kScreenW, kScreenH), argc,
                                                                 argv);
}

#include "test_studio_details.moc"
