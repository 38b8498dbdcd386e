// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QColor>
#include <QElapsedTimer>
#include <QPointF>
#include <QTimer>
#include <QWidget>
#include <array>
#include <optional>
#include <vector>

#include "dualcrane/params.hpp"
#include "dualcrane/simulation.hpp"

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace dualcrane {

// Plays simulated moves of the dual crane to scale: both trolleys, ropes and the rigid payload
// (A1, A2, centre of mass P). Unshaped and shaped runs side by side or overlaid (shaped solid,
// unshaped as a translucent ghost). The runs are copied, so the caller may free them.
class AnimationView : public QWidget {
  Q_OBJECT

 public:
  enum class Run { Unshaped = 0, Shaped = 1 };
  enum class Arrangement { SideBySide, Overlaid };

  explicit AnimationView(QWidget* parent = nullptr);
  ~AnimationView() override;

  void setCrane(const CraneParams& p);
  // Either may be null; keeps the current time when it is still inside the new runs.
  void setRuns(const SimResult* unshaped, const SimResult* shaped);

  double time() const { return time_; }
  double duration() const;  // end of the longer run, 0 without runs
  bool isPlaying() const { return timer_.isActive(); }
  double speed() const { return speed_; }
  Arrangement arrangement() const { return arrangement_; }
  bool hasRun(Run r) const { return !runs_[index(r)].times.empty(); }

  // Where `r`'s payload centre of mass is drawn now, in this widget's coordinates; nullopt
  // when that run is absent. Lets tests and tooltips relate pixels to the model.
  std::optional<QPointF> payloadPosition(Run r) const;
  // Interior fill of the payload block (the ghost in overlaid mode is this colour, translucent).
  static QColor payloadFill(Run r);
  static QColor runColor(Run r);
  // Each crane's rope at the current time with its change from the run's start ("rope 1:
  // 6.00 m (−4.00 m)   rope 2: …"), drawn under the run's angles when its ropes change (a
  // hoisting case); empty for a run without samples or whose ropes keep their lengths.
  QString ropeText(Run r) const;

 public slots:
  void setTime(double t);  // clamped to [0, duration()]
  void play();             // from the start when at the end
  void pause();
  void togglePlay();
  void setSpeed(double factor);  // clamped to 0.25..4, snapped to the offered steps
  void setArrangement(dualcrane::AnimationView::Arrangement a);

 signals:
  void timeChanged(double t);
  void playingChanged(bool playing);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  class Canvas;
  void retranslate();
  struct Pose {
    double x1 = 0, x2 = 0, th1 = 0, th2 = 0, th3 = 0, px = 0, py = 0;
    double l1 = 0, l2 = 0;  // the ropes; 0: the crane's
  };
  struct Track {
    std::vector<double> times;
    std::vector<Pose> poses;
    double theta1_eq = 0;
    bool hoists = false;  // a rope changes its length
  };
  struct Panel {
    QRectF rect;       // widget pixels
    double scale = 1;  // px per metre
    QPointF origin;    // pixel of the world origin
    QPointF map(double x, double y) const { return origin + QPointF(scale * x, scale * y); }
  };

  static std::size_t index(Run r) { return static_cast<std::size_t>(r); }
  static Track copyTrack(const SimResult& r);
  Pose poseAt(const Track& tr, double t) const;
  std::optional<Pose> restPose() const;
  void recomputeWorld();
  std::vector<Panel> panels(const QRectF& area) const;
  void fitPanel(Panel& pn) const;
  void paintScene(QPainter& p, const QRectF& area) const;
  void paintBackdrop(QPainter& p, const Panel& pn) const;
  void paintRig(QPainter& p, const Panel& pn, const Pose& pose, Run run, bool ghost) const;
  void paintTrace(QPainter& p, const Panel& pn, const Track& tr, Run run, bool ghost) const;
  void paintReadout(QPainter& p, const Panel& pn, const std::vector<Run>& runs) const;
  int readoutLines() const;
  void onTick();
  void syncControls();

  CraneParams crane_;
  std::array<Track, 2> runs_;
  QRectF world_;  // metres, y down; everything any frame draws fits inside
  double time_ = 0;
  double speed_ = 1;
  Arrangement arrangement_ = Arrangement::SideBySide;

  QTimer timer_;
  QElapsedTimer clock_;
  Canvas* canvas_ = nullptr;
  QToolButton* play_button_ = nullptr;
  QToolButton* rewind_button_ = nullptr;
  QSlider* slider_ = nullptr;
  QComboBox* speed_box_ = nullptr;
  QCheckBox* overlay_box_ = nullptr;
  QLabel* time_label_ = nullptr;
};

}  // namespace dualcrane
