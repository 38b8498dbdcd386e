// SPDX-License-Identifier: GPL-3.0-or-later
// The plan's text pages as HTML for QTextDocument: identity, the lift, each crane against its
// rating, the shaper, the drives, the stops and the sign-off.
#include "plan_html.hpp"

#include <QtGlobal>

#include "dualcrane/angles.hpp"
#include "dualcrane/liftplan/lift_plan_document.hpp"
#include "record_html.hpp"

namespace dualcrane::liftplan {
namespace {

QString heading(const QString& s) {
  return QStringLiteral("<h3>") + s + QStringLiteral("</h3>");
}

QString identity_html(const PlanIdentity& id, const PlanText& t) {
  Rows r;
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Date")), QString::fromStdString(id.date));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Time")), QString::fromStdString(id.time));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Software")),
        QStringLiteral("dualcrane ") + esc(id.software_version));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Commit")),
        QStringLiteral("<tt>") + esc(id.git_commit) + QStringLiteral("</tt>"));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Config file")), esc(id.config.name));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Config SHA-256")), hash_html(id.config.sha256));
  if (id.drives) {
    r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Drives file")), esc(id.drives->name));
    r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Drives SHA-256")), hash_html(id.drives->sha256));
  } else {
    r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Drives file")),
          t(QT_TRANSLATE_NOOP("LiftPlan", "none given")));
  }
  return heading(t(QT_TRANSLATE_NOOP("LiftPlan", "Identity"))) + r.table();
}

QString profile_text(MoveProfile p, const PlanText& t) {
  if (p == MoveProfile::Trapezoid) return t(QT_TRANSLATE_NOOP("LiftPlan", "trapezoid"));
  if (p == MoveProfile::SCurve) return t(QT_TRANSLATE_NOOP("LiftPlan", "S-curve"));
  return t(QT_TRANSLATE_NOOP("LiftPlan", "exponential"));
}

QString lift_html(const LiftPlan& p, const PlanText& t) {
  const CraneParams& c = p.config.crane;
  Rows r;
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Payload mass m")),
        fixed(c.payload_mass, 1) + QStringLiteral(" kg (") + kn_text(c.payload_mass * c.gravity) +
            QStringLiteral(")"));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Centre of mass below the attachments b")),
        fixed(c.com_offset, 3) + " m");
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Payload inertia J")),
        fixed(c.payload_inertia, 1) + QStringLiteral(" kg m²"));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Attachment half-span a")),
        fixed(c.attachment_half_span, 3) + " m");
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Rope lengths l1, l2")),
        fixed(p.rope_lengths_m[0], 3) + " m, " + fixed(p.rope_lengths_m[1], 3) + " m");
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Rope angles at rest θ1, θ2")),
        fixed(p.rest_angles_deg[0], 2) + "°, " + fixed(p.rest_angles_deg[1], 2) + "°");
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Payload attitude at rest θ3")),
        fixed(p.rest_attitude_deg, 2) + "°");
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Trolley spacing D")), fixed(c.trolley_spacing, 3) + " m");
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Move profile")), profile_text(p.config.move.profile, t));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Move distance")), fixed(p.move_distance_m, 3) + " m");
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Peak trolley speed")),
        fixed(p.move_peak_speed_mps, 3) + " m/s");
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Move duration (shaped)")),
        fixed(p.move_duration_s, 2) + " s");
  return heading(t(QT_TRANSLATE_NOOP("LiftPlan", "The lift"))) + r.table();
}

QString verdict_text(bool pass, const PlanText& t) {
  const QString colour = pass ? QStringLiteral("#1a7f37") : QStringLiteral("#b42318");
  return QStringLiteral("<b><font color=\"") + colour + QStringLiteral("\">") +
         (pass ? t(QT_TRANSLATE_NOOP("LiftPlan", "PASS"))
               : t(QT_TRANSLATE_NOOP("LiftPlan", "FAIL"))) +
         QStringLiteral("</font></b>");
}

QString rule_text(const MarginRule& rule, const PlanText& t) {
  if (rule.kind == MarginKind::Derating)
    return t(QT_TRANSLATE_NOOP(
        "LiftPlan", "derating: each crane's dynamic peak at most its rated load × derating"));
  return t(QT_TRANSLATE_NOOP(
               "LiftPlan",
               "share + %1 %: each crane's rated load at least (1 + %2) × its dynamic peak"))
      .arg(fixed(rule.share_margin * 100, 0), fixed(rule.share_margin, 2));
}

QString cranes_html(const LiftPlan& p, const PlanText& t) {
  QString h = QStringLiteral(
                  "<table width=\"100%\" border=\"1\" cellspacing=\"0\" "
                  "cellpadding=\"3\"><tr><th></th><th>") +
              t(QT_TRANSLATE_NOOP("LiftPlan", "Crane 1")) + QStringLiteral("</th><th>") +
              t(QT_TRANSLATE_NOOP("LiftPlan", "Crane 2")) + QStringLiteral("</th></tr>");
  const auto row = [&](const QString& label, auto cell) {
    h += QStringLiteral("<tr><td>") + label + QStringLiteral("</td>");
    for (const CranePlan& c : p.cranes)
      h += QStringLiteral("<td align=\"right\">") + cell(c) + QStringLiteral("</td>");
    h += QStringLiteral("</tr>");
  };
  row(t(QT_TRANSLATE_NOOP("LiftPlan", "Rated load")),
      [](const CranePlan& c) { return kn_text(c.rated_load_n); });
  row(t(QT_TRANSLATE_NOOP("LiftPlan", "Derating")),
      [](const CranePlan& c) { return fixed(c.derating, 2); });
  row(t(QT_TRANSLATE_NOOP("LiftPlan", "Limit (rating × derating)")),
      [](const CranePlan& c) { return kn_text(c.rated_load_n * c.derating); });
  row(t(QT_TRANSLATE_NOOP("LiftPlan", "Static share")),
      [](const CranePlan& c) { return kn_text(c.static_share_n); });
  row(t(QT_TRANSLATE_NOOP("LiftPlan", "Dynamic peak")), [&](const CranePlan& c) {
    return kn_text(c.dynamic_peak_n) + QStringLiteral(" (t = ") + fixed(c.dynamic_peak_at_s, 2) +
           QStringLiteral(" s)");
  });
  row(t(QT_TRANSLATE_NOOP("LiftPlan", "Utilisation")),
      [](const CranePlan& c) { return utilisation_text(c.utilisation); });
  row(t(QT_TRANSLATE_NOOP("LiftPlan", "Rating the rule needs")),
      [](const CranePlan& c) { return kn_text(c.required_rating_n); });
  row(t(QT_TRANSLATE_NOOP("LiftPlan", "Least hook load (slack rope if ≤ 0)")),
      [](const CranePlan& c) { return kn_text(c.min_load_n); });
  row(t(QT_TRANSLATE_NOOP("LiftPlan", "Verdict")),
      [&](const CranePlan& c) { return verdict_text(c.pass, t); });
  h += QStringLiteral("</table>");
  const QString slack =
      p.metrics.slack_rope ? t(QT_TRANSLATE_NOOP("LiftPlan", "a rope goes slack during the move"))
                           : t(QT_TRANSLATE_NOOP("LiftPlan", "no rope goes slack during the move"));
  return heading(t(QT_TRANSLATE_NOOP("LiftPlan", "The cranes"))) + h + QStringLiteral("<p>") +
         t(QT_TRANSLATE_NOOP("LiftPlan", "Margin rule: %1")).arg(rule_text(p.rule, t)) +
         QStringLiteral("<br>") +
         t(QT_TRANSLATE_NOOP("LiftPlan", "Slack-rope check: %1")).arg(slack) +
         QStringLiteral("<br>") +
         t(QT_TRANSLATE_NOOP("LiftPlan", "Utilisation = dynamic peak ÷ (rated load × derating).")) +
         QStringLiteral("</p><p>") +
         t(QT_TRANSLATE_NOOP("LiftPlan", "Plan verdict: %1")).arg(verdict_text(p.pass, t)) +
         QStringLiteral("</p>");
}

QString shaper_html(const LiftPlan& p, const PlanText& t) {
  Rows r;
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Shaper")),
        QString::fromLatin1(to_string(p.shaper.type)).toUpper());
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Period judged against")),
        fixed(p.reference_period_s, 4) + " s");
  QStringList impulses;
  for (const Impulse& i : p.shaper.impulses)
    impulses << QStringLiteral("t = ") + fixed(i.time, 3) + QStringLiteral(" s: ") +
                    fixed(i.amplitude, 4);
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Impulses")), impulses.join(QStringLiteral("<br>")));
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Added delay")), fixed(p.shaper_delay_s, 3) + " s");
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Predicted θ1max")),
        fixed(p.metrics.theta1_max * kDegPerRad, 3) + "°");
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Predicted θ1res")),
        fixed(p.metrics.theta1_res * kDegPerRad, 4) + "°");
  r.add(t(QT_TRANSLATE_NOOP("LiftPlan", "Predicted θ3max")),
        fixed(p.metrics.theta3_max * kDegPerRad, 3) + "°");
  return heading(t(QT_TRANSLATE_NOOP("LiftPlan", "The shaper"))) + r.table();
}

QString drives_html(const std::vector<DriveSummary>& drives, const PlanText& t) {
  if (drives.empty()) return {};
  QString h = QStringLiteral(
      "<table width=\"100%\" border=\"1\" cellspacing=\"0\" "
      "cellpadding=\"3\"><tr>");
  for (const char* s :
       {QT_TRANSLATE_NOOP("LiftPlan", "Drive"), QT_TRANSLATE_NOOP("LiftPlan", "Transport"),
        QT_TRANSLATE_NOOP("LiftPlan", "Profile"), QT_TRANSLATE_NOOP("LiftPlan", "Travel"),
        QT_TRANSLATE_NOOP("LiftPlan", "Speed, acceleration"),
        QT_TRANSLATE_NOOP("LiftPlan", "Tracking limit"), QT_TRANSLATE_NOOP("LiftPlan", "Watchdog")})
    h += QStringLiteral("<th>") + t(s) + QStringLiteral("</th>");
  h += QStringLiteral("</tr>");
  for (const DriveSummary& d : drives) {
    h += QStringLiteral("<tr><td>") + esc(d.name) + QStringLiteral("</td><td>") + esc(d.transport) +
         QStringLiteral(" (") + esc(d.endpoint) + QStringLiteral(")</td><td>") + esc(d.profile) +
         QStringLiteral("</td><td>") + fixed(d.travel_min_m, 2) + QStringLiteral(" … ") +
         fixed(d.travel_max_m, 2) + QStringLiteral(" m</td><td>") + fixed(d.max_speed_m_s, 2) +
         QStringLiteral(" m/s, ") + fixed(d.max_acceleration_m_s2, 2) +
         QStringLiteral(" m/s²</td><td>") + fixed(d.tracking_error_limit_m, 3) +
         QStringLiteral(" m</td><td>") + fixed(d.watchdog_ms, 0) + QStringLiteral(" ms</td></tr>");
  }
  return heading(t(QT_TRANSLATE_NOOP("LiftPlan", "The drives"))) + h + QStringLiteral("</table>");
}

// docs/stops.md, "The stops", in brief.
QString stops_html(const PlanText& t) {
  struct Stop {
    const char* name;
    const char* what;
    int category;
  };
  static const Stop stops[] = {
      {QT_TRANSLATE_NOOP("LiftPlan", "E-STOP"),
       QT_TRANSLATE_NOOP("LiftPlan", "quick stop of both drives at once; latched"), 2},
      {QT_TRANSLATE_NOOP("LiftPlan", "Stop"),
       QT_TRANSLATE_NOOP("LiftPlan",
                         "shaped deceleration of both to rest, then quick stop; latched"),
       2},
      {QT_TRANSLATE_NOOP("LiftPlan", "Hook overload, rope changed"),
       QT_TRANSLATE_NOOP("LiftPlan",
                         "measured hook load over rating × derating, or a measured "
                         "rope off the plan's: shaped stop"),
       2},
      {QT_TRANSLATE_NOOP("LiftPlan", "Fault stops"),
       QT_TRANSLATE_NOOP("LiftPlan",
                         "drive fault, lost link, tracking, spacing, swing limit, payload tilt: "
                         "quick stop"),
       2},
      {QT_TRANSLATE_NOOP("LiftPlan", "Disarm"),
       QT_TRANSLATE_NOOP("LiftPlan", "shutdown of both from rest, brakes hold"), 1},
      {QT_TRANSLATE_NOOP("LiftPlan", "Drive watchdog"),
       QT_TRANSLATE_NOOP("LiftPlan", "the drive stops itself when the fieldbus falls silent"), 1},
  };
  QString h = QStringLiteral(
                  "<table width=\"100%\" border=\"1\" cellspacing=\"0\" "
                  "cellpadding=\"3\"><tr><th>") +
              t(QT_TRANSLATE_NOOP("LiftPlan", "Stop")) + QStringLiteral("</th><th>") +
              t(QT_TRANSLATE_NOOP("LiftPlan", "What the drives do")) + QStringLiteral("</th><th>") +
              t(QT_TRANSLATE_NOOP("LiftPlan", "Category")) + QStringLiteral("</th></tr>");
  for (const Stop& s : stops)
    h += QStringLiteral("<tr><td>") + t(s.name) + QStringLiteral("</td><td>") + t(s.what) +
         QStringLiteral("</td><td align=\"center\">") + QString::number(s.category) +
         QStringLiteral("</td></tr>");
  return heading(t(QT_TRANSLATE_NOOP("LiftPlan", "The stops"))) + h + QStringLiteral("</table>");
}

QString signoff_html(const PlanText& t) {
  QString h = QStringLiteral(
                  "<table width=\"100%\" border=\"1\" cellspacing=\"0\" "
                  "cellpadding=\"6\"><tr><th width=\"25%\"></th><th>") +
              t(QT_TRANSLATE_NOOP("LiftPlan", "Name")) + QStringLiteral("</th><th>") +
              t(QT_TRANSLATE_NOOP("LiftPlan", "Signature")) +
              QStringLiteral("</th><th width=\"20%\">") + t(QT_TRANSLATE_NOOP("LiftPlan", "Date")) +
              QStringLiteral("</th></tr>");
  for (const char* role :
       {QT_TRANSLATE_NOOP("LiftPlan", "Planned by"), QT_TRANSLATE_NOOP("LiftPlan", "Checked by"),
        QT_TRANSLATE_NOOP("LiftPlan", "Lift director")})
    h += QStringLiteral("<tr><td height=\"40\">") + t(role) +
         QStringLiteral("</td><td></td><td></td><td></td></tr>");
  return heading(t(QT_TRANSLATE_NOOP("LiftPlan", "Sign-off"))) + h + QStringLiteral("</table>");
}

// The crane's commissioning record, when the plan was given one.
QString commissioning_html(const PlanDocument& d, const PlanText& t) {
  if (!d.record) return {};
  return heading(t(QT_TRANSLATE_NOOP("LiftPlan", "Commissioning record"))) +
         record_sections_html(*d.record, t, QStringLiteral("h4"));
}

}  // namespace

QString plan_html(const PlanDocument& d, const PlanText& t) {
  const LiftPlan& p = *d.plan;
  return QStringLiteral("<html><body><h1>") + t(QT_TRANSLATE_NOOP("LiftPlan", "Tandem lift plan")) +
         QStringLiteral("</h1>") + identity_html(d.identity, t) + lift_html(p, t) +
         cranes_html(p, t) + shaper_html(p, t) + drives_html(d.drives, t) + stops_html(t) +
         commissioning_html(d, t) + signoff_html(t) + QStringLiteral("</body></html>");
}

}  // namespace dualcrane::liftplan
