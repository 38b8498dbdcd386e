// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/identify.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <unsupported/Eigen/NonLinearOptimization>

#include "dualcrane/angles.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/simulation.hpp"

namespace dualcrane {
namespace {

// The caution both ways: structured for the studio, in words for the CLI.
void warn(SwingIdentification& r, SwingCaution kind, double value, std::string text) {
  r.cautions.push_back({kind, value});
  r.warnings.push_back(std::move(text));
}

// Zero crossings count only once the signal has gone beyond this many noise standard
// deviations on the other side: a noise spike near the mean level is then never a crossing
// (at 5 sigma one in ~3 million samples would be).
constexpr double kHysteresisSigmas = 5.0;
// The fit's residual counts as unmodelled motion above this many noise standard deviations
// and this fraction of the amplitude (a noise-free record still leaves the nonlinear swing's
// harmonics, well under 1 %).
constexpr double kUnmodelledResidual = 3.0;
constexpr double kUnmodelledFraction = 0.01;
// Fewer readings than this are no record of a swing (the fit alone has 5 parameters).
constexpr std::size_t kMinReadings = 20;

struct Series {
  std::vector<double> t, y;
};

double mean_of(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// Standard deviation of white measurement noise from second differences, which cancel a
// smooth swing (a 1-deg swing at 1 rad/s sampled at 100 Hz leaves 1e-4 deg) but not noise
// (variance 6 sigma^2). Median-based so a few outliers or steps do not inflate it.
double noise_sigma(const std::vector<double>& y) {
  if (y.size() < 3) return 0;
  std::vector<double> d(y.size() - 2);
  for (std::size_t k = 1; k + 1 < y.size(); ++k)
    d[k - 1] = std::abs(y[k + 1] - 2 * y[k] + y[k - 1]);
  auto mid = d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2);
  std::nth_element(d.begin(), mid, d.end());
  return 1.4826 * *mid / std::sqrt(6.0);
}

struct Crossing {
  double t;
  bool up;
};

// Zero crossings of y - level with hysteresis h. The crossing time is the root of a straight
// line fitted to the samples between the last one beyond -h and the first one beyond +h (for
// an upward crossing): noise in the band averages out rather than picking one noisy sample.
std::vector<Crossing> zero_crossings(const Series& s, double level, double h) {
  std::vector<Crossing> out;
  int state = 0;             // -1 below -h, +1 above +h, 0 not yet known
  std::size_t last_out = 0;  // last sample beyond h on the current side
  for (std::size_t k = 0; k < s.y.size(); ++k) {
    const double v = s.y[k] - level;
    const int side = v > h ? 1 : (v < -h ? -1 : 0);
    if (side == 0) continue;
    if (state != 0 && side != state) {
      // Line fit over [last_out, k].
      double st = 0, sy = 0, stt = 0, sty = 0;
      const double tref = s.t[last_out];
      const double n = static_cast<double>(k - last_out + 1);
      for (std::size_t i = last_out; i <= k; ++i) {
        const double tt = s.t[i] - tref, yy = s.y[i] - level;
        st += tt;
        sy += yy;
        stt += tt * tt;
        sty += tt * yy;
      }
      const double den = n * stt - st * st;
      const double slope = (n * sty - st * sy) / den;
      const double icpt = (sy - slope * st) / n;
      double tc = tref - icpt / slope;
      if (!std::isfinite(tc) || slope * side <= 0) tc = 0.5 * (s.t[last_out] + s.t[k]);
      tc = std::clamp(tc, s.t[last_out], s.t[k]);
      out.push_back({tc, side > 0});
    }
    state = side;
    last_out = k;
  }
  return out;
}

// Amplitude of one half cycle between two crossings: least-squares projection of y - level
// on sin(pi (t - ta) / (tb - ta)), which uses every sample (the largest sample would be biased
// upwards by the noise).
double half_cycle_amplitude(const Series& s, double level, double ta, double tb) {
  const auto b = std::lower_bound(s.t.begin(), s.t.end(), ta);
  const auto e = std::upper_bound(s.t.begin(), s.t.end(), tb);
  double num = 0, den = 0;
  for (auto it = b; it != e; ++it) {
    const std::size_t i = static_cast<std::size_t>(it - s.t.begin());
    const double w = std::sin(std::numbers::pi * (s.t[i] - ta) / (tb - ta));
    num += w * (s.y[i] - level);
    den += w * w;
  }
  return den > 0 ? num / den : 0.0;
}

// The damped cosine of SwingModel as a least-squares problem for Eigen's Levenberg-Marquardt,
// x = (c, s, wd, p, q), residual = model - y.
struct DampedCosineFit {
  using Scalar = double;
  const Series& data;
  double t0;
  int values() const { return static_cast<int>(data.t.size()); }
  int inputs() const { return 5; }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    for (Eigen::Index i = 0; i < f.size(); ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      const double tau = data.t[k] - t0;
      const double e = std::exp(-x[1] * tau);
      f[i] = x[0] + e * (x[3] * std::cos(x[2] * tau) + x[4] * std::sin(x[2] * tau)) - data.y[k];
    }
    return 0;
  }
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& j) const {
    for (Eigen::Index i = 0; i < j.rows(); ++i) {
      const double tau = data.t[static_cast<std::size_t>(i)] - t0;
      const double e = std::exp(-x[1] * tau);
      const double co = std::cos(x[2] * tau), si = std::sin(x[2] * tau);
      j(i, 0) = 1;
      j(i, 1) = -tau * e * (x[3] * co + x[4] * si);
      j(i, 2) = tau * e * (-x[3] * si + x[4] * co);
      j(i, 3) = e * co;
      j(i, 4) = e * si;
    }
    return 0;
  }
};

// c, p, q by linear least squares for fixed s and wd: the fit's start from the crossings.
Eigen::Vector3d linear_start(const Series& d, double t0, double s, double wd) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(d.t.size()), 3);
  Eigen::VectorXd b(a.rows());
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const double tau = d.t[k] - t0, e = std::exp(-s * tau);
    a(i, 0) = 1;
    a(i, 1) = e * std::cos(wd * tau);
    a(i, 2) = e * std::sin(wd * tau);
    b[i] = d.y[k];
  }
  const Eigen::Matrix3d ata = a.transpose() * a;
  const Eigen::Vector3d atb = a.transpose() * b;
  const Eigen::Vector3d cpq = ata.ldlt().solve(atb);
  return cpq;
}

std::string seconds(double v) {
  return figure_text(v, 4) + " s";
}

// need_s NaN: the period is not known yet, so the need is said in periods.
[[noreturn]] void too_short(const std::string& field, double need_s, double have_s,
                            const std::string& why) {
  const std::string need = std::isnan(need_s) ? figure_text(kMinWindowPeriods, 2) + " swing periods"
                                              : figure_text(std::ceil(need_s), 4) + " s";
  throw InputError(field, "record at least " + need + " of free swing after the move: " + why +
                              " (the window holds " + seconds(have_s) + ")");
}

[[noreturn]] void too_little_swing(const std::string& field, const std::string& detail) {
  throw InputError(field, "too little swing for the noise (" + detail +
                              "): use a longer or faster test move / calibrate --distance");
}

// The window within the series, checked with the options; returns its span [s].
double set_window(const std::vector<double>& t_s, const std::vector<double>& y_deg,
                  const IdentifyOptions& o, const std::string& field, SwingIdentification& r) {
  if (t_s.size() != y_deg.size())
    throw InputError(field, "the angle series has " + std::to_string(y_deg.size()) +
                                " values for " + std::to_string(t_s.size()) + " times");
  if (t_s.empty()) throw InputError(field, "the record has no rows: record a free swing");
  const double t_first = t_s.front(), t_last = t_s.back();
  const std::string range = bounds_text(t_first, true, t_last, true, "s");
  for (double b : {o.window_start_s, o.window_end_s}) {
    if (!std::isnan(b) && !(b >= t_first && b <= t_last))
      throw InputError(o.window_field, out_of_range_text(o.window_field, b, "s", range));
  }
  if (!(o.noise_floor_deg >= 0))
    throw InputError("noise_floor_deg", out_of_range_text("noise_floor_deg", o.noise_floor_deg,
                                                          "deg", "value >= 0 deg"));
  r.window_start_s = std::isnan(o.window_start_s) ? t_first : o.window_start_s;
  r.window_end_s = std::isnan(o.window_end_s) ? t_last : o.window_end_s;
  if (!(r.window_end_s > r.window_start_s))
    throw InputError(o.window_field, o.window_field + " = " + number_text(r.window_start_s) + ":" +
                                         number_text(r.window_end_s) +
                                         " is empty (allowed: start < end, within " + range + ")");
  return r.window_end_s - r.window_start_s;
}

// The window's readings, rows without one skipped (and counted, up to kMaxMissingFraction).
Series window_readings(const std::vector<double>& t_s, const std::vector<double>& y_deg,
                       double span, const std::string& field, SwingIdentification& r) {
  Series d;
  std::size_t rows = 0;
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    if (t_s[k] < r.window_start_s || t_s[k] > r.window_end_s) continue;
    ++rows;
    if (std::isnan(y_deg[k])) continue;
    d.t.push_back(t_s[k]);
    d.y.push_back(y_deg[k]);
  }
  r.skipped_rows = rows - d.t.size();
  if (static_cast<double>(r.skipped_rows) > kMaxMissingFraction * static_cast<double>(rows)) {
    throw InputError(field, std::to_string(r.skipped_rows) + " of the " + std::to_string(rows) +
                                " rows in the window have no angle reading (allowed: at most " +
                                figure_text(100 * kMaxMissingFraction, 3) +
                                " %): check the sensor's connection and read-out");
  }
  if (r.skipped_rows > 0)
    warn(r, SwingCaution::SkippedRows, static_cast<double>(r.skipped_rows),
         std::to_string(r.skipped_rows) + " rows without an angle reading skipped");
  r.samples = d.t.size();
  if (r.samples < kMinReadings)
    too_short(field, NAN, span, "the window has only " + std::to_string(r.samples) + " readings");
  return d;
}

// Is there a swing at all? An amplitude from the signal's spread (a sinusoid's is sqrt(2)
// times its RMS) against the noise; the fit repeats the test with its own figures. Returns the
// noise's standard deviation [deg].
double require_swing(const Series& d, double level, const IdentifyOptions& o,
                     const std::string& field) {
  double var = 0;
  for (double v : d.y) var += (v - level) * (v - level);
  const double spread_amp = std::sqrt(2 * var / static_cast<double>(d.y.size()));
  const double sigma = noise_sigma(d.y);
  if (spread_amp < kMinSignalToNoise * sigma || spread_amp < o.noise_floor_deg) {
    too_little_swing(field, "the angle varies by about +-" + figure_text(spread_amp, 3) +
                                " deg, the sensor noise is " + figure_text(sigma, 3) + " deg rms");
  }
  return sigma;
}

// The cross-check's period: the mean spacing of same-direction crossings, and its standard
// error.
void crossing_period(const std::vector<Crossing>& cr, SwingIdentification& r) {
  std::vector<double> spacing;
  double up_first = NAN, down_first = NAN, up_last = NAN, down_last = NAN;
  std::size_t n_up = 0, n_down = 0;
  for (const Crossing& c : cr) {
    double& first = c.up ? up_first : down_first;
    double& last = c.up ? up_last : down_last;
    if (!std::isnan(last)) spacing.push_back(c.t - last);
    if (std::isnan(first)) first = c.t;
    last = c.t;
    ++(c.up ? n_up : n_down);
  }
  const double m = static_cast<double>(spacing.size());
  r.crossing_period_s = std::accumulate(spacing.begin(), spacing.end(), 0.0) / m;
  if (spacing.size() >= 2) {
    double sv = 0;
    for (double x : spacing) sv += (x - r.crossing_period_s) * (x - r.crossing_period_s);
    // The spacings telescope: each direction's mean is (last - first) / (n - 1), whose
    // variance is one spacing's over (n - 1)^2.
    const double sd = std::sqrt(sv / (m - 1));
    const double dirs = (n_up > 1 ? 1.0 : 0.0) + (n_down > 1 ? 1.0 : 0.0);
    r.crossing_period_uncertainty_s = sd * std::sqrt(dirs) / m;
  } else {
    r.crossing_period_uncertainty_s = NAN;
  }
}

// ln|amplitude| of successive half cycles against time from t0: slope = -zeta omega. Returns
// zeta omega (0 when fewer than two half cycles have an amplitude).
double log_decrement(const Series& d, double level, const std::vector<Crossing>& cr, double t0) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
  for (std::size_t k = 0; k + 1 < cr.size(); ++k) {
    const double a = std::abs(half_cycle_amplitude(d, level, cr[k].t, cr[k + 1].t));
    if (!(a > 0)) continue;
    const double tm = 0.5 * (cr[k].t + cr[k + 1].t) - t0, la = std::log(a);
    sx += tm;
    sy += la;
    sxx += tm * tm;
    sxy += tm * la;
    n += 1;
  }
  const double den = n * sxx - sx * sx;
  return n >= 2 && den > 0 ? -(n * sxy - sx * sy) / den : 0.0;
}

// Estimator 2, the cross-check: crossings and log decrement. Returns the decay zeta omega.
double cross_check(const Series& d, double level, double sigma, double span,
                   const std::string& field, SwingIdentification& r) {
  const std::vector<Crossing> cr = zero_crossings(d, level, kHysteresisSigmas * sigma);
  r.crossings = cr.size();
  if (cr.size() < kMinCrossings) {
    // With two crossings half a period is known; with fewer only that the window is shorter
    // than about a period.
    const double need = cr.size() == 2 ? kMinWindowPeriods * 2 * (cr[1].t - cr[0].t) : NAN;
    too_short(field, need, span,
              "only " + std::to_string(cr.size()) + " zero crossings, at least " +
                  std::to_string(kMinCrossings) + " are needed");
  }
  crossing_period(cr, r);
  if (span < kMinWindowPeriods * r.crossing_period_s) {
    too_short(field, kMinWindowPeriods * r.crossing_period_s, span,
              "the swing period is about " + seconds(r.crossing_period_s));
  }
  const double decay = log_decrement(d, level, cr, r.window_start_s);
  const double wd0 = kTwoPi / r.crossing_period_s;
  r.crossing_damping = decay / std::hypot(decay, wd0);
  return decay;
}

// Estimator 1: the nonlinear least-squares fit, started from the cross-check's decay and
// damped frequency wd0. Returns the parameters (c, s, wd > 0, p, q).
Eigen::VectorXd fit_damped_cosine(DampedCosineFit& fit, double decay, double wd0,
                                  const std::string& field) {
  const Eigen::Vector3d lin = linear_start(fit.data, fit.t0, decay, wd0);
  Eigen::VectorXd x(5);
  x << lin[0], decay, wd0, lin[1], lin[2];
  Eigen::LevenbergMarquardt<DampedCosineFit> lm(fit);
  lm.parameters.maxfev = 200;
  const auto status = lm.minimize(x);
  using namespace Eigen::LevenbergMarquardtSpace;
  const bool converged = status == RelativeReductionTooSmall || status == RelativeErrorTooSmall ||
                         status == RelativeErrorAndReductionTooSmall || status == CosinusTooSmall ||
                         status == FtolTooSmall || status == XtolTooSmall || status == GtolTooSmall;
  if (!converged || !x.allFinite() || x[2] == 0) {
    throw InputError(field, "the damped-cosine fit did not converge (Levenberg-Marquardt status " +
                                std::to_string(static_cast<int>(status)) +
                                "): the angle is not a decaying swing in this window; choose a "
                                "window of free swing with --window START:END");
  }
  if (x[2] < 0) {  // cos(-w t) = cos(w t), sin(-w t) = -sin(w t)
    x[2] = -x[2];
    x[4] = -x[4];
  }
  return x;
}

// The fit's figures and their standard errors.
void fit_figures(const DampedCosineFit& fit, const Eigen::VectorXd& x, SwingIdentification& r) {
  r.model = {fit.t0, x[0], x[1], x[2], x[3], x[4]};
  Eigen::VectorXd res(fit.values());
  fit(x, res);
  Eigen::MatrixXd jac(fit.values(), 5);
  fit.df(x, jac);
  const double n = static_cast<double>(r.samples);
  const double rss = res.squaredNorm();
  r.fit_rms_deg = std::sqrt(rss / n);
  // Covariance (J^T J)^-1 s^2 with s^2 the residual variance (n - 5 degrees of freedom).
  const Eigen::MatrixXd cov = (jac.transpose() * jac).inverse() * (rss / std::max(n - 5.0, 1.0));
  const double s = x[1], wd = x[2], w = std::hypot(s, wd);
  r.period_s = kTwoPi / wd;
  r.natural_period_s = kTwoPi / w;
  r.period_uncertainty_s = kTwoPi / (wd * wd) * std::sqrt(cov(2, 2));
  r.damping = s / w;
  // zeta = s / sqrt(s^2 + wd^2): gradient (wd^2, -s wd) / w^3 through the (s, wd) covariance.
  const Eigen::Vector2d g(wd * wd / (w * w * w), -s * wd / (w * w * w));
  r.damping_uncertainty = std::sqrt(g.transpose() * cov.block<2, 2>(1, 1) * g);
  r.amplitude_deg = std::hypot(x[3], x[4]);
  r.offset_deg = x[0];
}

// A residual well above the sensor noise is motion the damped cosine does not describe (a
// second mode, the move, a drifting offset), not noise: the refusal and the warning say so.
void judge_fit(double sigma, const IdentifyOptions& o, const std::string& field,
               SwingIdentification& r) {
  const bool unmodelled = r.fit_rms_deg > kUnmodelledResidual * sigma &&
                          r.fit_rms_deg > kUnmodelledFraction * r.amplitude_deg;
  if (r.amplitude_deg < kMinSignalToNoise * r.fit_rms_deg || r.amplitude_deg < o.noise_floor_deg) {
    const std::string figures = "amplitude " + figure_text(r.amplitude_deg, 3) + " deg, fit rms " +
                                figure_text(r.fit_rms_deg, 3) + " deg, sensor noise " +
                                figure_text(sigma, 3) + " deg rms";
    if (unmodelled && r.amplitude_deg >= o.noise_floor_deg) {
      throw InputError(field, "the angle is not one damped swing in this window (" + figures +
                                  "): the fit's residual is motion, not noise (a second mode, the "
                                  "move or a drifting offset); choose a window of free swing "
                                  "with --window START:END");
    }
    too_little_swing(field, figures + "; needed: an amplitude of at least " +
                                figure_text(kMinSignalToNoise, 2) + " times the rms and " +
                                number_text(o.noise_floor_deg, "deg"));
  }
  if (unmodelled) {
    warn(r, SwingCaution::UnmodelledMotion, r.fit_rms_deg / sigma,
         "the fit leaves " + figure_text(r.fit_rms_deg, 3) + " deg rms, " +
             figure_text(r.fit_rms_deg / sigma, 3) +
             " times the sensor noise: another motion is mixed into the swing");
  }
}

void compare_periods(SwingIdentification& r) {
  const double diff = std::abs(r.period_s - r.crossing_period_s);
  const double u_cross =
      std::isnan(r.crossing_period_uncertainty_s) ? 0.0 : r.crossing_period_uncertainty_s;
  const double combined = std::hypot(r.period_uncertainty_s, u_cross);
  // Both conditions: 2 % is what matters for a shaper; 3 sigma keeps a few noisy crossings
  // from raising the flag when the difference is within their scatter.
  if (diff > kPeriodAgreement * r.period_s && diff > 3 * combined) {
    r.estimates_disagree = true;
    warn(r, SwingCaution::PeriodsDisagree, 100 * diff / r.period_s,
         "the fitted period " + seconds(r.period_s) + " and the zero-crossing period " +
             seconds(r.crossing_period_s) + " differ by " +
             figure_text(100 * diff / r.period_s, 3) +
             " %: the swing is not a single damped oscillation (two modes, sensor "
             "spikes, a disturbance or the move inside the window); check the window");
  }
}

}  // namespace

SwingIdentification identify_swing(const std::vector<double>& t_s, const std::vector<double>& y_deg,
                                   const IdentifyOptions& o, const std::string& field) {
  SwingIdentification r;
  const double span = set_window(t_s, y_deg, o, field, r);
  const Series d = window_readings(t_s, y_deg, span, field, r);
  const double level = mean_of(d.y);
  const double sigma = require_swing(d, level, o, field);
  const double decay = cross_check(d, level, sigma, span, field, r);
  DampedCosineFit fit{d, r.window_start_s};
  const Eigen::VectorXd x = fit_damped_cosine(fit, decay, kTwoPi / r.crossing_period_s, field);
  fit_figures(fit, x, r);
  judge_fit(sigma, o, field, r);
  compare_periods(r);
  return r;
}

double free_swing_start(const RunRecord& r, const std::string& field) {
  if (!r.has_motion() || r.v1.empty() || r.v2.empty())
    throw InputError(field, r.source + " has no trolley motion columns (v1_act_m_s, v2_act_m_s)");
  std::size_t k = r.rows();
  while (k > 0 && std::abs(r.v1[k - 1]) <= kStoppedSpeed && std::abs(r.v2[k - 1]) <= kStoppedSpeed)
    --k;
  if (k == r.rows()) {
    throw InputError(field, "record at least " + figure_text(kMinWindowPeriods, 2) +
                                " swing periods of free swing after the move: in " + r.source +
                                " the trolleys still move in the last row (t = " +
                                number_text(r.t_s.back(), "s") + ")");
  }
  // Row k-1 is the last one with a trolley moving; the free swing starts at row k.
  return r.t_s[k];
}

SwingIdentification identify_swing(const RunRecord& r, const IdentifyOptions& options,
                                   const std::string& field) {
  if (!r.has_theta1())
    throw InputError(field, r.source +
                                ": log has no sensor columns (theta1_meas_deg): configure a "
                                "sensor in the drives file");
  IdentifyOptions o = options;
  if (std::isnan(o.window_start_s) && r.has_motion()) o.window_start_s = free_swing_start(r, field);
  SwingIdentification out = identify_swing(r.t_s, r.theta1_deg, o, field);
  if (r.has_motion() && !std::isnan(options.window_start_s)) {
    for (std::size_t k = 0; k < r.rows(); ++k) {
      if (r.t_s[k] < out.window_start_s || r.t_s[k] > out.window_end_s) continue;
      if (std::abs(r.v1[k]) > kStoppedSpeed || std::abs(r.v2[k]) > kStoppedSpeed) {
        warn(out, SwingCaution::TrolleysMoveInside, r.t_s[k],
             "the trolleys move inside the window (t = " + number_text(r.t_s[k], "s") +
                 "): the swing is then not free and its period is biased");
        break;
      }
    }
  }
  return out;
}

double rope_length_for_period(const CraneParams& p, double natural_period_s) {
  // One length is fitted to one period: with unequal ropes, which rope it stands for is open.
  require_equal_ropes(p, "identifying the rope length from the swing period");
  const ParamInfo& info = *find_param_info("rope_length");
  if (!(natural_period_s > 0) || !std::isfinite(natural_period_s))
    throw InputError("rope_length", out_of_range_text("natural period", natural_period_s, "s",
                                                      "0 < value < inf s"));
  // Periods over a geometric grid of the table's range, where the geometry is valid; the
  // period grows with l, but a bracket from the grid does not rely on it.
  auto period_at = [&](double l) {
    CraneParams q = p;
    q.rope_length = l;
    try {
      return compute_periods(q).linearized_s;
    } catch (const InputError&) {
      return std::nan("");
    }
  };
  const double lo = std::max(info.min, 1e-3), hi = info.max;
  constexpr int kGrid = 400;
  double prev_l = NAN, prev_f = NAN, t_min = INFINITY, t_max = -INFINITY;
  for (int i = 0; i <= kGrid; ++i) {
    const double l = lo * std::pow(hi / lo, static_cast<double>(i) / kGrid);
    const double tp = period_at(l);
    if (std::isnan(tp)) {
      prev_f = NAN;
      continue;
    }
    t_min = std::min(t_min, tp);
    t_max = std::max(t_max, tp);
    const double f = tp - natural_period_s;
    if (f == 0) return l;
    if (!std::isnan(prev_f) && (f > 0) != (prev_f > 0)) {
      double a = prev_l, b = l, fa = prev_f;
      for (int it = 0; it < 200 && b - a > 1e-12 * b; ++it) {
        const double mid = 0.5 * (a + b);
        const double fm = period_at(mid) - natural_period_s;
        if ((fm > 0) == (fa > 0)) {
          a = mid;
          fa = fm;
        } else {
          b = mid;
        }
      }
      return 0.5 * (a + b);
    }
    prev_l = l;
    prev_f = f;
  }
  const std::string have = t_min <= t_max ? "the range gives " + figure_text(t_min, 4) + " to " +
                                                figure_text(t_max, 4) + " s"
                                          : "no rope length in range gives a valid geometry";
  throw InputError("rope_length",
                   "no rope length (" +
                       bounds_text(info.min, !info.min_exclusive, info.max, true, info.unit) +
                       ") gives a linearised period of " + number_text(natural_period_s, "s") +
                       " with this geometry (" + have +
                       "): check the config's spacing, span and centre of mass");
}

}  // namespace dualcrane
