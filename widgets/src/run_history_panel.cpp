// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/run_history_panel.hpp"

#include <qcustomplot.h>

#include <QEvent>
#include <QFile>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "dualcrane/replay.hpp"
#include "dualcrane/run_record.hpp"
#include "dualcrane/widgets/background_job.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "plot_style.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

// A replay as the plot draws it: record times from the log's start, both angles in degrees.
struct RunHistoryPanel::Replayed {
  QString name;
  QVector<double> t_s, measured_deg, model_deg;
  double rms_deg = 0, max_deg = 0;
  bool own_crane = true;  // the run's record held its case's crane (else the paper's)
  std::optional<double> measured_residual_deg, predicted_residual_deg;  // from its record
  QString error;
};

RunHistoryPanel::RunHistoryPanel(QWidget* parent)
    : QWidget(parent), replays_(new BackgroundJob(this)) {
  table_ = named<QTableWidget>(this, QStringLiteral("runHistoryTable"));
  table_->setColumnCount(4);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  refresh_ = named<QPushButton>(this, QStringLiteral("runHistoryRefresh"));
  open_ = named<QPushButton>(this, QStringLiteral("runHistoryOpen"));
  status_ = wrapped_label(this, QStringLiteral("runHistoryStatus"));
  plot_ = named<QCustomPlot>(this, QStringLiteral("runHistoryPlot"));
  plot_style::style_plot(plot_);
  // As the live plot draws them: the model dashed, the sensor's readings solid.
  plot_->addGraph()->setPen(QPen(theme::kTrolley1, 1.5, theme::kPredictionStyle));
  plot_->addGraph()->setPen(QPen(theme::kMarker, 2, theme::kMeasuredStyle));
  plot_->legend->setVisible(true);
  plot_->legend->setBrush(theme::kLegendBack);
  QFont small = plot_->legend->font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  plot_->legend->setFont(small);
  plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);
  plot_->setMinimumHeight(160);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(refresh_);
  buttons->addWidget(open_);
  buttons->addStretch(1);
  auto* lay = new QVBoxLayout(this);
  lay->addLayout(buttons);
  lay->addWidget(table_, 2);
  lay->addWidget(status_);
  lay->addWidget(plot_, 3);
  connect(refresh_, &QPushButton::clicked, this, &RunHistoryPanel::refresh);
  connect(open_, &QPushButton::clicked, this, [this] { open(table_->currentRow()); });
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) { open(row); });
  retranslate();
}

void RunHistoryPanel::setDirectory(const QString& dir) {
  dir_ = dir;
  refresh();
}

// Reading the folder's records is a few small files: on the GUI thread, as a file dialog would.
void RunHistoryPanel::refresh() {
  entries_ = list_run_history(QFile::encodeName(dir_).toStdString());
  table_->setRowCount(static_cast<int>(entries_.size()));
  for (int r = 0; r < table_->rowCount(); ++r) {
    const RunHistoryEntry& e = entries_[static_cast<std::size_t>(r)];
    const QString date = e.date.empty() ? QFileInfo(QString::fromStdString(e.log_path)).fileName()
                                        : QString::fromStdString(e.date);
    const QString residual = e.measured_residual_deg
                                 ? shown_number(*e.measured_residual_deg) + QStringLiteral("°")
                                 : QStringLiteral("—");
    const QString what = e.case_name.empty()
                             ? QString::fromStdString(e.motion)
                             : QString::fromStdString(e.case_name + " · " + e.motion);
    // The figures first, the case last (stretched): a narrow tab still shows what was measured.
    const QStringList cells = {
        date, residual, e.shaper.empty() ? QStringLiteral("—") : QString::fromStdString(e.shaper),
        what.isEmpty() ? QStringLiteral("—") : what};
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setToolTip(
          QString::fromStdString(e.problem.empty() ? e.log_path : e.log_path + ": " + e.problem));
      table_->setItem(r, c, item);
    }
  }
  table_->resizeColumnsToContents();
  if (table_->rowCount() > 0) table_->selectRow(0);
  open_->setEnabled(table_->rowCount() > 0);
  status_->setText(table_->rowCount() > 0
                       ? QString()
                       : tr("No run logs in %1 yet: every move writes one.").arg(dir_));
}

void RunHistoryPanel::open(int row) {
  if (row < 0 || row >= static_cast<int>(entries_.size())) return;
  const RunHistoryEntry e = entries_[static_cast<std::size_t>(row)];
  status_->setText(tr("Replaying %1 against the model…")
                       .arg(QFileInfo(QString::fromStdString(e.log_path)).fileName()));
  replays_->submit(
      [e](const BackgroundJob::Context&) {
        Replayed r;
        r.name = QFileInfo(QString::fromStdString(e.log_path)).fileName();
        r.measured_residual_deg = e.measured_residual_deg;
        r.predicted_residual_deg = e.predicted_residual_deg;
        try {
          const RunRecord rec = read_run_record(e.log_path);
          r.own_crane = e.config.has_value();
          const CraneParams crane = e.config ? e.config->crane : CraneParams{};
          const ReplayResult rp = replay(crane, rec, SimOptions{}, 0.0, "record");
          if (!rp.has_theta1) throw InputError("record", "the log has no θ1 readings");
          for (std::size_t k = 0; k < rec.rows(); ++k) {
            r.t_s.push_back(rec.t_s[k] - rp.t0_s);
            r.measured_deg.push_back(rec.theta1_deg[k]);
            r.model_deg.push_back(rp.theta1_model_deg[k]);
          }
          r.rms_deg = rp.theta1.rms_deg;
          r.max_deg = rp.theta1.max_deg;
        } catch (const std::exception& x) {
          r.error = QString::fromStdString(x.what());
        }
        return r;
      },
      [this](Replayed r) { showReplay(r); });
}

void RunHistoryPanel::showReplay(const Replayed& r) {
  if (!r.error.isEmpty()) {
    status_->setText(tr("%1 cannot be replayed: %2").arg(r.name, r.error));
    return;
  }
  plot_->graph(0)->setData(r.t_s, r.model_deg);
  plot_->graph(1)->setData(r.t_s, r.measured_deg);
  plot_->rescaleAxes();
  plot_->replot();
  QString text = tr("%1 replayed against the model: measured θ1 differs from the model's by "
                    "%2° RMS, %3° at most.")
                     .arg(r.name, shown_number(r.rms_deg), shown_number(r.max_deg));
  if (r.measured_residual_deg || r.predicted_residual_deg) {
    const auto deg = [](const std::optional<double>& v) {
      return v ? shown_number(*v) + QStringLiteral("°") : QStringLiteral("—");
    };
    text +=
        QLatin1Char(' ') + tr("Residual swing predicted %1, measured %2.")
                               .arg(deg(r.predicted_residual_deg), deg(r.measured_residual_deg));
  }
  if (!r.own_crane) text += QLatin1Char(' ') + tr("(No record of its case: the paper's crane.)");
  status_->setText(text);
}

QString RunHistoryPanel::statusText() const {
  return status_->text();
}

bool RunHistoryPanel::busy() const {
  return replays_->isBusy();
}

void RunHistoryPanel::retranslate() {
  table_->setHorizontalHeaderLabels(
      {tr("Date"), tr("Measured residual"), tr("Shaper"), tr("Case · motion")});
  refresh_->setText(tr("Refresh"));
  open_->setText(tr("Replay against the model"));
  plot_->graph(0)->setName(tr("θ1 model (replayed)"));
  plot_->graph(1)->setName(tr("θ1 measured"));
  plot_->xAxis->setLabel(tr("time [s]"));
  plot_->yAxis->setLabel(tr("θ1 [deg]"));
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void RunHistoryPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

}  // namespace dualcrane
