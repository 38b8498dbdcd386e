// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>
#include <array>
#include <optional>

#include "dualcrane/widgets/preview_result.hpp"

class QGridLayout;
class QLabel;

namespace dualcrane {

// The chosen shaper against the unshaped move, in the few numbers an operator checks before a
// lift: swing, residual swing, tilt, when the move ends, the hook-load range, each crane's
// utilisation when the cranes are rated, and warnings.
class MetricsPanel : public QWidget {
  Q_OBJECT

 public:
  enum Metric {
    kTheta1Max,
    kTheta1Res,
    kTheta3Max,
    kTheta3Res,
    kMoveEnd,
    kLoadMin,
    kLoadMax,
    kUtil1,  // crane 1's peak hook load over rating x derating; shown when the cranes are rated
    kUtil2,
    kCount
  };

  explicit MetricsPanel(QWidget* parent = nullptr);
  void showPreview(const PreviewResult& r);
  // Marks the numbers as belonging to the last valid input while the edited input is refused.
  void setStale(bool stale);

  QString shapedText(Metric m) const;
  QString unshapedText(Metric m) const;
  QString warningsText() const;

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  void showFooter();  // the warnings and the figures under the table, in the current language
  // What the footer says, kept so a language switch can say it again.
  struct Footer {
    bool slack = false;
    double residual_m = 0;
    double shaper_s = 0;
    double compute_ms = 0;
  };
  std::optional<Footer> footer_;
  struct Row {
    QLabel* name = nullptr;
    QLabel* unshaped = nullptr;
    QLabel* shaped = nullptr;
    QLabel* change = nullptr;
  };
  std::array<Row, kCount> rows_;
  QLabel* head_unshaped_ = nullptr;
  QLabel* head_shaped_ = nullptr;
  QLabel* head_change_ = nullptr;
  QLabel* warnings_ = nullptr;
  QLabel* stale_ = nullptr;
  ShaperType shaper_ = ShaperType::ZVD;
};

}  // namespace dualcrane
