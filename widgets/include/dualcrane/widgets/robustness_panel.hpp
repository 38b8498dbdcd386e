// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QStringList>
#include <QWidget>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "dualcrane/config.hpp"
#include "dualcrane/robust_design.hpp"
#include "dualcrane/robustness.hpp"
#include "dualcrane/widgets/background_job.hpp"

class QCheckBox;
class QComboBox;
class QFormLayout;
class QGridLayout;
class QGroupBox;
class QCPColorScale;
class QCPTextElement;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTabWidget;
class QTimer;

namespace dualcrane {

class FieldEditor;
class RobustDesignPanel;

// How far a shaper designed for the nominal crane keeps its promise when the real plant
// differs: sweeps one plant parameter (1-D curves, one per shaper) or two (a colour map) in the
// background, the design frozen at the nominal values (see core robustness.hpp).
//
// Live (the default): every setConfig() and every change of the sweep's controls recomputes,
// off the GUI thread (a BackgroundJob lane). Bursts coalesce: while a coarse run is in flight
// an edit only marks the latest config pending, and the pending one starts when the run ends;
// a run that is no longer the latest is stopped and its results dropped. Each edit first gets a
// coarse grid (at most kCoarseSteps per axis); once edits pause for refineDelay() ms the full grid
// follows. While the panel is hidden, edits wait for it to be shown.
class RobustnessPanel : public QWidget {
  Q_OBJECT

 public:
  explicit RobustnessPanel(QWidget* parent = nullptr);
  ~RobustnessPanel() override;  // its lane stops a running sweep and waits for it

  void setConfig(const Config& c);

  // Programmatic set-up (the same as the controls): `param` is a crane key ("rope_length") or
  // a dotted plant path ("crane.rope_length"). Returns false for an unknown parameter.
  bool setAxis1(const QString& param, double from, double to, int steps);
  bool setAxis2(const QString& param, double from, double to, int steps);
  void setTwoDimensional(bool on);
  bool setMetric(const QString& key);  // one of metricKeys()
  // nullopt = one curve per shaper type (1-D); a 2-D map then uses the config's shaper.
  void setShaper(std::optional<ShaperType> type);

  void setLive(bool on);
  bool isLive() const;
  void setRefineDelay(int ms);
  int refineDelay() const;
  static constexpr int kCoarseSteps = 9;
  // Whether the plotted sweep is the full grid (false: a live run's coarse first pass).
  bool shownSweepRefined() const { return last_ && last_->refined; }
  // The plotted sweep: every metric per point and shaper as CSV, the case in its header;
  // the visible plot as PNG or PDF (by suffix), the case stamped under it. False + message.
  bool exportCsv(const QString& path, QString* error) const;
  bool exportImage(const QString& path, QString* error);
  // One line naming the case a sweep ran on: plant, design (when separate), move and shaper.
  static QString caseStamp(const Config& c);

  static QStringList metricKeys();  // "theta1_res", "theta1_max", "theta3_res", ...
  bool isRunning() const { return running_; }
  QCustomPlot* sweepPlot() const { return plot1_; }
  QCustomPlot* mapPlot() const { return plot2_; }
  QString statusText() const;
  // The robust design section under the sweep (`dualcrane design` in the studio).
  RobustDesignPanel* robustDesign() const { return design_; }
  // The map (two or more keys: the first two) or the curve (one key) of `designed` over the
  // box it was designed for, the other keys at the case's values: the sweep's controls set to
  // the box and its shaper to "Designed sequence", then swept as any other.
  void showDesigned(const std::vector<Uncertainty>& box, const Shaper& designed);
  static constexpr int kDesignedChoice = -2;  // the shaper combo's "Designed sequence"

 public slots:
  void run();     // starts a sweep; a running one is cancelled and its results dropped
  void cancel();  // reported at once (sweepFinished); the sweep stops at its next point

 signals:
  void sweepStarted();
  void progressChanged(int percent);
  // completed = false when cancelled or failed; `message` says what was done or what went wrong.
  void sweepFinished(bool completed, const QString& message);
  // A live run's result is on screen; refined = the full grid.
  void liveResultShown(bool refined);

 protected:
  void showEvent(QShowEvent* e) override;
  void changeEvent(QEvent* e) override;

 private:
  struct Outcome {
    Config config;  // the case swept
    bool refined = true;
    std::vector<ShaperType> types;
    std::vector<SweepResult> results;  // one per type
    QString error;
    bool cancelled = false;
    bool designed = false;  // the robust design's sequence, not the case's custom shaper
    double seconds = 0;
  };
  struct AxisControls {
    QComboBox* param = nullptr;
    QDoubleSpinBox* from = nullptr;
    QDoubleSpinBox* to = nullptr;
    FieldEditor* steps = nullptr;  // refused at the field when not a whole number in range
    bool autoRange = true;         // follows the nominal value until the operator edits it
  };

  void buildSweepForm();
  QGridLayout* rangeRow(AxisControls& ax);
  void buildRunControls();
  void buildPlots();
  void connectControls();
  void startRun(bool coarse);
  bool readAxes(std::optional<SweepAxis>& a1, std::optional<SweepAxis>& a2);
  std::vector<ShaperType> sweptShapers(bool map) const;
  static std::shared_ptr<Outcome> sweepShapers(const BackgroundJob::Context& job,
                                               const Config& base, const SweepAxis& a1,
                                               const std::optional<SweepAxis>& a2,
                                               const std::vector<ShaperType>& types, bool coarse,
                                               const std::function<void(int)>& report);
  void scheduleLive();
  double plantValue(const Config& c, const QString& path) const;
  void addStamp(QCustomPlot* plot, QCPTextElement*& stamp);
  void buildAxisControls(AxisControls& ax, int defaultIndex, int defaultSteps);
  void applyParamLimits(AxisControls& ax);
  void resetAutoRange(AxisControls& ax);
  static void checkSteps(AxisControls& ax);
  // setAxis1 / setAxis2 on `ax`.
  bool setAxis(AxisControls& ax, const QString& param, double from, double to, int steps);
  std::optional<SweepAxis> axisFrom(const AxisControls& ax, QString* error) const;
  double nominal(const QString& path) const;
  QString axisLabel(const QString& path) const;
  QString metricLabel() const;
  QString shaperName(const Outcome& out, ShaperType t) const;
  double metricValue(const SweepPoint& pt) const;
  void onProgress(int percent);
  void onFinished(const std::shared_ptr<Outcome>& out);
  static bool isMap(const Outcome& out);
  void replot();
  void plot1D(const Outcome& out);
  void plot2D(const Outcome& out);
  void setBusy(bool busy);
  void setStatus(const QString& text, bool error = false);
  void setupPlots();
  void setDefaultTitles();
  void retranslate();

  Config config_;
  bool have_config_ = false;
  AxisControls ax1_, ax2_;
  QGroupBox* sweep_box_ = nullptr;
  QTabWidget* forms_ = nullptr;  // the sweep's form, the robust design
  QFormLayout* form_ = nullptr;
  QGridLayout* range1_ = nullptr;
  QGridLayout* range2_ = nullptr;
  std::vector<std::pair<QLabel*, const char*>> word_labels_;  // "to", "steps": retranslated
  QCheckBox* two_d_ = nullptr;
  QComboBox* metric_ = nullptr;
  QComboBox* shaper_ = nullptr;
  QPushButton* run_button_ = nullptr;
  QPushButton* cancel_button_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QCustomPlot* plot1_ = nullptr;
  QCustomPlot* plot2_ = nullptr;
  QCPTextElement* title1_ = nullptr;
  QCPTextElement* title2_ = nullptr;
  QCPColorScale* scale2_ = nullptr;
  QCPTextElement* stamp1_ = nullptr;
  QCPTextElement* stamp2_ = nullptr;
  QCheckBox* live_ = nullptr;
  QPushButton* export_csv_button_ = nullptr;
  QPushButton* export_image_button_ = nullptr;
  QTimer* refine_ = nullptr;
  bool running_coarse_ = false;
  bool live_pending_ = false;
  bool live_stale_ = false;              // an edit arrived while hidden
  std::shared_ptr<const Outcome> last_;  // the plotted sweep, replotted when the metric changes

  bool running_ = false;
  BackgroundJob* jobs_ = nullptr;  // one sweep at a time, the latest request winning
  RobustDesignPanel* design_ = nullptr;
  std::optional<ShaperSpec> designed_;  // the last design's impulses, for kDesignedChoice
};

}  // namespace dualcrane
