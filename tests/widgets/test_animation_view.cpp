// SPDX-License-Identifier: GPL-3.0-or-later
#include <QCheckBox>
#include <QElapsedTimer>
#include <QImage>
#include <QSignalSpy>
#include <QSlider>
#include <QtTest>
#include <cmath>

#include "dualcrane/periods.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/simulation.hpp"
#include "dualcrane/trajectory.hpp"
#include "dualcrane/widgets/animation_view.hpp"

using dualcrane::AnimationView;

namespace {

// Centroid of the pixels painted exactly in `c`; (-1, -1) when there are none.
QPointF centroidOf(const QImage& img, const QColor& c, int* count = nullptr) {
  double sx = 0, sy = 0;
  int n = 0;
  const QRgb want = c.rgb();
  for (int y = 0; y < img.height(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
    for (int x = 0; x < img.width(); ++x) {
      if ((line[x] | 0xff000000u) == want && qAlpha(line[x]) == 255) {
        sx += x;
        sy += y;
        ++n;
      }
    }
  }
  if (count) *count = n;
  return n ? QPointF(sx / n, sy / n) : QPointF(-1, -1);
}

QImage shot(AnimationView& v) {
  return v.grab().toImage().convertToFormat(QImage::Format_ARGB32);
}

}  // namespace

class TestAnimationView : public QObject {
  Q_OBJECT

  dualcrane::CraneParams crane_;  // the paper's simulation case
  dualcrane::SimResult unshaped_, shaped_;

  // `v` showing the paper's crane and both runs.
  void showRuns(AnimationView& v) const {
    v.setCrane(crane_);
    v.setRuns(&unshaped_, &shaped_);
  }

 private slots:
  void initTestCase() {
    dualcrane::SimOptions opt;
    opt.duration = 20.0;
    opt.output_step = 0.02;
    const auto ref = dualcrane::make_exponential(10.0, 0.08);
    const double period = dualcrane::period(crane_, dualcrane::PeriodModel::Linearized);
    const auto shaped =
        dualcrane::make_shaped(ref, dualcrane::design_shaper(dualcrane::ShaperType::ZVD, period));
    unshaped_ = dualcrane::simulate(crane_, *ref, *ref, opt);
    shaped_ = dualcrane::simulate(crane_, *shaped, *shaped, opt);
    QVERIFY(unshaped_.samples.size() > 100);
  }

  void drawsTheRigAtRestWithoutRuns() {
    AnimationView v;
    v.resize(900, 500);
    v.setCrane(crane_);
    int n = 0;
    centroidOf(shot(v), AnimationView::payloadFill(AnimationView::Run::Shaped), &n);
    QVERIFY2(n > 200, "the payload block is not drawn");
    QCOMPARE(v.duration(), 0.0);
  }

  void scrubbingMovesThePayloadTheWayTheTrolleysGo() {
    AnimationView v;
    v.resize(1000, 520);
    showRuns(v);
    QCOMPARE(v.duration(), 20.0);

    v.setTime(0.0);
    const QImage a = shot(v);
    v.setTime(12.0);
    const QImage b = shot(v);
    QVERIFY(a != b);

    for (auto run : {AnimationView::Run::Shaped, AnimationView::Run::Unshaped}) {
      v.setTime(0.0);
      const QPointF c0 = centroidOf(shot(v), AnimationView::payloadFill(run));
      const QPointF p0 = *v.payloadPosition(run);
      v.setTime(12.0);
      const QPointF c1 = centroidOf(shot(v), AnimationView::payloadFill(run));
      const QPointF p1 = *v.payloadPosition(run);
      // The drawn block sits where the model puts the centre of mass...
      QVERIFY2(QLineF(c0, p0).length() < 6.0,
               qPrintable(QStringLiteral("t=0 off by %1 px").arg(QLineF(c0, p0).length())));
      QVERIFY2(QLineF(c1, p1).length() < 6.0,
               qPrintable(QStringLiteral("t=12 off by %1 px").arg(QLineF(c1, p1).length())));
      // ...and after a 10 m move in +x it has travelled right, by most of the 10 m.
      const double metres = shaped_.samples[600].payload_x - shaped_.samples[0].payload_x;
      QVERIFY(metres > 9.0);
      QVERIFY2(c1.x() - c0.x() > 100.0, "the payload did not move right on screen");
    }
    // Same scale in both panels: the two payloads moved by nearly the same number of pixels.
    v.setTime(0.0);
    const double u0 = v.payloadPosition(AnimationView::Run::Unshaped)->x();
    const double s0 = v.payloadPosition(AnimationView::Run::Shaped)->x();
    v.setTime(20.0);
    const double du = v.payloadPosition(AnimationView::Run::Unshaped)->x() - u0;
    const double ds = v.payloadPosition(AnimationView::Run::Shaped)->x() - s0;
    QVERIFY(std::abs(du - ds) < 0.1 * ds);
  }

  void setTimeClampsAndSignals() {
    AnimationView v;
    showRuns(v);
    QSignalSpy spy(&v, &AnimationView::timeChanged);
    v.setTime(5.0);
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.takeFirst().at(0).toDouble(), 5.0);
    v.setTime(1e6);
    QCOMPARE(v.time(), v.duration());
    v.setTime(-3);
    QCOMPARE(v.time(), 0.0);
    auto* slider = v.findChild<QSlider*>("timeSlider");
    QVERIFY(slider);
    slider->setValue(7500);
    QCOMPARE(v.time(), 7.5);
  }

  void overlayDrawsTheUnshapedRunAsAGhost() {
    AnimationView v;
    v.resize(1000, 520);
    showRuns(v);
    v.setTime(6.0);
    int solid = 0, ghost = 0, shaped = 0;
    centroidOf(shot(v), AnimationView::payloadFill(AnimationView::Run::Unshaped), &solid);
    v.findChild<QCheckBox*>("overlayBox")->setChecked(true);
    QCOMPARE(v.arrangement(), AnimationView::Arrangement::Overlaid);
    const QImage img = shot(v);
    centroidOf(img, AnimationView::payloadFill(AnimationView::Run::Unshaped), &ghost);
    centroidOf(img, AnimationView::payloadFill(AnimationView::Run::Shaped), &shaped);
    QVERIFY(solid > 200);
    QCOMPARE(ghost, 0);  // translucent: never the opaque colour
    QVERIFY(shaped > 200);
    // Both payloads are now drawn in one panel, at the same scale.
    const QPointF pu = *v.payloadPosition(AnimationView::Run::Unshaped);
    const QPointF ps = *v.payloadPosition(AnimationView::Run::Shaped);
    QVERIFY(std::abs(pu.x() - ps.x()) < 300);
  }

  void playAdvancesAtTheChosenSpeedAndStopsAtTheEnd() {
    AnimationView v;
    showRuns(v);
    v.setSpeed(3.0);  // snaps to the offered 2x or 4x
    QVERIFY(v.speed() == 2.0 || v.speed() == 4.0);
    v.setSpeed(4.0);
    QElapsedTimer clock;
    clock.start();
    v.play();
    QVERIFY(v.isPlaying());
    QTest::qWait(600);
    v.pause();
    const double real = static_cast<double>(clock.elapsed()) * 1e-3;
    QVERIFY2(v.time() > 1.5 * real,
             qPrintable(QStringLiteral("%1 s of animation in %2 s").arg(v.time()).arg(real)));
    QVERIFY(v.time() <= 4.0 * real + 0.05);

    v.setTime(v.duration() - 0.3);
    v.play();
    QTRY_VERIFY_WITH_TIMEOUT(!v.isPlaying(), 3000);
    QCOMPARE(v.time(), v.duration());
    v.play();  // from the end: restarts at 0
    QVERIFY(v.time() < 0.5);
    v.pause();
  }

  void copiesTheRuns() {
    AnimationView v;
    v.resize(800, 400);
    v.setCrane(crane_);
    {
      dualcrane::SimResult tmp = shaped_;
      v.setRuns(nullptr, &tmp);
    }
    v.setTime(10.0);
    QVERIFY(v.hasRun(AnimationView::Run::Shaped));
    QVERIFY(!v.hasRun(AnimationView::Run::Unshaped));
    QVERIFY(!v.payloadPosition(AnimationView::Run::Unshaped));
    int n = 0;
    centroidOf(shot(v), AnimationView::payloadFill(AnimationView::Run::Shaped), &n);
    QVERIFY(n > 100);
  }
};

QTEST_MAIN(TestAnimationView)
#include "test_animation_view.moc"
