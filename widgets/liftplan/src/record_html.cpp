// SPDX-License-Identifier: GPL-3.0-or-later
// The commissioning record's text as HTML for QTextDocument, in the record's language. Figures
// are printed with the digits the JSON's readers compare: the period to 4 decimals, residuals
// to 4 (they are a few thousandths of a degree after a good calibration).
#include "record_html.hpp"

#include <QtGlobal>
#include <cmath>

namespace dualcrane::liftplan {
namespace {

struct RecHeading {
  QString tag;
  QString operator()(const QString& s) const {
    return QStringLiteral("<") + tag + QStringLiteral(">") + s + QStringLiteral("</") + tag +
           QStringLiteral(">");
  }
};

// "4.3153 ± 0.0012 s"
QString rec_pm(double v, double sigma, int decimals, const QString& unit) {
  return fixed(v, decimals) + QStringLiteral(" ± ") + fixed(sigma, decimals) + unit;
}

// A residual swing or its standard error [deg]: 4 decimals, or 3 significant digits below
// 0.001 deg (a good shaper's residual would print as 0.0000).
QString rec_small(double v) {
  return std::fabs(v) >= 1e-3 || v == 0 ? fixed(v, 4) : QString::number(v, 'g', 3);
}

QString rec_shaper_name(const std::string& key) {
  return QString::fromStdString(key).toUpper();
}

QString record_identity_html(const RecordIdentity& id, const PlanText& t, const RecHeading& h) {
  Rows r(34);
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Date")), QString::fromStdString(id.date));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Time")), QString::fromStdString(id.time));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Crane")),
        id.crane_name.empty() ? t(QT_TRANSLATE_NOOP("LiftPlan", "not named")) : esc(id.crane_name));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Software")),
        QStringLiteral("dualcrane ") + esc(id.software_version));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Commit")),
        QStringLiteral("<tt>") + esc(id.git_commit) + QStringLiteral("</tt>"));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Config file")), esc(id.config.name));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Config SHA-256")), hash_html(id.config.sha256));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Drives file")), esc(id.drives.name));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Drives SHA-256")), hash_html(id.drives.sha256));
  return h(t(QT_TRANSLATE_NOOP("LiftPlan", "Identity"))) + r.table();
}

QString test_move_html(const RecordTestMove& m, const PlanText& t, const RecHeading& h) {
  Rows r(34);
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Profile")),
        t(QT_TRANSLATE_NOOP("LiftPlan", "unshaped trapezoid")));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Move distance")), fixed(m.distance_m, 3) + " m");
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Speed, acceleration")),
        fixed(m.max_velocity_m_s, 3) + QStringLiteral(" m/s, ") +
            fixed(m.max_acceleration_m_s2, 3) + QStringLiteral(" m/s²"));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Free swing recorded")), fixed(m.record_s, 1) + " s");
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Run log")),
        QStringLiteral("<tt>") + esc(m.log) + QStringLiteral("</tt>"));
  return h(t(QT_TRANSLATE_NOOP("LiftPlan", "Test move"))) + r.table();
}

QString fit_html(const RecordFit& f, const PlanText& t, const RecHeading& h) {
  Rows r(34);
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Period (damped)")),
        rec_pm(f.period_s, f.period_sigma_s, 4, QStringLiteral(" s")));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Natural period")), fixed(f.natural_period_s, 4) + " s");
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Damping ratio ζ")),
        rec_pm(f.damping, f.damping_sigma, 5, QString()));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Rope length")),
        rec_pm(f.rope_length_m, f.rope_length_sigma_m, 4, QStringLiteral(" m")) +
            QStringLiteral(" (") +
            t(QT_TRANSLATE_NOOP("LiftPlan", "config: %1 m")).arg(fixed(f.config_rope_length_m, 3)) +
            QStringLiteral(")"));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Amplitude at the window's start")),
        fixed(f.amplitude_deg, 3) + "°");
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Fit RMS")), fixed(f.fit_rms_deg, 4) + "°");
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Window, readings")),
        fixed(f.window_start_s, 2) + QStringLiteral(" … ") + fixed(f.window_end_s, 2) +
            QStringLiteral(" s, ") + QString::number(f.samples));
  return h(t(QT_TRANSLATE_NOOP("LiftPlan", "The identified swing"))) + r.table() +
         QStringLiteral("<p>") +
         t(QT_TRANSLATE_NOOP("LiftPlan",
                             "± one standard error; the rope length is the one whose natural "
                             "period is the identified one, the config's other geometry kept.")) +
         QStringLiteral("</p>");
}

QString recommendation_text(const RecordRanking& r, const PlanText& t) {
  if (r.recommended.empty())
    return t(QT_TRANSLATE_NOOP("LiftPlan", "no shaper could be evaluated"));
  const QString bound = fixed(r.threshold_deg, 3) + QStringLiteral("°");
  return (r.within_threshold
              ? t(QT_TRANSLATE_NOOP("LiftPlan",
                                    "%1: the shortest delay whose worst case is within %2"))
              : t(QT_TRANSLATE_NOOP("LiftPlan",
                                    "%1: none keeps the worst case within %2; this one leaves "
                                    "the least")))
      .arg(rec_shaper_name(r.recommended), bound);
}

QString ranking_html(const RecordRanking& r, const PlanText& t, const RecHeading& h) {
  QString s =
      QStringLiteral("<table width=\"100%\" border=\"1\" cellspacing=\"0\" cellpadding=\"3\"><tr>");
  for (const char* c :
       {QT_TRANSLATE_NOOP("LiftPlan", "Shaper"), QT_TRANSLATE_NOOP("LiftPlan", "Residual"),
        QT_TRANSLATE_NOOP("LiftPlan", "Worst case"), QT_TRANSLATE_NOOP("LiftPlan", "Added delay")})
    s += QStringLiteral("<th>") + t(c) + QStringLiteral("</th>");
  s += QStringLiteral("</tr>");
  for (const RecordShaperRow& row : r.shapers) {
    const bool rec = row.type == r.recommended;
    s += QStringLiteral("<tr><td>") + (rec ? QStringLiteral("<b>") : QString()) +
         rec_shaper_name(row.type) + (rec ? QStringLiteral(" ◀</b>") : QString()) +
         QStringLiteral("</td>");
    if (!row.ok) {
      s += QStringLiteral("<td colspan=\"3\">") + esc(row.error) + QStringLiteral("</td></tr>");
      continue;
    }
    s += QStringLiteral("<td align=\"right\">") + rec_small(row.residual_deg) +
         QStringLiteral("°</td><td align=\"right\">") + rec_small(row.worst_residual_deg) +
         QStringLiteral("°</td><td align=\"right\">") + fixed(row.delay_s, 3) +
         QStringLiteral(" s</td></tr>");
  }
  s += QStringLiteral("</table>");
  return h(t(QT_TRANSLATE_NOOP("LiftPlan", "Shapers on the identified plant"))) +
         QStringLiteral("<p>") +
         t(QT_TRANSLATE_NOOP("LiftPlan",
                             "The config's move on the identified plant (period %1 s); worst case "
                             "over %2 … %3 s."))
             .arg(fixed(r.period_s, 4), fixed(r.period_lo_s, 4), fixed(r.period_hi_s, 4)) +
         QStringLiteral("</p>") + s + QStringLiteral("<p><b>") +
         t(QT_TRANSLATE_NOOP("LiftPlan", "Recommendation")) + QStringLiteral(":</b> ") +
         recommendation_text(r, t) + QStringLiteral("</p>");
}

QString change_value(const AppliedChange& c, bool old) {
  const std::optional<double>& n = old ? c.old_number : c.new_number;
  if (!c.old_number && !c.new_number) return rec_shaper_name(old ? c.old_text : c.new_text);
  return n ? QString::number(*n, 'g', 6) : QStringLiteral("—");
}

QString applied_html(const CommissioningRecord& r, const PlanText& t, const RecHeading& h) {
  QString s =
      QStringLiteral("<table width=\"100%\" border=\"1\" cellspacing=\"0\" cellpadding=\"3\"><tr>");
  for (const char* c :
       {QT_TRANSLATE_NOOP("LiftPlan", "Field"), QT_TRANSLATE_NOOP("LiftPlan", "Old"),
        QT_TRANSLATE_NOOP("LiftPlan", "New"), QT_TRANSLATE_NOOP("LiftPlan", "Unit")})
    s += QStringLiteral("<th>") + t(c) + QStringLiteral("</th>");
  s += QStringLiteral("</tr>");
  for (const AppliedChange& c : r.applied)
    s += QStringLiteral("<tr><td><tt>") + esc(c.field) +
         QStringLiteral("</tt></td><td align=\"right\">") + change_value(c, true) +
         QStringLiteral("</td><td align=\"right\">") + change_value(c, false) +
         QStringLiteral("</td><td>") + esc(c.unit) + QStringLiteral("</td></tr>");
  s += QStringLiteral("</table><p>");
  s += r.written.empty()
           ? t(QT_TRANSLATE_NOOP("LiftPlan", "The calibrated config was not written."))
           : t(QT_TRANSLATE_NOOP("LiftPlan", "Written to %1."))
                 .arg(QStringLiteral("<tt>") + esc(r.written) + QStringLiteral("</tt>"));
  return h(t(QT_TRANSLATE_NOOP("LiftPlan", "Applied (old → new)"))) + s + QStringLiteral("</p>");
}

QString verification_cell(const VerificationRun& v, int what) {
  switch (what) {
    case 0:
      return rec_shaper_name(v.shaper);
    case 1:
      return v.residual_deg
                 ? QStringLiteral("<b>") + rec_small(*v.residual_deg) + QStringLiteral("°</b> ± ") +
                       rec_small(v.residual_sigma_deg) + QStringLiteral("°")
                 : QStringLiteral("—");
    case 2:
      return v.peak_swing_deg ? fixed(*v.peak_swing_deg, 3) + QStringLiteral("°")
                              : QStringLiteral("—");
    default:
      return QStringLiteral("<tt><span style=\"font-size:7pt\">") + esc(v.log) +
             QStringLiteral("</span></tt>");
  }
}

QString verification_html(const std::optional<RecordVerification>& v, const PlanText& t,
                          const RecHeading& h) {
  const QString title = h(t(QT_TRANSLATE_NOOP("LiftPlan", "Verification")));
  if (!v)
    return title + QStringLiteral("<p>") +
           t(QT_TRANSLATE_NOOP("LiftPlan", "The verification moves were not run.")) +
           QStringLiteral("</p>");
  QString s = QStringLiteral(
                  "<table width=\"100%\" border=\"1\" cellspacing=\"0\" cellpadding=\"3\"><tr>"
                  "<th width=\"26%\"></th><th>") +
              t(QT_TRANSLATE_NOOP("LiftPlan", "Before (config as given)")) +
              QStringLiteral("</th><th>") + t(QT_TRANSLATE_NOOP("LiftPlan", "After (calibrated)")) +
              QStringLiteral("</th></tr>");
  const char* rows[] = {QT_TRANSLATE_NOOP("LiftPlan", "Shaper"),
                        QT_TRANSLATE_NOOP("LiftPlan", "Measured residual swing"),
                        QT_TRANSLATE_NOOP("LiftPlan", "Measured peak swing"),
                        QT_TRANSLATE_NOOP("LiftPlan", "Run log")};
  for (int k = 0; k < 4; ++k)
    s += QStringLiteral("<tr><td>") + t(rows[k]) + QStringLiteral("</td><td>") +
         verification_cell(v->before, k) + QStringLiteral("</td><td>") +
         verification_cell(v->after, k) + QStringLiteral("</td></tr>");
  s += QStringLiteral("</table><p>");
  s += t(QT_TRANSLATE_NOOP("LiftPlan",
                           "The config's move (%1 m), each time from rest, then %2 s held still: "
                           "the residual is the free swing's amplitude fitted over that hold."))
           .arg(fixed(v->distance_m, 3), fixed(v->hold_s, 1));
  return title + s + QStringLiteral("</p>");
}

QString setting_value(const std::optional<double>& v) {
  return v ? QString::number(*v, 'g', 6) : QStringLiteral("—");
}

// The limits and ratings changed in the studio's commissioning mode, in the order made.
QString settings_changed_html(const std::vector<SettingChange>& changes, const PlanText& t,
                              const RecHeading& h) {
  const QString title = h(t(QT_TRANSLATE_NOOP("LiftPlan", "Limits changed in commissioning mode")));
  if (changes.empty())
    return title + QStringLiteral("<p>") +
           t(QT_TRANSLATE_NOOP("LiftPlan", "No limit or rating was changed.")) +
           QStringLiteral("</p>");
  QString s =
      QStringLiteral("<table width=\"100%\" border=\"1\" cellspacing=\"0\" cellpadding=\"3\"><tr>");
  for (const char* c :
       {QT_TRANSLATE_NOOP("LiftPlan", "Time (UTC)"), QT_TRANSLATE_NOOP("LiftPlan", "Field"),
        QT_TRANSLATE_NOOP("LiftPlan", "Old"), QT_TRANSLATE_NOOP("LiftPlan", "New"),
        QT_TRANSLATE_NOOP("LiftPlan", "Unit")})
    s += QStringLiteral("<th>") + t(c) + QStringLiteral("</th>");
  s += QStringLiteral("</tr>");
  for (const SettingChange& c : changes)
    s += QStringLiteral("<tr><td>") + esc(c.time) + QStringLiteral("</td><td><tt>") + esc(c.field) +
         QStringLiteral("</tt></td><td align=\"right\">") + setting_value(c.old_value) +
         QStringLiteral("</td><td align=\"right\">") + setting_value(c.new_value) +
         QStringLiteral("</td><td>") + esc(c.unit) + QStringLiteral("</td></tr>");
  return title + s + QStringLiteral("</table><p>") +
         t(QT_TRANSLATE_NOOP("LiftPlan", "— : not set (a crane unrated, a supervision off).")) +
         QStringLiteral("</p>");
}

}  // namespace

QString record_sections_html(const CommissioningRecord& r, const PlanText& t,
                             const QString& heading_tag) {
  const RecHeading h{heading_tag};
  return record_identity_html(r.identity, t, h) + test_move_html(r.test_move, t, h) +
         fit_html(r.fit, t, h) + ranking_html(r.ranking, t, h) + applied_html(r, t, h) +
         verification_html(r.verification, t, h) + settings_changed_html(r.settings_changed, t, h);
}

QString record_signoff_html(const PlanText& t) {
  QString h = QStringLiteral(
                  "<table width=\"100%\" border=\"1\" cellspacing=\"0\" "
                  "cellpadding=\"6\"><tr><th width=\"25%\"></th><th>") +
              t(QT_TRANSLATE_NOOP("LiftPlan", "Name")) + QStringLiteral("</th><th>") +
              t(QT_TRANSLATE_NOOP("LiftPlan", "Signature")) +
              QStringLiteral("</th><th width=\"20%\">") + t(QT_TRANSLATE_NOOP("LiftPlan", "Date")) +
              QStringLiteral("</th></tr>");
  for (const char* role :
       {QT_TRANSLATE_NOOP("LiftPlan", "Commissioned by"),
        QT_TRANSLATE_NOOP("LiftPlan", "Checked by"), QT_TRANSLATE_NOOP("LiftPlan", "Accepted by")})
    h += QStringLiteral("<tr><td height=\"40\">") + t(role) +
         QStringLiteral("</td><td></td><td></td><td></td></tr>");
  return QStringLiteral("<h3>") + t(QT_TRANSLATE_NOOP("LiftPlan", "Sign-off")) +
         QStringLiteral("</h3>") + h + QStringLiteral("</table>");
}

}  // namespace dualcrane::liftplan
