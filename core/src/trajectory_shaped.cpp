// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include "dualcrane/shaper.hpp"
#include "range_messages.hpp"

namespace dualcrane {
namespace {

// Evaluates the convolution term by term instead of sampling it, so derivatives are exact and an
// ODE solver can stop precisely at every shifted corner.
class Shaped final : public Trajectory {
 public:
  // Every impulse time, and every base breakpoint shifted by every impulse time.
  Shaped(TrajectoryPtr base, Shaper s) : base_(std::move(base)), shaper_(std::move(s)) {
    const std::span<const double> base_points = base_->breakpoints();
    std::vector<double> out;
    out.reserve(shaper_.impulses.size() * (base_points.size() + 1));
    for (const auto& imp : shaper_.impulses) {
      out.push_back(imp.time);
      for (double b : base_points) out.push_back(b + imp.time);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end(),
                          [](double p, double q) { return std::abs(p - q) <= 1e-12; }),
              out.end());
    set_breakpoints(std::move(out));
  }

  double position(double t) const override {
    double x = 0;
    for (const auto& imp : shaper_.impulses) x += imp.amplitude * base_->position(t - imp.time);
    return x;
  }
  double velocity(double t) const override {
    double v = 0;
    for (const auto& imp : shaper_.impulses) v += imp.amplitude * base_->velocity(t - imp.time);
    return v;
  }
  double acceleration(double t) const override {
    double a = 0;
    for (const auto& imp : shaper_.impulses) a += imp.amplitude * base_->acceleration(t - imp.time);
    return a;
  }
  // One base evaluation per impulse for all three quantities, summed in the same order as
  // the three functions above, so the values are theirs to the last bit.
  Kinematics state(double t) const override {
    Kinematics k;
    for (const auto& imp : shaper_.impulses) {
      const Kinematics b = base_->state(t - imp.time);
      k.x += imp.amplitude * b.x;
      k.v += imp.amplitude * b.v;
      k.a += imp.amplitude * b.a;
    }
    return k;
  }
  double duration() const override { return base_->duration() + shaper_.duration(); }
  // |v(t)| <= sum_i |A_i| |v_base(t - t_i)|, so once t - t_i is past the base's bound for
  // speed / sum |A_i| for every impulse, the shaped motion is below speed.
  double stopped_after(double speed) const override {
    double sum = 0;
    for (const auto& imp : shaper_.impulses) sum += std::abs(imp.amplitude);
    if (sum == 0) return 0.0;
    const double last = shaper_.impulses.back().time;  // sorted (make_shaped)
    return std::min(duration(), last + base_->stopped_after(speed / sum));
  }
  double final_position() const override {
    double sum = 0;
    for (const auto& imp : shaper_.impulses) sum += imp.amplitude;
    return sum * base_->final_position();
  }
  std::string describe() const override {
    std::string s = std::string(to_string(shaper_.type)) + "-shaped " + base_->describe() + " [";
    for (std::size_t i = 0; i < shaper_.impulses.size(); ++i)
      s += (i ? ", " : "") + range_messages::number_text(shaper_.impulses[i].amplitude) + " @ " +
           range_messages::number_text(shaper_.impulses[i].time) + " s";
    return s + "]";
  }

 private:
  TrajectoryPtr base_;
  Shaper shaper_;
};

}  // namespace

TrajectoryPtr make_shaped(TrajectoryPtr base, const Shaper& s) {
  if (!base) throw std::invalid_argument("make_shaped: no base trajectory");
  for (std::size_t i = 0; i < s.impulses.size(); ++i) {
    const double t = s.impulses[i].time;
    if (!std::isfinite(t) || t < 0 || (i > 0 && t < s.impulses[i - 1].time))
      throw std::invalid_argument("make_shaped: impulse times must be finite, >= 0 and sorted");
  }
  return std::make_shared<Shaped>(std::move(base), s);
}

}  // namespace dualcrane
