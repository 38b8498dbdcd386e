// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <qcustomplot.h>

#include <QList>
#include <QString>
#include <QVector>

namespace dualcrane {

// Rows of plots over one shared time axis (zoom or pan one row and all follow), a title line
// and one legend for all rows. Rows may hold any number of curves; the legend lists the
// first row's, which every row repeats.
class StackedPlot : public QCustomPlot {
  Q_OBJECT

 public:
  StackedPlot(int rows, QWidget* parent = nullptr);

  // QCustomPlot would ask for the width of the whole title line; a narrower plot just clips it.
  QSize minimumSizeHint() const override { return {320, 240}; }

  int rowCount() const { return static_cast<int>(rects_.size()); }
  QCPAxisRect* row(int i) const { return rects_.at(i); }
  QCPGraph* addCurve(int row, const QPen& pen, bool in_legend);
  QCPGraph* curve(int row, int index) const;  // in addCurve order within the row
  int curveCount(int row) const;

  void setTitle(const QString& text);
  QString title() const;
  void setRowLabel(int row, const QString& label);
  void setXLabel(const QString& label);

  // Fits the time axis to [0, t_end] and every value axis to its data, with a margin.
  void fit(double t_end);
  // A dashed vertical line in every row, e.g. where the shaped move ends.
  void setMarkerLine(int id, double t, const QPen& pen, const QString& label);

 private:
  QList<QCPAxisRect*> rects_;
  QList<QList<QCPGraph*>> curves_;
  QCPTextElement* title_ = nullptr;
  QMap<int, QList<QCPItemStraightLine*>> markers_;
  QMap<int, QCPItemText*> marker_labels_;
  double t_end_ = 1;
};

// Graph data helpers: fill a graph from parallel arrays in one go (already sorted by time).
void set_curve(QCPGraph* g, const QVector<double>& t, const QVector<double>& y);

}  // namespace dualcrane
