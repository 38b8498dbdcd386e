// SPDX-License-Identifier: GPL-3.0-or-later
// dualcrane lift-plan CONFIG [--drives F] --out PLAN.pdf: the tandem lift's plan, each crane's
// share and dynamic peak against its rating, as an A4 PDF and (--json) every number of it.
#include <QGuiApplication>
#include <cmath>
#include <cstdio>

#include "common.hpp"
#include "dualcrane/angles.hpp"
#include "dualcrane/commissioning_record.hpp"
#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/liftplan/lift_plan_document.hpp"

namespace dualcrane::cli {
namespace {

struct LiftPlanArgs {
  ConfigOptions config;
  std::string drives;
  std::string record;  // --record: a commissioning record to include
  std::string out;
  std::string language = "en";
  std::string margin_rule = "derating";
  std::optional<double> share_margin;
  PlanUncertainty uncertainty;
};

MarginRule margin_rule_of(const LiftPlanArgs& a) {
  MarginRule r;
  r.kind = margin_kind_from_string(a.margin_rule);
  if (a.share_margin && r.kind != MarginKind::SharePlus)
    throw InputError("--share-margin",
                     "--share-margin applies to --margin-rule share only (this plan's rule is \"" +
                         a.margin_rule + "\")");
  if (a.share_margin) r.share_margin = *a.share_margin;
  return r;
}

nlohmann::json crane_json(const CranePlan& c) {
  return {{"rated_load_n", c.rated_load_n},
          {"derating", c.derating},
          {"limit_n", c.rated_load_n * c.derating},
          {"static_share_n", c.static_share_n},
          {"dynamic_peak_n", c.dynamic_peak_n},
          {"dynamic_peak_at_s", c.dynamic_peak_at_s},
          {"min_load_n", c.min_load_n},
          {"utilisation", c.utilisation},
          {"required_rating_n", c.required_rating_n},
          {"verdict", c.verdict()}};
}

nlohmann::json lift_json(const LiftPlan& p) {
  const CraneParams& c = p.config.crane;
  return {{"payload_mass_kg", c.payload_mass},
          {"com_offset_m", c.com_offset},
          {"payload_inertia_kg_m2", c.payload_inertia},
          {"attachment_half_span_m", c.attachment_half_span},
          {"rope_lengths_m", p.rope_lengths_m},
          {"rest_angles_deg", p.rest_angles_deg},
          {"rest_attitude_deg", p.rest_attitude_deg},
          {"trolley_spacing_m", c.trolley_spacing},
          {"gravity_m_s2", c.gravity}};
}

nlohmann::json shaper_json(const LiftPlan& p) {
  std::vector<double> times, amplitudes;
  for (const Impulse& i : p.shaper.impulses) {
    times.push_back(i.time);
    amplitudes.push_back(i.amplitude);
  }
  return {{"type", to_string(p.shaper.type)},
          {"reference_period_s", p.reference_period_s},
          {"times_s", times},
          {"amplitudes", amplitudes},
          {"delay_s", p.shaper_delay_s}};
}

// JSON has no NaN: a grid point whose plant cannot be simulated is null.
nlohmann::json numbers_or_null(const std::vector<double>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (double x : v) out.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
  return out;
}

nlohmann::json robustness_json(const RobustnessMap& m) {
  if (!m.available) return nullptr;
  const auto at = [](const std::array<double, 2>& a) {
    return nlohmann::json{{"rope_length_m", a[0]}, {"trolley_spacing_m", a[1]}};
  };
  return {{"rope_fraction", m.uncertainty.rope_fraction},
          {"spacing_m", m.uncertainty.spacing_m},
          {"rope_length_m", m.rope_m},
          {"trolley_spacing_m", m.spacing_m},
          {"theta1_res_deg", numbers_or_null(m.theta1_res_deg)},
          {"hook_load_max_n", numbers_or_null(m.hook_load_max_n)},
          {"worst_theta1_res_deg", m.worst_theta1_res_deg},
          {"worst_theta1_res_at", at(m.worst_theta1_res_at)},
          {"worst_hook_load_n", m.worst_hook_load_n},
          {"worst_hook_load_at", at(m.worst_hook_load_at)}};
}

nlohmann::json identity_json(const liftplan::PlanIdentity& id) {
  return {{"file", id.config.name}, {"path", id.config.path}, {"sha256", id.config.sha256}};
}

nlohmann::json drives_json(const liftplan::PlanIdentity& id,
                           const std::vector<liftplan::DriveSummary>& drives) {
  if (!id.drives) return nullptr;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& d : drives)
    list.push_back({{"name", d.name},
                    {"transport", d.transport},
                    {"endpoint", d.endpoint},
                    {"profile", d.profile},
                    {"travel_min_m", d.travel_min_m},
                    {"travel_max_m", d.travel_max_m},
                    {"max_speed_m_s", d.max_speed_m_s},
                    {"max_acceleration_m_s2", d.max_acceleration_m_s2},
                    {"tracking_error_limit_m", d.tracking_error_limit_m},
                    {"watchdog_ms", d.watchdog_ms}});
  return {{"file", id.drives->name},
          {"path", id.drives->path},
          {"sha256", id.drives->sha256},
          {"drives", list}};
}

nlohmann::json plan_json(const liftplan::PlanDocument& d, const std::string& out) {
  const LiftPlan& p = *d.plan;
  nlohmann::json rule = {{"rule", to_string(p.rule.kind)}};
  if (p.rule.kind == MarginKind::SharePlus) rule["share_margin"] = p.rule.share_margin;
  return {{"software_version", d.identity.software_version},
          {"git_commit", d.identity.git_commit},
          {"date", d.identity.date},
          {"time", d.identity.time},
          {"config", identity_json(d.identity)},
          {"config_sha256", d.identity.config.sha256},
          {"drives", drives_json(d.identity, d.drives)},
          {"language", d.language.toStdString()},
          {"out", out},
          {"lift", lift_json(p)},
          {"move",
           {{"profile", to_string(p.config.move.profile)},
            {"distance_m", p.move_distance_m},
            {"peak_speed_m_s", p.move_peak_speed_mps},
            {"duration_s", p.move_duration_s}}},
          {"shaper", shaper_json(p)},
          {"predicted", metrics_json(p.metrics)},
          {"slack_rope", p.metrics.slack_rope},
          {"margin_rule", rule},
          {"robustness", robustness_json(p.robustness)},
          {"cranes", {crane_json(p.cranes[0]), crane_json(p.cranes[1])}},
          {"verdict", p.pass ? "PASS" : "FAIL"}};
}

void print_summary(const LiftPlan& p, const std::string& out) {
  for (std::size_t i = 0; i < 2; ++i) {
    const CranePlan& c = p.cranes[i];
    std::printf("crane %zu: static share %s, dynamic peak %s, utilisation %s, %s\n", i + 1,
                liftplan::kn_text(c.static_share_n).toStdString().c_str(),
                liftplan::kn_text(c.dynamic_peak_n).toStdString().c_str(),
                liftplan::utilisation_text(c.utilisation).toStdString().c_str(), c.verdict());
  }
  std::printf("plan %s (margin rule %s), written to %s\n", p.pass ? "PASS" : "FAIL",
              to_string(p.rule.kind), out.c_str());
}

QtMessageHandler qt_default_handler = nullptr;

// Qt's note that XDG_RUNTIME_DIR is unset (a shell without a login session) says nothing about
// the plan; every other message of Qt's goes where it always does.
void qt_messages(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if (message.startsWith(QLatin1String("QStandardPaths: "))) return;
  if (qt_default_handler) qt_default_handler(type, context, message);
}

// The PDF needs fonts, so a QGuiApplication; with no display the offscreen platform serves.
void run(const LiftPlanArgs& a, Context& ctx) {
  liftplan::require_plan_language(a.language);
  const MarginRule rule = margin_rule_of(a);
  const Config c = load_with_overrides(a.config);
  std::vector<std::string> inputs{a.config.path};
  if (!a.drives.empty()) inputs.push_back(a.drives);
  check_output_file(a.out, OutputFile{"--out", inputs});
  liftplan::PlanDocument doc;
  if (!a.drives.empty())
    doc.drives = liftplan::drive_summaries(drivers::load_drives_config(a.drives));
  std::optional<CommissioningRecord> record;
  if (!a.record.empty()) {
    record = read_commissioning_record(a.record, "--record");
    inputs.push_back(a.record);
    check_output_file(a.out, OutputFile{"--out", inputs});
  }
  const LiftPlan plan = plan_lift(c, rule, a.uncertainty);
  doc.plan = &plan;
  doc.record = record ? &*record : nullptr;
  doc.identity = liftplan::make_identity(a.config.path, a.drives);
  doc.language = QString::fromStdString(a.language);

  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  qt_default_handler = qInstallMessageHandler(qt_messages);
  int argc = 1;
  char name[] = "dualcrane";
  char* argv[] = {name, nullptr};
  QGuiApplication app(argc, argv);
  liftplan::write_lift_plan_pdf(doc, a.out, inputs);
  if (a.config.json) {
    auto j = plan_json(doc, a.out);
    // The record's numbers as its own file holds them.
    j["record"] = record ? nlohmann::json::parse(to_json_text(*record)) : nlohmann::json(nullptr);
    print_json(j);
  } else {
    print_summary(plan, a.out);
  }
  ctx.exit_code = kOk;
}

}  // namespace

void add_lift_plan_command(CLI::App& app, Context& ctx) {
  auto [cmd, a] = add_command<LiftPlanArgs>(
      app, ctx, "lift-plan",
      "Write the tandem lift plan (A4 PDF): each crane's static share and dynamic peak against "
      "its rating, the move, the shaper, the drives and a sign-off block",
      run);
  add_config_options(cmd, a->config);
  cmd->add_option("--out", a->out, "The plan's PDF (written whole or not at all)")
      ->required()
      ->type_name("PLAN.pdf");
  cmd->add_option("--drives", a->drives, "The drives file the lift runs on (listed and hashed)")
      ->type_name("DRIVES.json");
  cmd->add_option("--language", a->language, "The plan's language: en or zh_CN")->type_name("CODE");
  cmd->add_option("--record", a->record,
                  "Include the crane's commissioning record (calibrate --record-out): its "
                  "section in the PDF, its numbers under \"record\" in --json")
      ->type_name("CAL.json");
  cmd->add_option("--margin-rule", a->margin_rule,
                  "derating: dynamic peak <= rated load x crane.tandem_derating (default); "
                  "share: rated load >= (1 + --share-margin) x dynamic peak")
      ->type_name("RULE");
  cmd->add_option("--share-margin", a->share_margin,
                  "With --margin-rule share: the margin over the dynamic peak, 0 < X <= 1 "
                  "(default 0.20)")
      ->type_name("FRACTION");
  cmd->add_option("--rope-uncertainty", a->uncertainty.rope_fraction,
                  "The robustness map's rope lengths: the config's +- this fraction, "
                  "0 < X <= 0.5 (default 0.05)")
      ->type_name("FRACTION");
  cmd->add_option("--spacing-uncertainty", a->uncertainty.spacing_m,
                  "The robustness map's trolley spacings: the config's +- this, 0 < X <= 2 m "
                  "(default 0.3)")
      ->type_name("M");
}

}  // namespace dualcrane::cli
