// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>
#include <optional>

#include "dualcrane/config.hpp"
#include "dualcrane/widgets/case_panel.hpp"

class QCheckBox;
class QComboBox;
class QFormLayout;
class QLabel;

namespace dualcrane {

class FieldEditor;
class ParameterPanel;
class PeriodDisplay;

// The shaper and what it is designed for: type, its options (ζ, Vtol, enabled only where the
// family uses them), the period model with all three periods side by side, and optional
// nominal crane values that differ from the plant, to see robustness.
class DesignPanel : public CasePanel {
  Q_OBJECT

 public:
  explicit DesignPanel(QWidget* parent = nullptr);

  // Loads shaper options and design values without emitting edited().
  void setConfig(const Config& c);
  // Writes the shaper spec and the design values (or none) into `c`.
  void applyTo(Config& c) const;
  // The plant values a newly enabled design starts from.
  void setPlant(const CraneParams& plant) { plant_ = plant; }

  void setPeriods(const Periods& plant, const std::optional<Periods>& design);
  // The shaper the preview shows: choosing "custom" with no impulses of its own starts from it.
  void setShownShaper(const Shaper& s) { shown_ = s; }
  // The custom impulses as edited in the impulse table: emits edited().
  void setCustomImpulses(const std::vector<double>& times, const std::vector<double>& amplitudes);
  void clearPeriods();

  ShaperType shaperType() const;
  void setShaperType(ShaperType t);  // as if the user chose it: emits edited()
  bool designDiffers() const;

  FieldEditor* dampingEditor() const { return damping_; }
  FieldEditor* vtolEditor() const { return vtol_; }
  ParameterPanel* designParameters() const { return design_params_; }
  PeriodDisplay* periodDisplay() const { return periods_; }
  QComboBox* shaperCombo() const { return type_; }
  QComboBox* periodModelCombo() const { return model_; }
  QCheckBox* designCheck() const { return differs_; }

  void clearIssues() override;
  bool showIssue(const QString& field, const QString& message) override;

 private:
  QFormLayout* buildForm();
  void connectFields();
  void retranslate() override;
  void updateEnabled();
  PeriodModel periodModel() const;

  QComboBox* type_ = nullptr;
  QComboBox* model_ = nullptr;
  FieldEditor* damping_ = nullptr;
  FieldEditor* vtol_ = nullptr;
  PeriodDisplay* periods_ = nullptr;
  QCheckBox* differs_ = nullptr;
  ParameterPanel* design_params_ = nullptr;
  QLabel* type_label_ = nullptr;
  QLabel* model_label_ = nullptr;
  QLabel* combo_issue_ = nullptr;
  QLabel* periods_label_ = nullptr;
  ShaperSpec spec_;
  Shaper shown_;
  CraneParams plant_;
  bool design_initialised_ = false;
};

}  // namespace dualcrane
