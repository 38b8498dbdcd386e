// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/swing_track.hpp"

namespace dualcrane::drivers::detail {

void SwingTrack::add(double t_s, double theta_deg) {
  raw_.push_back(theta_deg);
  raw_sum_ += theta_deg;
  if (raw_.size() > kAverage) {
    raw_sum_ -= raw_.front();
    raw_.pop_front();
  }
  const double mean = raw_sum_ / static_cast<double>(raw_.size());
  const double from = t_s - kSwingWindow_s;
  times_.push_back(t_s);
  while (times_.front() < from) times_.pop_front();
  // Each queue keeps only readings that can still become the window's extreme.
  while (!lo_.empty() && lo_.back().second >= mean) lo_.pop_back();
  while (!hi_.empty() && hi_.back().second <= mean) hi_.pop_back();
  lo_.emplace_back(t_s, mean);
  hi_.emplace_back(t_s, mean);
  while (lo_.front().first < from) lo_.pop_front();
  while (hi_.front().first < from) hi_.pop_front();
}

std::optional<SwingWindow> SwingTrack::window() const {
  if (times_.empty()) return std::nullopt;
  return SwingWindow{lo_.front().second, hi_.front().second, times_.back() - times_.front()};
}

}  // namespace dualcrane::drivers::detail
