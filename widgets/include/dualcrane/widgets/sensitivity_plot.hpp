// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <qcustomplot.h>

#include <cmath>
#include <memory>
#include <vector>

#include "dualcrane/widgets/preview_result.hpp"

namespace dualcrane {

class HoistPeriodGraph;

// Residual vibration V against ω/ωd for the chosen shaper (others faint behind it), with the
// operating point: the plant's true frequency over the one the shaper was designed for. A custom
// sequence, designed for no period of the case, is drawn against ω/ωr instead: ωr from the case's
// reference period (reference_period()), which the other shapers are designed for. A hoisting
// case adds the plant's period and rest angle along the hoist below it.
class SensitivityPlot : public QCustomPlot {
  Q_OBJECT

 public:
  explicit SensitivityPlot(QWidget* parent = nullptr);
  ~SensitivityPlot() override;
  void showPreview(const PreviewResult& r);
  QSize minimumSizeHint() const override { return {320, 240}; }

  double operatingRatio() const { return ratio_; }
  double operatingVibration() const { return vibration_; }  // 0..1
  QCPGraph* chosenCurve() const { return chosen_; }
  QCPGraph* operatingPoint() const { return point_; }
  // The names written on the faint curves of the other shapers, one per visible curve.
  QList<QCPItemText*> otherLabels() const;
  // "ω/ωd = …, V = … %" beside the operating point ("ω/ωr" for a custom sequence).
  QCPItemText* operatingLabel() const { return label_; }
  QString titleText() const { return title_->text(); }
  QString ratioAxisLabel() const { return xAxis->label(); }
  // The period along the hoist (t [s] -> T [s]) and the rest angle (t -> θ1 [°]); shown only
  // for a hoisting case.
  bool showsHoistPeriods() const;
  QCPGraph* hoistPeriodCurve() const;
  QCPGraph* hoistRestCurve() const;

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  void placeOtherLabels(int count);
  void avoidOverlaps();

  std::unique_ptr<HoistPeriodGraph> hoist_;
  QCPTextElement* title_ = nullptr;
  QCPGraph* chosen_ = nullptr;
  QCPGraph* point_ = nullptr;
  QCPGraph* others_legend_ = nullptr;
  QList<QCPGraph*> others_;
  QList<QCPItemText*> other_labels_;  // beside others_, same index
  std::vector<int> label_home_;       // per label, the data index placeOtherLabels chose
  std::vector<ShaperType> other_types_;
  QCPItemStraightLine* operating_line_ = nullptr;
  QCPItemStraightLine* vtol_line_ = nullptr;
  QCPItemText* label_ = nullptr;
  ShaperType shaper_ = ShaperType::ZVD;
  double ratio_ = std::nan("");
  double vibration_ = std::nan("");
  double vtol_ = 0.05;
  double reference_period_ = 0;  // T of ωr for a custom sequence; 0: nothing to judge it against
  bool uses_vtol_ = false;
};

}  // namespace dualcrane
