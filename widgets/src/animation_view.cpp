// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/animation_view.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "dualcrane/linkage.hpp"
#include "rope_readout.hpp"
#include "theme.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

namespace {

constexpr std::array<double, 5> kSpeeds{0.25, 0.5, 1.0, 2.0, 4.0};
constexpr int kSliderStepsPerSecond = 1000;

// Trolleys are not part of the model, so their drawn size follows the rig; it never hides the
// spacing between them.
double trolleyWidth(const CraneParams& c) {
  return std::min(0.12 * c.rope_length, 0.45 * std::max(c.trolley_spacing, 1e-3));
}

// The block spans from A1A2 through P and as far again, so P sits at its centre; with b near 0
// it would be a line, so give it some body on the side P lies.
double blockDepth(const CraneParams& c) {
  const double minDepth = 0.3 * c.attachment_half_span;
  if (std::abs(2.0 * c.com_offset) >= minDepth) return 2.0 * c.com_offset;
  return c.com_offset < 0.0 ? -minDepth : minDepth;
}

double niceStep(double raw) {
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

int decimalsFor(double step) {
  return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
}

struct Geometry {
  QPointF hook1, hook2, a1, a2, p;
  std::array<QPointF, 4> block;
};

// Each rope at the pose's own length (it changes while hoisting), else the crane's.
template <class PoseT>
Geometry rigGeometry(const CraneParams& c, const PoseT& q) {
  const auto fixed = rope_lengths(c);
  const double l1 = q.l1 > 0 ? q.l1 : fixed[0], l2 = q.l2 > 0 ? q.l2 : fixed[1];
  Geometry g;
  g.hook1 = {q.x1, 0.0};
  g.hook2 = {q.x2, 0.0};
  g.a1 = {q.x1 + l1 * std::sin(q.th1), l1 * std::cos(q.th1)};
  g.a2 = {q.x2 + l2 * std::sin(q.th2), l2 * std::cos(q.th2)};
  g.p = {q.px, q.py};
  // Perpendicular to A1A2 on the side away from the trolleys (down when level).
  const QPointF n(-std::sin(q.th3), std::cos(q.th3));
  const double h = blockDepth(c);
  g.block = {g.a1, g.a2, g.a2 + h * n, g.a1 + h * n};
  return g;
}

QColor ghosted(QColor c, bool ghost) {
  if (ghost) c.setAlphaF(0.35f);
  return c;
}

}  // namespace

class AnimationView::Canvas : public QWidget {
 public:
  explicit Canvas(AnimationView* view) : QWidget(view), view_(view) {
    setMinimumSize(320, 200);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    view_->paintScene(p, QRectF(rect()));
  }

 private:
  AnimationView* view_;
};

AnimationView::AnimationView(QWidget* parent) : QWidget(parent) {
  canvas_ = new Canvas(this);

  play_button_ = new QToolButton(this);
  play_button_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  play_button_->setObjectName("playButton");
  rewind_button_ = new QToolButton(this);
  rewind_button_->setIcon(style()->standardIcon(QStyle::SP_MediaSkipBackward));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("timeSlider");
  speed_box_ = named<QComboBox>(this, "speedBox");
  for (double s : kSpeeds) speed_box_->addItem(QStringLiteral("%1×").arg(s), s);
  speed_box_->setCurrentIndex(2);
  overlay_box_ = named<QCheckBox>(this, "overlayBox");
  retranslate();
  time_label_ = named<QLabel>(this, "timeLabel");
  time_label_->setMinimumWidth(
      fontMetrics().horizontalAdvance(QStringLiteral("000.00 s / 000.00 s")));
  time_label_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);

  // The time slider has the whole width to itself: beside the buttons, between two docks on a
  // 1366×768 screen, it was left about 30 px.
  auto* bar = new QHBoxLayout;
  bar->addWidget(play_button_);
  bar->addWidget(rewind_button_);
  bar->addStretch(1);
  bar->addWidget(time_label_);
  bar->addWidget(speed_box_);
  bar->addWidget(overlay_box_);
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->addWidget(canvas_, 1);
  lay->addWidget(slider_);
  lay->addLayout(bar);

  // A precise timer keeps 0.25x playback from stuttering; time comes from the clock, not the
  // tick count, so a late tick never slows the animation down.
  timer_.setTimerType(Qt::PreciseTimer);
  timer_.setInterval(16);
  connect(&timer_, &QTimer::timeout, this, &AnimationView::onTick);
  connect(play_button_, &QToolButton::clicked, this, &AnimationView::togglePlay);
  connect(rewind_button_, &QToolButton::clicked, this, [this] { setTime(0.0); });
  connect(slider_, &QSlider::valueChanged, this,
          [this](int v) { setTime(static_cast<double>(v) / kSliderStepsPerSecond); });
  connect(speed_box_, &QComboBox::currentIndexChanged, this,
          [this](int i) { setSpeed(speed_box_->itemData(i).toDouble()); });
  connect(overlay_box_, &QCheckBox::toggled, this, [this](bool on) {
    setArrangement(on ? Arrangement::Overlaid : Arrangement::SideBySide);
  });

  recomputeWorld();
  syncControls();
}

AnimationView::~AnimationView() = default;

void AnimationView::setCrane(const CraneParams& p) {
  crane_ = p;
  recomputeWorld();
  canvas_->update();
}

AnimationView::Track AnimationView::copyTrack(const SimResult& r) {
  Track tr;
  tr.theta1_eq = r.equilibrium.theta1;
  tr.times.reserve(r.samples.size());
  tr.poses.reserve(r.samples.size());
  for (const SimSample& s : r.samples) {
    tr.times.push_back(s.t);
    tr.poses.push_back(
        {s.x1, s.x2, s.theta1, s.theta2, s.theta3, s.payload_x, s.payload_y, s.l1, s.l2});
  }
  for (const Pose& q : tr.poses) {
    tr.hoists = tr.hoists || q.l1 != tr.poses.front().l1 || q.l2 != tr.poses.front().l2;
  }
  return tr;
}

void AnimationView::setRuns(const SimResult* unshaped, const SimResult* shaped) {
  runs_[index(Run::Unshaped)] = unshaped ? copyTrack(*unshaped) : Track{};
  runs_[index(Run::Shaped)] = shaped ? copyTrack(*shaped) : Track{};
  recomputeWorld();
  const double t = std::clamp(time_, 0.0, duration());
  if (t != time_) {
    time_ = t;
    emit timeChanged(time_);
  }
  if (duration() <= 0.0) pause();
  syncControls();
  canvas_->update();
}

double AnimationView::duration() const {
  double d = 0.0;
  for (const Track& tr : runs_) {
    if (!tr.times.empty()) d = std::max(d, tr.times.back());
  }
  return d;
}

void AnimationView::setTime(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, duration());
  if (t == time_) return;
  time_ = t;
  syncControls();
  canvas_->update();
  emit timeChanged(time_);
}

void AnimationView::play() {
  if (duration() <= 0.0 || timer_.isActive()) return;
  if (time_ >= duration()) setTime(0.0);
  clock_.start();
  timer_.start();
  syncControls();
  emit playingChanged(true);
}

void AnimationView::pause() {
  if (!timer_.isActive()) return;
  timer_.stop();
  syncControls();
  emit playingChanged(false);
}

void AnimationView::togglePlay() {
  isPlaying() ? pause() : play();
}

void AnimationView::setSpeed(double factor) {
  if (!std::isfinite(factor)) return;
  factor = std::clamp(factor, kSpeeds.front(), kSpeeds.back());
  const auto nearest = std::min_element(kSpeeds.begin(), kSpeeds.end(), [&](double a, double b) {
    return std::abs(std::log(a / factor)) < std::abs(std::log(b / factor));
  });
  speed_ = *nearest;
  syncControls();
}

void AnimationView::setArrangement(Arrangement a) {
  if (a == arrangement_) return;
  arrangement_ = a;
  syncControls();
  canvas_->update();
}

void AnimationView::onTick() {
  const double dt = static_cast<double>(clock_.restart()) * 1e-3 * speed_;
  const double next = time_ + dt;
  if (next >= duration()) {
    setTime(duration());
    pause();
  } else {
    setTime(next);
  }
}

void AnimationView::syncControls() {
  const QSignalBlocker b1(slider_), b2(speed_box_), b3(overlay_box_);
  const double d = duration();
  slider_->setRange(0, static_cast<int>(std::lround(d * kSliderStepsPerSecond)));
  slider_->setSingleStep(kSliderStepsPerSecond / 100);
  slider_->setPageStep(kSliderStepsPerSecond);
  slider_->setValue(static_cast<int>(std::lround(time_ * kSliderStepsPerSecond)));
  slider_->setEnabled(d > 0.0);
  play_button_->setEnabled(d > 0.0);
  rewind_button_->setEnabled(d > 0.0);
  play_button_->setIcon(
      style()->standardIcon(isPlaying() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  play_button_->setText(isPlaying() ? tr("Pause") : tr("Play"));
  const auto it = std::find(kSpeeds.begin(), kSpeeds.end(), speed_);
  speed_box_->setCurrentIndex(static_cast<int>(it - kSpeeds.begin()));
  overlay_box_->setChecked(arrangement_ == Arrangement::Overlaid);
  time_label_->setText(QStringLiteral("%1 s / %2 s").arg(time_, 0, 'f', 2).arg(d, 0, 'f', 2));
}

AnimationView::Pose AnimationView::poseAt(const Track& tr, double t) const {
  if (tr.times.empty()) return {};
  if (t <= tr.times.front()) return tr.poses.front();
  if (t >= tr.times.back()) return tr.poses.back();
  const auto it = std::upper_bound(tr.times.begin(), tr.times.end(), t);
  const auto i = static_cast<std::size_t>(it - tr.times.begin());
  const double t0 = tr.times[i - 1], t1 = tr.times[i];
  const double u = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
  const Pose& a = tr.poses[i - 1];
  const Pose& b = tr.poses[i];
  auto mix = [u](double p, double q) { return p + u * (q - p); };
  return {mix(a.x1, b.x1), mix(a.x2, b.x2), mix(a.th1, b.th1), mix(a.th2, b.th2), mix(a.th3, b.th3),
          mix(a.px, b.px), mix(a.py, b.py), mix(a.l1, b.l1),   mix(a.l2, b.l2)};
}

// Without runs the rig is shown hanging at rest, so the parameters can be checked by eye. The
// pose is the core linkage's static equilibrium, so the picture and the physics share one rule.
std::optional<AnimationView::Pose> AnimationView::restPose() const {
  const CraneParams& c = crane_;
  if (!(c.rope_length > 0.0)) return std::nullopt;
  const Angles a = Linkage::equilibrium(c);
  if (!std::isfinite(a.theta1)) return std::nullopt;  // the ropes cannot reach: no assembly
  const Point pc = payload_centre(c, 0.0, c.trolley_spacing, a);
  const auto l = rope_lengths(c);
  return Pose{.x1 = 0,
              .x2 = c.trolley_spacing,
              .th1 = a.theta1,
              .th2 = a.theta2,
              .th3 = a.theta3,
              .px = pc.x,
              .py = pc.y,
              .l1 = l[0],
              .l2 = l[1]};
}

void AnimationView::recomputeWorld() {
  // QRectF::united ignores empty rects, so grow the bounds by hand.
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  auto add = [&](const QPointF& pt) {
    x0 = std::min(x0, pt.x());
    x1 = std::max(x1, pt.x());
    y0 = std::min(y0, pt.y());
    y1 = std::max(y1, pt.y());
  };
  auto addPose = [&](const Pose& q) {
    const Geometry g = rigGeometry(crane_, q);
    for (const QPointF& pt : g.block) add(pt);
    const double hw = 0.5 * trolleyWidth(crane_);
    add(g.hook1 - QPointF(hw, 0));
    add(g.hook2 + QPointF(hw, 0));
  };
  bool any = false;
  for (const Track& tr : runs_) {
    for (const Pose& q : tr.poses) addPose(q);
    any = any || !tr.poses.empty();
  }
  if (!any) {
    if (auto q = restPose()) addPose(*q);
  }
  if (!(x0 < x1) || !(y0 < y1) || !std::isfinite(x1 - x0 + y1 - y0)) {
    world_ = {};
    return;
  }
  QRectF box(QPointF(x0, y0), QPointF(x1, y1));
  const double tw = trolleyWidth(crane_);
  const double pad = 0.06 * std::max(box.width(), box.height());
  // Room above y = 0 for the trolleys and the rail girder, below the payload for the floor.
  box.setTop(std::min(box.top(), 0.0) - 0.9 * tw);
  box.setBottom(box.bottom() + std::max(pad, 0.25 * std::abs(blockDepth(crane_))));
  box.setLeft(box.left() - pad);
  box.setRight(box.right() + pad);
  world_ = box;
}

void AnimationView::fitPanel(Panel& pn) const {
  // Margins leave room for the title (top), the depth ruler (left) and the rail ruler (bottom).
  const double header = 10.0 + readoutLines() * (fontMetrics().height() + 2);
  const QRectF inner = pn.rect.adjusted(48, header, -14, -38);
  pn.scale =
      std::max(1e-6, std::min(inner.width() / world_.width(), inner.height() / world_.height()));
  pn.origin = inner.center() - pn.scale * world_.center();
}

std::vector<AnimationView::Panel> AnimationView::panels(const QRectF& area) const {
  const bool both = hasRun(Run::Unshaped) && hasRun(Run::Shaped);
  if (arrangement_ == Arrangement::Overlaid || !both || world_.isNull()) {
    Panel pn;
    pn.rect = area;
    if (!world_.isNull()) fitPanel(pn);
    return {pn};
  }
  // Side by side in whichever direction draws the rig larger.
  Panel l1, r1, t2, b2;
  l1.rect = QRectF(area.left(), area.top(), area.width() / 2, area.height());
  r1.rect = l1.rect.translated(area.width() / 2, 0);
  t2.rect = QRectF(area.left(), area.top(), area.width(), area.height() / 2);
  b2.rect = t2.rect.translated(0, area.height() / 2);
  for (Panel* pn : {&l1, &r1, &t2, &b2}) fitPanel(*pn);
  if (l1.scale >= t2.scale) return {l1, r1};
  return {t2, b2};
}

std::optional<QPointF> AnimationView::payloadPosition(Run r) const {
  const Track& tr = runs_[index(r)];
  if (tr.times.empty()) return std::nullopt;
  const std::vector<Panel> ps = panels(QRectF(canvas_->rect()));
  const Panel& pn = (ps.size() == 2 && r == Run::Shaped) ? ps[1] : ps[0];
  const Pose q = poseAt(tr, time_);
  return canvas_->mapTo(this, pn.map(q.px, q.py).toPoint());
}

QColor AnimationView::runColor(Run r) {
  return r == Run::Shaped ? theme::kShapedRig : theme::kUnshapedRig;
}

QColor AnimationView::payloadFill(Run r) {
  return r == Run::Shaped ? theme::kShapedFill : theme::kUnshapedFill;
}

void AnimationView::paintScene(QPainter& p, const QRectF& area) const {
  p.fillRect(area, theme::kSceneBack);
  if (world_.isNull()) {
    p.setPen(palette().color(QPalette::PlaceholderText));
    p.drawText(area, Qt::AlignCenter, tr("No valid crane geometry to draw"));
    return;
  }
  const std::vector<Panel> ps = panels(area);
  const bool anyRun = hasRun(Run::Unshaped) || hasRun(Run::Shaped);
  if (!anyRun) {
    paintBackdrop(p, ps[0]);
    if (auto q = restPose()) paintRig(p, ps[0], *q, Run::Shaped, false);
    p.setPen(palette().color(QPalette::PlaceholderText));
    p.drawText(ps[0].rect.adjusted(0, 4, 0, 0), Qt::AlignHCenter | Qt::AlignTop,
               tr("At rest — no simulation yet"));
    return;
  }
  if (ps.size() == 2) {
    const std::array<Run, 2> order{Run::Unshaped, Run::Shaped};
    for (std::size_t i = 0; i < 2; ++i) {
      const Track& tr = runs_[index(order[i])];
      paintBackdrop(p, ps[i]);
      paintTrace(p, ps[i], tr, order[i], false);
      paintRig(p, ps[i], poseAt(tr, time_), order[i], false);
      paintReadout(p, ps[i], {order[i]});
    }
    p.setPen(QPen(theme::kSceneRule, 1));
    if (ps[0].rect.top() == ps[1].rect.top()) {
      p.drawLine(QPointF(ps[1].rect.left(), area.top() + 6),
                 QPointF(ps[1].rect.left(), area.bottom() - 6));
    } else {
      p.drawLine(QPointF(area.left() + 6, ps[1].rect.top()),
                 QPointF(area.right() - 6, ps[1].rect.top()));
    }
    return;
  }
  const Panel& pn = ps[0];
  paintBackdrop(p, pn);
  std::vector<Run> shown;
  // The ghost goes first so the shaped run stays readable on top of it.
  for (Run r : {Run::Unshaped, Run::Shaped}) {
    if (!hasRun(r)) continue;
    const bool ghost = r == Run::Unshaped && hasRun(Run::Shaped);
    paintTrace(p, pn, runs_[index(r)], r, ghost);
    paintRig(p, pn, poseAt(runs_[index(r)], time_), r, ghost);
    shown.push_back(r);
  }
  paintReadout(p, pn, shown);
}

void AnimationView::paintBackdrop(QPainter& p, const Panel& pn) const {
  p.save();
  p.setClipRect(pn.rect);
  const double tw = trolleyWidth(crane_);
  const double left = world_.left(), right = world_.right();
  const QFont small = [&] {
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.85);
    return f;
  }();
  p.setFont(small);
  const QFontMetricsF fm(small);

  // Floor below the lowest payload excursion, hatched.
  const QPointF g0 = pn.map(left, world_.bottom());
  const QPointF g1 = pn.map(right, world_.bottom());
  p.setPen(QPen(theme::kRail, 1.5));
  p.drawLine(g0, g1);
  p.setPen(QPen(theme::kRailShadow, 1));
  for (double x = g0.x(); x < g1.x(); x += 9.0)
    p.drawLine(QPointF(x, g0.y() + 1), QPointF(x - 6, g0.y() + 7));

  // Rail girder just above the trolleys.
  const double gTop = -0.85 * tw, gBot = -0.45 * tw - 0.07 * tw;
  const QRectF girder(pn.map(left, gTop), pn.map(right, gBot));
  p.fillRect(girder, theme::kSteel);
  p.setPen(QPen(theme::kSteelDark, 1));
  p.drawLine(girder.bottomLeft(), girder.bottomRight());

  // Rail ruler in metres along the floor, from the same origin as x1.
  const double step = niceStep(70.0 / pn.scale);
  const int dec = decimalsFor(step);
  p.setPen(QPen(theme::kSteelText, 1));
  for (double x = std::ceil(left / step) * step; x <= right + 1e-9; x += step) {
    const QPointF a = pn.map(x, world_.bottom());
    p.drawLine(a, a + QPointF(0, 5));
    const QString s = QString::number(std::abs(x) < 1e-12 ? 0.0 : x, 'f', dec);
    p.drawText(QRectF(a.x() - 30, a.y() + 7, 60, fm.height()), Qt::AlignHCenter | Qt::AlignTop, s);
  }
  const QPointF lastTick = pn.map(right, world_.bottom());
  p.drawText(QRectF(lastTick.x() - 40, lastTick.y() + 7 + fm.height(), 40, fm.height()),
             Qt::AlignRight | Qt::AlignTop, tr("x [m]"));

  // Depth ruler: metres below the rope anchors.
  const QPointF y0 = pn.map(left, 0.0);
  const QPointF y1 = pn.map(left, world_.bottom());
  p.drawLine(y0 - QPointF(4, 0), QPointF(y1.x() - 4, y1.y()));
  for (double y = 0.0; y <= world_.bottom() + 1e-9; y += step) {
    const QPointF a = pn.map(left, y) - QPointF(4, 0);
    p.drawLine(a, a - QPointF(5, 0));
    p.drawText(QRectF(a.x() - 46, a.y() - fm.height() / 2, 39, fm.height()),
               Qt::AlignRight | Qt::AlignVCenter, QString::number(y, 'f', dec));
  }
  p.drawText(QRectF(y0.x() - 46, y0.y() - 2.2 * fm.height(), 44, fm.height()),
             Qt::AlignRight | Qt::AlignVCenter, tr("y [m]"));
  p.restore();
}

void AnimationView::paintTrace(QPainter& p, const Panel& pn, const Track& tr, Run run,
                               bool ghost) const {
  if (tr.poses.size() < 2) return;
  QPainterPath path(pn.map(tr.poses.front().px, tr.poses.front().py));
  // Every few samples is plenty at screen resolution and keeps painting cheap at 60 Hz.
  const std::size_t stride = std::max<std::size_t>(1, tr.poses.size() / 800);
  for (std::size_t i = stride; i < tr.poses.size(); i += stride) {
    path.lineTo(pn.map(tr.poses[i].px, tr.poses[i].py));
  }
  path.lineTo(pn.map(tr.poses.back().px, tr.poses.back().py));
  QColor c = runColor(run);
  c.setAlphaF(ghost ? 0.18f : 0.35f);
  p.save();
  p.setClipRect(pn.rect);
  p.setPen(QPen(c, 1, Qt::DashLine));
  p.setBrush(Qt::NoBrush);
  p.drawPath(path);
  p.restore();
}

void AnimationView::paintRig(QPainter& p, const Panel& pn, const Pose& pose, Run run,
                             bool ghost) const {
  p.save();
  p.setClipRect(pn.rect);
  const Geometry g = rigGeometry(crane_, pose);
  const QColor line = ghosted(runColor(run), ghost);
  const QColor fill = ghosted(payloadFill(run), ghost);
  const double tw = trolleyWidth(crane_);
  const double px = pn.scale;

  // Trolleys: a body under the girder on two wheels, the rope anchor at the body's bottom.
  for (const QPointF& hook : {g.hook1, g.hook2}) {
    const QRectF body(pn.map(hook.x() - tw / 2, -0.45 * tw), pn.map(hook.x() + tw / 2, 0.0));
    p.setPen(QPen(ghosted(theme::kTrolleyEdge, ghost), 1.2));
    p.setBrush(ghosted(theme::kTrolleyBody, ghost));
    p.drawRoundedRect(body, 2, 2);
    const double r = std::max(2.0, 0.07 * tw * px);
    p.setBrush(ghosted(theme::kSteelDark, ghost));
    for (double fx : {0.25, 0.75}) {
      const QPointF c(body.left() + fx * body.width(), body.top());
      p.drawEllipse(c, r, r);
    }
  }

  // Ropes.
  p.setPen(QPen(ghosted(theme::kRope, ghost), std::clamp(0.01 * tw * px, 1.2, 2.5)));
  p.drawLine(pn.map(g.hook1.x(), g.hook1.y()), pn.map(g.a1.x(), g.a1.y()));
  p.drawLine(pn.map(g.hook2.x(), g.hook2.y()), pn.map(g.a2.x(), g.a2.y()));

  // Payload block with A1, A2 on its top edge.
  QPolygonF block;
  for (const QPointF& c : g.block) block << pn.map(c.x(), c.y());
  p.setPen(QPen(line, 1.6));
  p.setBrush(fill);
  p.drawPolygon(block);

  // Attachment points and the centre-of-mass symbol (quartered disc).
  const double ra = std::clamp(0.08 * crane_.attachment_half_span * px, 2.5, 5.0);
  p.setBrush(ghosted(Qt::white, ghost));
  p.setPen(QPen(line, 1.3));
  for (const QPointF& a : {g.a1, g.a2}) p.drawEllipse(pn.map(a.x(), a.y()), ra, ra);
  const QPointF pc = pn.map(g.p.x(), g.p.y());
  const double rp = ra + 1.5;
  const QRectF disc(pc - QPointF(rp, rp), pc + QPointF(rp, rp));
  p.setBrush(ghosted(Qt::white, ghost));
  p.drawEllipse(disc);
  p.setBrush(line);
  p.setPen(Qt::NoPen);
  p.drawPie(disc, 0 * 16, 90 * 16);
  p.drawPie(disc, 180 * 16, 90 * 16);

  if (!ghost && px * crane_.attachment_half_span > 18.0) {
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.8);
    p.setFont(f);
    p.setPen(theme::kInk);
    const QPointF up(0, -ra - 3);
    p.drawText(pn.map(g.a1.x(), g.a1.y()) + up + QPointF(-16, 0), QStringLiteral("A1"));
    p.drawText(pn.map(g.a2.x(), g.a2.y()) + up + QPointF(4, 0), QStringLiteral("A2"));
    p.drawText(pc + QPointF(rp + 3, 4), QStringLiteral("P"));
  }
  p.restore();
}

// The readout's lines above the rig: a run's angles, and its ropes when they change; both runs'
// in one panel when overlaid.
int AnimationView::readoutLines() const {
  const bool both = hasRun(Run::Unshaped) && hasRun(Run::Shaped);
  const bool hoists = runs_[0].hoists || runs_[1].hoists;
  return (arrangement_ == Arrangement::Overlaid && both ? 2 : 1) * (hoists ? 2 : 1);
}

QString AnimationView::ropeText(Run r) const {
  const Track& track = runs_[index(r)];
  if (track.poses.empty() || !track.hoists) return {};
  const Pose q = poseAt(track, time_);
  const Pose& q0 = track.poses.front();
  return rope_readout_text(1, q.l1, q0.l1) + QStringLiteral("   ") +
         rope_readout_text(2, q.l2, q0.l2);
}

void AnimationView::paintReadout(QPainter& p, const Panel& pn, const std::vector<Run>& runs) const {
  p.save();
  p.setClipRect(pn.rect);
  QFont bold = font();
  bold.setBold(true);
  QFont normal = font();
  const QFontMetricsF fm(normal);
  double y = pn.rect.top() + 4;
  const bool overlay = runs.size() > 1;
  for (Run r : runs) {
    const Track& track = runs_[index(r)];
    const Pose q = poseAt(track, time_);
    const double dth1 = (q.th1 - track.theta1_eq) * 180.0 / std::numbers::pi;
    const double th3 = q.th3 * 180.0 / std::numbers::pi;
    QString name = r == Run::Shaped ? tr("Shaped") : tr("Unshaped");
    if (overlay && r == Run::Unshaped) name += tr(" (ghost)");
    const QString vals =
        QStringLiteral("θ1−θ1d %1°   θ3 %2°").arg(dth1, 6, 'f', 2).arg(th3, 6, 'f', 2);
    p.setPen(runColor(r));
    p.setFont(bold);
    const double left = pn.rect.left() + std::min(52.0, 0.06 * pn.rect.width());
    const double nameW = QFontMetricsF(bold).horizontalAdvance(name);
    p.drawText(QRectF(left, y, nameW + 2, fm.height()), Qt::AlignLeft | Qt::AlignVCenter, name);
    p.setFont(normal);
    p.setPen(theme::kInk);
    // Narrow panels lose the numbers before the run's name.
    const double room = pn.rect.right() - 6 - (left + nameW + 10);
    p.drawText(QRectF(left + nameW + 10, y, std::max(0.0, room), fm.height()),
               Qt::AlignLeft | Qt::AlignVCenter, fm.elidedText(vals, Qt::ElideRight, room));
    y += fm.height() + 2;
    const QString ropes = ropeText(r);
    if (!ropes.isEmpty()) {
      const double width = pn.rect.right() - 6 - left;
      p.drawText(QRectF(left, y, std::max(0.0, width), fm.height()),
                 Qt::AlignLeft | Qt::AlignVCenter, fm.elidedText(ropes, Qt::ElideRight, width));
      y += fm.height() + 2;
    }
  }
  p.restore();
}

void AnimationView::retranslate() {
  rewind_button_->setToolTip(tr("Back to the start"));
  speed_box_->setToolTip(tr("Playback speed"));
  overlay_box_->setText(tr("Overlay"));
  overlay_box_->setToolTip(tr("Draw both runs in one view: shaped solid, unshaped as a ghost"));
}

void AnimationView::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) {
    retranslate();
    play_button_->setText(isPlaying() ? tr("Pause") : tr("Play"));
    canvas_->update();  // its own words: the run names, the axis units
  }
  QWidget::changeEvent(e);
}

}  // namespace dualcrane
