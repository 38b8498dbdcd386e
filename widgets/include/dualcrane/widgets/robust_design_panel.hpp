// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QStringList>
#include <QWidget>
#include <memory>
#include <vector>

#include "dualcrane/config.hpp"
#include "dualcrane/robust_design.hpp"
#include "dualcrane/widgets/background_job.hpp"

class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace dualcrane {

class FieldEditor;

// `dualcrane design` in the studio: the uncertainty box (crane parameters from the parameter
// table, each ± a percentage of the case's value or ± an absolute width), the residual limit,
// and the same core function the CLI calls (design_robust_shaper), off the GUI thread on a
// BackgroundJob lane. Each row becomes the CLI's spec ("crane.rope_length=±5%") and is read by
// the CLI's parse_uncertainty, so the box the core gets is the one the CLI would build; a row
// whose box leaves the parameter's range is refused at the row with the value and the range.
// The result: the designed impulses, its worst residual beside every classical shaper's on the
// same grid, and "Use as the case's shaper" (useAsShaper), which the window puts into the case
// as shaper.type custom through validate(Config).
class RobustDesignPanel : public QWidget {
  Q_OBJECT

 public:
  explicit RobustDesignPanel(QWidget* parent = nullptr);
  ~RobustDesignPanel() override;  // its lane stops a running design and waits for it

  void setConfig(const Config& c);  // the case the next design is for (the last valid one)

  // Programmatic set-up, as the controls: `key` a crane key ("rope_length"), `percent` false
  // for an absolute width in the parameter's unit. False for an unknown key.
  bool addUncertainty(const QString& key, bool percent, double width);
  void clearUncertainties();
  void setMaxResidual(double deg);
  // The CLI's --uncertainty specs of the rows, in row order ("crane.rope_length=±5%").
  QStringList specs() const;
  // The box as parse_uncertainty reads it on the current case; an empty error = valid.
  std::vector<Uncertainty> box(QString* error) const;
  RobustDesignOptions options() const;

  bool isRunning() const { return running_; }
  bool hasResult() const { return result_ != nullptr; }
  const RobustDesign& result() const { return result_->design; }
  QString statusText() const;
  QTableWidget* boxTable() const { return rows_; }
  QTableWidget* resultTable() const { return result_table_; }
  QPushButton* designButton() const { return design_button_; }
  QPushButton* useButton() const { return use_button_; }

 public slots:
  void design();  // starts a design of the current box; a running one is superseded
  void cancel();  // reported at once; the design stops after its batch of simulations

 signals:
  void designStarted();
  void progressChanged(int percent);
  // completed = false when cancelled, refused or failed; `message` says which.
  void designFinished(bool completed, const QString& message);
  // "Use as the case's shaper": the designed sequence.
  void useAsShaper(const std::vector<double>& times, const std::vector<double>& amplitudes);
  // A design is shown: the box it holds over and the sequence, for the robustness map.
  void designShown(const std::vector<Uncertainty>& box, const Shaper& designed);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  struct Outcome {
    Config config;
    RobustDesign design;
    QString error, error_field;
    double limit_deg = 0;  // the residual limit designed for
    double seconds = 0;
  };
  struct Row {
    QComboBox* key = nullptr;
    QComboBox* kind = nullptr;  // ± %, ± absolute
    QDoubleSpinBox* width = nullptr;
  };

  void buildBoxEditor();
  void buildRunControls();
  void buildResult();
  void addRow(int keyIndex, bool percent, double width);
  void removeRow();
  void checkRows();
  QString rowSpec(const Row& r) const;
  void onFinished(const std::shared_ptr<Outcome>& out);
  void showResult(const Outcome& out);
  void fillResultTable(const RobustDesign& d);
  QString noteText(const RobustDesign& d, double limit) const;
  void setBusy(bool busy);
  void setStatus(const QString& text, bool error = false);
  void retranslate();
  QString keyLabel(const QString& key) const;

  Config config_;
  bool have_config_ = false;
  std::vector<Row> row_widgets_;
  QGroupBox* group_ = nullptr;
  QLabel* intro_ = nullptr;
  QTableWidget* rows_ = nullptr;
  QPushButton* add_button_ = nullptr;
  QPushButton* remove_button_ = nullptr;
  QLabel* box_issue_ = nullptr;
  FieldEditor* limit_ = nullptr;
  QPushButton* design_button_ = nullptr;
  QPushButton* cancel_button_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QTableWidget* impulses_ = nullptr;
  QTableWidget* result_table_ = nullptr;
  QLabel* note_ = nullptr;
  QPushButton* use_button_ = nullptr;
  std::shared_ptr<const Outcome> result_;
  bool running_ = false;
  BackgroundJob* jobs_ = nullptr;
};

}  // namespace dualcrane
