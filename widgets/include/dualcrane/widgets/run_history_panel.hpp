// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QWidget>
#include <vector>

#include "dualcrane/run_history.hpp"

class QCustomPlot;
class QLabel;
class QPushButton;
class QTableWidget;

namespace dualcrane {

class BackgroundJob;

// The runs folder as a history (the drive console's Runs tab): the run logs with their date,
// case, shaper and measured residual, newest first; opening one replays its trolleys' recorded
// motion through the model (core replay(), off the GUI thread) and overlays the measured θ1 on
// the model's.
class RunHistoryPanel : public QWidget {
  Q_OBJECT

 public:
  explicit RunHistoryPanel(QWidget* parent = nullptr);

  void setDirectory(const QString& dir);  // lists it again
  void refresh();                         // lists the folder again (after a run)
  // Replays the listed run `row` (0 = newest); the plot follows when the replay is in.
  void open(int row);

  QTableWidget* table() const { return table_; }
  QCustomPlot* plot() const { return plot_; }
  QString statusText() const;
  bool busy() const;

 protected:
  void changeEvent(QEvent* e) override;

 private:
  struct Replayed;
  void retranslate();
  void showReplay(const Replayed& r);

  QString dir_;
  std::vector<RunHistoryEntry> entries_;
  QTableWidget* table_ = nullptr;
  QPushButton* refresh_ = nullptr;
  QPushButton* open_ = nullptr;
  QLabel* status_ = nullptr;
  QCustomPlot* plot_ = nullptr;
  BackgroundJob* replays_ = nullptr;
};

}  // namespace dualcrane
