// SPDX-License-Identifier: GPL-3.0-or-later
#include "drive_settings_form.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <string_view>

#include "drive_names.hpp"
#include "drive_speed_form.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "theme.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

using namespace drivers;

namespace {

// A spin box over `r` at `decimals`: an exclusive bound is the next value the box can show.
void setRange(QDoubleSpinBox* sb, const NumberRange& r, int decimals) {
  const double step = std::pow(10.0, -decimals);
  sb->setDecimals(decimals);
  sb->setRange(r.lo_inclusive ? r.lo : r.lo + step, r.hi_inclusive ? r.hi : r.hi - step);
}

void setBox(QAbstractSpinBox* b, double v) {
  if (auto* d = qobject_cast<QDoubleSpinBox*>(b))
    d->setValue(v);
  else
    static_cast<QSpinBox*>(b)->setValue(static_cast<int>(std::lround(v)));
}

double boxValue(const QAbstractSpinBox* b) {
  if (const auto* d = qobject_cast<const QDoubleSpinBox*>(b)) return d->value();
  return static_cast<const QSpinBox*>(b)->value();
}

// The transport combo's items, in its order: Sim, Tcp, Rtu.
const char* const kTransportNames[3] = {
    QT_TRANSLATE_NOOP("dualcrane::DriveSettingsForm", "Simulated (built-in)"),
    QT_TRANSLATE_NOOP("dualcrane::DriveSettingsForm", "Modbus TCP"),
    QT_TRANSLATE_NOOP("dualcrane::DriveSettingsForm", "Modbus RTU")};

// A profile chosen here brings its register layout (scaled to the drive's reference speed); on
// the simulator, whose trolleys serve their positions as encoders, a position sensor where the
// layout has no position. A real drive's sensors are its file's to say.
void apply_profile(drivers::DriveConfig& d, drivers::ProfileId id) {
  if (d.profile == id) return;
  d.use_profile(id);
  if (d.transport == Transport::Sim && !d.registers.actual_position && !d.position_sensor)
    d.position_sensor = drivers::PositionSensor{};
  if (d.transport == Transport::Sim && !d.registers.comm_timeout)
    d.fieldbus_loss_stop_in_drive = true;  // in-process: the drive dies with this program
}

}  // namespace

DriveSettingsForm::DriveSettingsForm(QWidget* parent) : QGroupBox(parent) {
  setObjectName(QStringLiteral("driveSettings"));
  auto* grid = new QGridLayout(this);
  int row = 0;
  // Two pages, not four columns: the Drives tab's column is too narrow for the hoists beside
  // the trolleys at 1280 x 720.
  pages_ = named<QTabWidget>(this, QStringLiteral("driveSettingsPages"));
  // No frame and no margins of their own: the pages take no width from the console's column.
  pages_->setDocumentMode(true);
  pages_->addTab(buildDrivesPage(0), QString());
  pages_->addTab(buildDrivesPage(2), QString());
  grid->addWidget(pages_, row++, 0, 1, 4);
  row = addPairRows(grid, row);
  speed_ = new DriveSpeedForm(this);
  grid->addWidget(speed_, row++, 0, 1, 4);
  connect(speed_, &DriveSpeedForm::edited, this, [this] { changed(false); });
  addDrivesFileButtons(grid, row);
  retranslate();
  setLimitsLocked(true);
  showHoists();
}

// The page of drive(first) and drive(first + 1): each one's transport, then their limits side
// by side; the hoists' page begins with whether there are hoist drives and ends with their rope
// mappings.
QWidget* DriveSettingsForm::buildDrivesPage(std::size_t first) {
  const bool hoists = first == 2;
  auto* page = new QWidget(this);
  auto* lay = new QVBoxLayout(page);
  lay->setContentsMargins(0, lay->contentsMargins().top(), 0, 0);
  auto* columns = new QWidget(page);
  if (hoists) {
    has_hoists_ = named<QCheckBox>(page, QStringLiteral("hoistDrives"));
    lay->addWidget(has_hoists_);
    hoist_columns_ = columns;
    connect(has_hoists_, &QCheckBox::toggled, this, [this] {
      showHoists();
      changed(false);
    });
  }
  lay->addWidget(columns);
  lay->addStretch(1);
  auto* grid = new QGridLayout(columns);
  grid->setContentsMargins(0, 0, 0, 0);
  int row = 0;
  for (std::size_t i = first; i < first + 2; ++i) row = addTransportRows(grid, row, i);
  row = addLimitRows(grid, row, first);
  if (hoists) addRopeRows(grid, row);
  return page;
}

// Drive i's transport: its combo and unit id on one row, below them the page of settings
// that transport needs (none for the built-in simulator, host and port, device and line).
int DriveSettingsForm::addTransportRows(QGridLayout* grid, int row, std::size_t i) {
  TransportRow& r = transports_[i];
  r.title = new QLabel(this);
  r.transport = named<QComboBox>(this, "transport" + QString::number(i + 1));
  r.transport->addItem(QString(), static_cast<int>(Transport::Sim));
  r.transport->addItem(QString(), static_cast<int>(Transport::Tcp));
  r.transport->addItem(QString(), static_cast<int>(Transport::Rtu));
  r.profile = new QComboBox(this);
  r.profile->setObjectName("profile" + QString::number(i + 1));
  // Its long names must not widen the form at 1280 x 720: shortened in the box, whole in its list.
  r.profile->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  r.profile->setMinimumContentsLength(10);
  for (const drivers::DriveProfile& p : drivers::all_profiles())
    r.profile->addItem(QString(), static_cast<int>(p.id));
  r.page = new QStackedWidget(this);
  r.sim = new QLabel(this);
  r.sim->setStyleSheet(theme::text_style(theme::kMuted));
  r.page->addWidget(r.sim);
  r.page->addWidget(buildTcpPage(r));
  r.page->addWidget(buildRtuPage(r));
  r.unit = new QSpinBox(this);
  r.unit->setRange(1, 247);
  grid->addWidget(r.title, row, 0);
  grid->addWidget(r.transport, row, 1, 1, 2);
  grid->addWidget(r.unit, row++, 3);
  grid->addWidget(r.page, row, 1, 1, 2);
  grid->addWidget(r.profile, row++, 3);
  connect(r.transport, &QComboBox::currentIndexChanged, this, [this, &r](int idx) {
    r.page->setCurrentIndex(idx);
    r.unit->setEnabled(idx != 0);
    changed(false);
  });
  for (QLineEdit* e : {r.host, r.device})
    connect(e, &QLineEdit::textEdited, this, [this] { changed(false); });
  for (QSpinBox* s : {r.port, r.unit})
    connect(s, &QSpinBox::valueChanged, this, [this] { changed(false); });
  for (QComboBox* c : {r.baud, r.parity, r.profile})
    connect(c, &QComboBox::currentIndexChanged, this, [this] { changed(false); });
  return row;
}

QWidget* DriveSettingsForm::buildTcpPage(TransportRow& r) {
  auto* tcp = new QWidget(this);
  auto* lay = new QHBoxLayout(tcp);
  lay->setContentsMargins(0, 0, 0, 0);
  r.host = new QLineEdit(this);
  r.port = new QSpinBox(this);
  r.port->setRange(1, 65535);
  lay->addWidget(r.host, 1);
  lay->addWidget(r.port);
  return tcp;
}

QWidget* DriveSettingsForm::buildRtuPage(TransportRow& r) {
  auto* rtu = new QWidget(this);
  auto* lay = new QHBoxLayout(rtu);
  lay->setContentsMargins(0, 0, 0, 0);
  r.device = new QLineEdit(this);
  r.device->setPlaceholderText(QStringLiteral("/dev/ttyUSB0"));
  r.baud = new QComboBox(this);
  for (int b : {9600, 19200, 38400, 57600, 115200}) r.baud->addItem(QString::number(b), b);
  r.parity = new QComboBox(this);
  for (const char* p : {"N", "E", "O"}) r.parity->addItem(QString(), QString::fromLatin1(p));
  lay->addWidget(r.device, 1);
  lay->addWidget(r.baud);
  lay->addWidget(r.parity);
  return rtu;
}

// A number's box over its range: whole numbers in an integer box. A limit edited means the
// settings are no longer the defaults. An optional number (a supervision off, a jog speed that
// is the maximum speed) is unset at 0, below its range.
QAbstractSpinBox* DriveSettingsForm::numberBox(const NumberRange& r, int decimals, double step,
                                               bool limit, bool optional) {
  if (decimals == 0) {
    auto* sb = new QSpinBox(this);
    sb->setRange(static_cast<int>(r.lo), static_cast<int>(r.hi));
    sb->setSingleStep(static_cast<int>(step));
    connect(sb, &QSpinBox::valueChanged, this, [this, limit] { changed(limit); });
    return sb;
  }
  auto* sb = new QDoubleSpinBox(this);
  setRange(sb, r, decimals);
  if (optional) sb->setMinimum(0);
  sb->setSingleStep(step);
  connect(sb, &QDoubleSpinBox::valueChanged, this, [this, limit] { changed(limit); });
  return sb;
}

// The limits of drive(first) and drive(first + 1) in their own columns, one row per number the
// table shows per drive; both pages take the table's rows in its order (limits_[k] is row k of
// either page, its boxes "limit<k>_<drive>").
int DriveSettingsForm::addLimitRows(QGridLayout* grid, int row, std::size_t first) {
  PageTitles& t = titles_[first / 2];
  t.limits = new QLabel(this);
  grid->addWidget(t.limits, row, 0);
  for (std::size_t c = 0; c < 2; ++c) {
    t.columns[c] = new QLabel(this);
    grid->addWidget(t.columns[c], row, static_cast<int>(c) + 1);
  }
  ++row;
  std::size_t k = 0;
  for (const NumberField<DriveLimits>& f : fields::kLimits) {
    if (f.tab != DriveTabPlace::PerTrolley) continue;
    if (first == 0) limits_.push_back(LimitRow{&f, {}, {}});
    LimitRow& lr = limits_[k];
    lr.labels[first / 2] = new QLabel(this);
    grid->addWidget(lr.labels[first / 2], row, 0);
    for (std::size_t i = first; i < first + 2; ++i) {
      lr.boxes[i] = numberBox(*f.range, f.decimals, f.step, true, f.optional != nullptr);
      lr.boxes[i]->setObjectName(QStringLiteral("limit%1_%2").arg(k).arg(i + 1));
      grid->addWidget(lr.boxes[i], row, static_cast<int>(i - first) + 1);
    }
    ++k;
    ++row;
  }
  return row;
}

// Each hoist's rope mapping (rope = direction * position + offset_m): the table's numbers
// ("rope<k>_<drive>"), then the sign, which the table does not hold.
void DriveSettingsForm::addRopeRows(QGridLayout* grid, int row) {
  std::size_t k = 0;
  for (const NumberField<RopeMapping>& f : fields::kRopeMapping) {
    if (f.tab != DriveTabPlace::PerTrolley) continue;
    RopeRow rr{&f, {}, {}};
    rr.labels[1] = new QLabel(this);
    grid->addWidget(rr.labels[1], row, 0);
    for (std::size_t i = 2; i < kDrives; ++i) {
      rr.boxes[i] = numberBox(*f.range, f.decimals, f.step, true, f.optional != nullptr);
      rr.boxes[i]->setObjectName(QStringLiteral("rope%1_%2").arg(k).arg(i + 1));
      grid->addWidget(rr.boxes[i], row, static_cast<int>(i) - 1);
    }
    ropes_.push_back(rr);
    ++k;
    ++row;
  }
  rope_direction_label_ = new QLabel(this);
  grid->addWidget(rope_direction_label_, row, 0);
  for (std::size_t h = 0; h < 2; ++h) {
    QComboBox*& c = rope_directions_[h];
    c = named<QComboBox>(this, QStringLiteral("ropeDirection%1").arg(h + 3));
    c->addItem(QString(), 1);
    c->addItem(QString(), -1);
    grid->addWidget(c, row, static_cast<int>(h) + 1);
    connect(c, &QComboBox::currentIndexChanged, this, [this] { changed(true); });
  }
}

// The numbers the pair shares (spacing error limit, cycle period, the swing and tilt limits),
// their unit as a suffix. The cycle period is a timing, not a limit: it leaves the built-in rig
// following D.
int DriveSettingsForm::addPairRows(QGridLayout* grid, int row) {
  for (const NumberField<DrivesConfig>& f : fields::kTop) {
    if (f.tab != DriveTabPlace::Pair) continue;
    const bool limit = std::string_view(f.key) != "cycle_period_ms";
    PairRow pr{&f, new QLabel(this),
               numberBox(*f.range, f.decimals, f.step, limit, f.optional != nullptr)};
    pr.box->setObjectName(QStringLiteral("pair_%1").arg(QString::fromLatin1(f.key)));
    if (auto* d = qobject_cast<QDoubleSpinBox*>(pr.box))
      d->setSuffix(QLatin1Char(' ') + QString::fromLatin1(f.range->unit));
    else
      static_cast<QSpinBox*>(pr.box)->setSuffix(QLatin1Char(' ') +
                                                QString::fromLatin1(f.range->unit));
    grid->addWidget(pr.label, row, 0);
    grid->addWidget(pr.box, row++, 1);
    pair_.push_back(pr);
  }
  return row;
}

void DriveSettingsForm::addDrivesFileButtons(QGridLayout* grid, int row) {
  load_button_ = new QPushButton(this);
  save_button_ = new QPushButton(this);
  grid->addWidget(load_button_, row, 1);
  grid->addWidget(save_button_, row, 2);
  connect(save_button_, &QPushButton::clicked, this, &DriveSettingsForm::saveRequested);
}

void DriveSettingsForm::changed(bool limit) {
  if (!loading_) emit edited(limit);
}

void DriveSettingsForm::loadTransport(TransportRow& r, const DriveConfig& d) {
  r.transport->setCurrentIndex(std::max(0, r.transport->findData(static_cast<int>(d.transport))));
  r.page->setCurrentIndex(r.transport->currentIndex());
  r.unit->setEnabled(d.transport != Transport::Sim);
  r.host->setText(QString::fromStdString(d.tcp.host));
  r.port->setValue(d.tcp.port);
  r.device->setText(QString::fromStdString(d.serial.device));
  const int baud = static_cast<int>(d.serial.format.baud);
  if (r.baud->findData(baud) < 0) r.baud->addItem(QString::number(baud), baud);
  r.baud->setCurrentIndex(r.baud->findData(baud));
  r.parity->setCurrentIndex(
      std::max(0, r.parity->findData(QString(QChar::fromLatin1(d.serial.format.parity)))));
  r.unit->setValue(d.unit_id);
  r.profile->setCurrentIndex(std::max(0, r.profile->findData(static_cast<int>(d.profile))));
}

void DriveSettingsForm::load(const DrivesConfig& cfg) {
  loading_ = true;
  for (std::size_t i = 0; i < kDrives; ++i) paths_[i] = cfg.path(static_cast<int>(i));
  DrivesConfig shown = cfg;
  if (!shown.hoists) add_sim_hoists(shown, new_hoist_ropes_);  // what turning them on adds
  for (std::size_t i = 0; i < kDrives; ++i) {
    const DriveConfig& d = shown.drive(static_cast<int>(i));
    loadTransport(transports_[i], d);
    for (const LimitRow& lr : limits_) setBox(lr.boxes[i], lr.field->get(d.limits).value_or(0));
  }
  for (std::size_t h = 0; h < 2; ++h) {
    const RopeMapping& m = (*shown.hoists)[h].rope;
    for (const RopeRow& rr : ropes_) setBox(rr.boxes[h + 2], rr.field->get(m).value_or(0));
    rope_directions_[h]->setCurrentIndex(std::max(0, rope_directions_[h]->findData(m.direction)));
  }
  has_hoists_->setChecked(cfg.hoists.has_value());
  for (const PairRow& pr : pair_) setBox(pr.box, pr.field->get(cfg).value_or(0));
  speed_->load(cfg);
  loading_ = false;
  showHoists();
}

void DriveSettingsForm::follow(const DrivesConfig& cfg) {
  // Hoist drives turned on here stand after the trolleys in the file: their issues are named so.
  for (std::size_t i = 0; i < kDrives; ++i) paths_[i] = cfg.path(static_cast<int>(i));
  speed_->follow(cfg);
}

void DriveSettingsForm::showIssues(const std::vector<ValidationIssue>& issues) {
  speed_->showIssues(issues);
  issues_.clear();
  // The issue named `field`, if any, at `w`; `label` the table's (context DriveNames), if any.
  const auto mark = [&](const QWidget* w, const std::string& field, const char* label) {
    const auto it = std::find_if(issues.begin(), issues.end(),
                                 [&](const ValidationIssue& v) { return v.field == field; });
    if (it == issues.end()) return;
    FieldSpec spec;
    spec.label = QByteArray(label ? label : "");
    spec.context = "dualcrane::DriveNames";
    issues_[w] = issue_text(*it, label ? &spec : nullptr);
  };
  for (std::size_t i = 0; i < kDrives; ++i) {
    const std::string& p = paths_[i];
    mark(transports_[i].unit, p + ".unit_id", nullptr);
    for (const LimitRow& lr : limits_)
      mark(lr.boxes[i], p + ".limits." + lr.field->key, lr.field->label);
    if (!DrivesConfig::is_hoist(static_cast<int>(i))) continue;
    for (const RopeRow& rr : ropes_)
      mark(rr.boxes[i], p + ".rope_length." + rr.field->key, rr.field->label);
    mark(rope_directions_[i - 2], p + ".rope_length.direction", nullptr);
  }
  for (const PairRow& pr : pair_) mark(pr.box, pr.field->key, pr.field->label);
  retranslateLockTips();
}

namespace {

// A table's number from its box; an optional one unset at 0 (off, or the default it stands
// for).
template <class Owner>
void set_from_box(const NumberField<Owner>& f, Owner& o, const QAbstractSpinBox* b) {
  const double v = boxValue(b);
  if (f.optional && v == 0)
    *f.optional(o) = std::nullopt;
  else
    f.set(o, v);
}

}  // namespace

void DriveSettingsForm::applyDrive(std::size_t i, DriveConfig& d) const {
  const TransportRow& r = transports_[i];
  d.transport = static_cast<Transport>(r.transport->currentData().toInt());
  d.tcp.host = r.host->text().trimmed().toStdString();
  d.tcp.port = static_cast<std::uint16_t>(r.port->value());
  d.serial.device = r.device->text().trimmed().toStdString();
  d.serial.format.baud = static_cast<unsigned>(r.baud->currentData().toInt());
  d.serial.format.parity = r.parity->currentData().toString().at(0).toLatin1();
  d.unit_id = static_cast<std::uint8_t>(r.unit->value());
  apply_profile(d, static_cast<drivers::ProfileId>(r.profile->currentData().toInt()));
  for (const LimitRow& lr : limits_) set_from_box(*lr.field, d.limits, lr.boxes[i]);
}

DrivesConfig DriveSettingsForm::applied(DrivesConfig cfg) const {
  // The speed block first: a profile chosen now scales its speed words to that reference speed.
  speed_->apply(cfg);
  for (std::size_t i = 0; i < 2; ++i) applyDrive(i, cfg.drives[i]);
  if (!has_hoists_->isChecked()) {
    cfg.hoists.reset();
    cfg.file_index = {0, 1, 2, 3};  // the trolleys are the file's only drives now
  } else {
    // What the form does not show (names, the simulator's numbers) of new ones: the simulator's.
    if (!cfg.hoists) add_sim_hoists(cfg, new_hoist_ropes_);
    for (std::size_t h = 0; h < 2; ++h) {
      HoistDrive& hd = (*cfg.hoists)[h];
      applyDrive(h + 2, hd.drive);
      for (const RopeRow& rr : ropes_) set_from_box(*rr.field, hd.rope, rr.boxes[h + 2]);
      hd.rope.direction = rope_directions_[h]->currentData().toInt();
    }
  }
  for (const PairRow& pr : pair_) set_from_box(*pr.field, cfg, pr.box);
  return cfg;
}

// The hoists' columns while the cranes have hoist drives; greyed, they show what turning them
// on adds.
void DriveSettingsForm::showHoists() {
  hoist_columns_->setEnabled(has_hoists_->isChecked());
}

void DriveSettingsForm::setLimitsLocked(bool locked) {
  limits_locked_ = locked;
  const auto lock = [&](const auto& rows) {
    for (const auto& r : rows) {
      if (!r.field->commissioning) continue;
      for (QAbstractSpinBox* b : r.boxes)
        if (b) b->setEnabled(!locked);
    }
  };
  lock(limits_);
  lock(ropes_);
  // The sign is the rope mapping's as much as its offset.
  for (QComboBox* c : rope_directions_) c->setEnabled(!locked);
  // Hoist drives added are drives the controller then moves: the engineer's step too.
  if (has_hoists_) has_hoists_->setEnabled(!locked);
  for (const PairRow& pr : pair_)
    if (pr.field->commissioning) pr.box->setEnabled(!locked);
  retranslateLockTips();
}

// Each box's tool tip: its issue (its box tinted), else why a limit is locked.
void DriveSettingsForm::retranslateLockTips() {
  const QString lockTip =
      limits_locked_
          ? tr("A limit: changed only in commissioning mode (Drives tab), with the drives "
               "disconnected; each change is recorded.")
          : QString();
  const QString tint = QStringLiteral("background: %1;").arg(theme::css(theme::kErrorBack));
  const auto tip = [&](QWidget* w, bool commissioning) {
    const auto it = issues_.find(w);
    w->setToolTip(it != issues_.end() ? it->second : commissioning ? lockTip : QString());
    // Only when it changes: each new style sheet re-polishes the box, and the console shows
    // the issues at every recheck.
    const QString style = it != issues_.end() ? tint : QString();
    if (w->styleSheet() != style) w->setStyleSheet(style);
  };
  for (const LimitRow& lr : limits_)
    for (QAbstractSpinBox* b : lr.boxes) tip(b, lr.field->commissioning);
  for (const RopeRow& rr : ropes_)
    for (QAbstractSpinBox* b : rr.boxes)
      if (b) tip(b, rr.field->commissioning);
  for (QComboBox* c : rope_directions_) tip(c, true);
  for (const TransportRow& r : transports_) tip(r.unit, false);
  for (const PairRow& pr : pair_) tip(pr.box, pr.field->commissioning);
}

QString DriveSettingsForm::transportName(Transport t) {
  const int k = t == Transport::Sim ? 0 : t == Transport::Tcp ? 1 : 2;
  return tr(kTransportNames[k]);
}

// From the source text, not the combo's item: the console asks while a language switch reaches
// its widgets one by one, perhaps before this form.
QString DriveSettingsForm::transportText(std::size_t i) const {
  return tr(kTransportNames[std::max(0, transports_[i].transport->currentIndex())]);
}

void DriveSettingsForm::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QGroupBox::changeEvent(e);
}

void DriveSettingsForm::retranslate() {
  setTitle(tr("Drives"));
  pages_->setTabText(0, tr("Trolleys"));
  pages_->setTabText(1, tr("Hoists"));
  has_hoists_->setText(tr("Hoist drives (one per crane)"));
  has_hoists_->setToolTip(
      tr("Each crane's hoist as a drive of its own, its rope following its position. Turned on "
         "here: the built-in simulator's, at the case's ropes."));
  for (std::size_t i = 0; i < kDrives; ++i) {
    TransportRow& r = transports_[i];
    const bool hoist = DrivesConfig::is_hoist(static_cast<int>(i));
    r.title->setText(hoist ? tr("<b>Hoist %1</b>").arg(i - 1) : tr("<b>Trolley %1</b>").arg(i + 1));
    for (int k = 0; k < 3; ++k) r.transport->setItemText(k, tr(kTransportNames[k]));
    r.sim->setText(tr("In-process simulator, no hardware"));
    r.host->setPlaceholderText(tr("host"));
    r.parity->setItemText(0, tr("None"));
    r.parity->setItemText(1, tr("Even"));
    r.parity->setItemText(2, tr("Odd"));
    r.unit->setPrefix(tr("unit "));
    for (int k = 0; k < r.profile->count(); ++k) {
      const auto& p = drivers::all_profiles()[static_cast<std::size_t>(k)];
      r.profile->setItemText(k, drive_field_label(p.label));
      r.profile->setItemData(k, QString::fromLatin1(p.key), Qt::ToolTipRole);
    }
  }
  for (std::size_t c = 0; c < 2; ++c) {
    titles_[0].columns[c]->setText(tr("Trolley %1").arg(c + 1));
    titles_[1].columns[c]->setText(tr("Hoist %1").arg(c + 1));
  }
  for (PageTitles& t : titles_) t.limits->setText(tr("Limits"));
  for (const LimitRow& lr : limits_) {
    for (QLabel* l : lr.labels) l->setText(drive_field_label(lr.field->label));
    // The one optional limit, the jog speed: unset, a jog runs at the maximum speed.
    for (QAbstractSpinBox* b : lr.boxes)
      if (lr.field->optional) static_cast<QDoubleSpinBox*>(b)->setSpecialValueText(tr("max"));
  }
  for (const RopeRow& rr : ropes_) rr.labels[1]->setText(drive_field_label(rr.field->label));
  rope_direction_label_->setText(tr("Rope direction"));
  for (QComboBox* c : rope_directions_) {
    c->setItemText(0, tr("as counted"));
    c->setItemText(1, tr("reversed"));
  }
  for (const PairRow& pr : pair_) {
    pr.label->setText(drive_field_label(pr.field->label));
    if (pr.field->optional) static_cast<QDoubleSpinBox*>(pr.box)->setSpecialValueText(tr("off"));
  }
  retranslateLockTips();
  load_button_->setText(tr("Load drives file…"));
  save_button_->setText(tr("Save drives file…"));
}

}  // namespace dualcrane
