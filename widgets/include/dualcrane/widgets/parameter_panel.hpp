// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QList>
#include <QWidget>

#include "dualcrane/params.hpp"
#include "dualcrane/widgets/case_panel.hpp"

class QToolButton;

namespace dualcrane {

class FieldEditor;
class RatingGroup;

// Editors for one set of crane parameters, generated from crane_param_table(): the plant
// ("crane.", with its ratings below) or the nominal values a shaper is designed for
// ("design.").
class ParameterPanel : public CasePanel {
  Q_OBJECT

 public:
  explicit ParameterPanel(const QString& prefix, QWidget* parent = nullptr);

  // Shows `p` without emitting edited(); values nobody edits stay exactly as given.
  void setParams(const CraneParams& p);
  const CraneParams& params() const { return params_; }

  QString prefix() const { return prefix_; }
  const QList<FieldEditor*>& editors() const { return editors_; }
  // Also the rating's editors ("crane.rated_loads.0", ...): RatingGroup.
  FieldEditor* editor(const QString& dotted_key) const;
  // The plant's "Ratings" (the "crane." panel only; null for a design).
  RatingGroup* ratingGroup() const { return rating_; }

  void clearIssues() override;
  bool showIssue(const QString& field, const QString& message) override;

 public slots:
  void openInertiaHelper();

 private:
  void retranslate() override;
  void addRope2Row(class QFormLayout* form);
  void addRatingGroup(class QFormLayout* form);

  QString prefix_;
  CraneParams params_;
  QList<FieldEditor*> editors_;
  QToolButton* inertia_button_ = nullptr;
  RatingGroup* rating_ = nullptr;
};

}  // namespace dualcrane
