// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>
#include <vector>

#include "dualcrane/widgets/issue_sink.hpp"
#include "dualcrane/widgets/preview_result.hpp"

class QLabel;
class QPushButton;
class QTableWidget;

namespace dualcrane {

// The chosen shaper itself: its impulses (time, amplitude), its duration and how wide a band
// of frequency errors it tolerates, I(Vtol). What an engineer copies into a drive's own shaper.
//
// For shaper.type "custom" the rows are the case's shaper.times / shaper.amplitudes and are
// edited here: every edit is handed on as impulsesEdited() and checked by the one
// validate(Config) like any other field, whose refusal comes back through showIssue(). The
// table itself accepts any number.
class ImpulseTable : public QWidget, public IssueSink {
  Q_OBJECT

 public:
  // Each cell's exact value (the text shows it rounded to a few decimals).
  static constexpr int ValueRole = Qt::UserRole + 1;

  explicit ImpulseTable(QWidget* parent = nullptr);
  void showPreview(const PreviewResult& r);
  // The edited case's shaper: custom = its impulses, editable; otherwise the shown shaper's.
  void setShaperSpec(const ShaperSpec& s);
  bool isEditable() const { return custom_; }
  QTableWidget* table() const { return table_; }
  QPushButton* addButton() const { return add_; }
  QPushButton* removeButton() const { return remove_; }
  QString summaryText() const;
  QString issueText() const;

  void clearIssues() override;
  bool showIssue(const QString& field, const QString& message) override;

 signals:
  // The user changed the custom impulses: the table's rows as they now stand.
  void impulsesEdited(const std::vector<double>& times, const std::vector<double>& amplitudes);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  void fill(const std::vector<double>& times, const std::vector<double>& amplitudes);
  void setCell(int row, int column, double value);
  std::vector<double> column(int c) const;
  void markColumn(int c, bool refused);
  void emitEdited();

  QLabel* summary_ = nullptr;
  QTableWidget* table_ = nullptr;
  QPushButton* add_ = nullptr;
  QPushButton* remove_ = nullptr;
  QLabel* issue_ = nullptr;
  ShaperType type_ = ShaperType::ZVD;
  double period_ = 0, duration_ = 0, insensitivity_ = 0, vtol_ = 0.05;
  double reference_period_ = 0;  // what a custom sequence is judged against; 0: none
  double vibration_at_reference_ = 1;
  std::size_t impulse_count_ = 0;
  std::vector<Impulse> shown_;  // the last preview's impulses
  bool have_ = false;
  bool custom_ = false;
  bool filling_ = false;
  std::vector<bool> refused_ = {false, false};  // per column
};

}  // namespace dualcrane
