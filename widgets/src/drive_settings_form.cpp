// SPDX-License-Identifier: GPL-3.0-or-later
#include "drive_settings_form.hpp"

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
#include <algorithm>
#include <cmath>
#include <string_view>

#include "drive_names.hpp"
#include "drive_speed_form.hpp"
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
  for (std::size_t i = 0; i < 2; ++i) row = addTransportRows(grid, row, i);
  row = addLimitRows(grid, row);
  row = addPairRows(grid, row);
  speed_ = new DriveSpeedForm(this);
  grid->addWidget(speed_, row++, 0, 1, 4);
  connect(speed_, &DriveSpeedForm::edited, this, [this] { changed(false); });
  addDrivesFileButtons(grid, row);
  retranslate();
  setLimitsLocked(true);
}

// Trolley i's transport: its combo and unit id on one row, below them the page of settings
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
// settings are no longer the defaults.
QAbstractSpinBox* DriveSettingsForm::numberBox(const NumberRange& r, int decimals, double step,
                                               bool limit) {
  if (decimals == 0) {
    auto* sb = new QSpinBox(this);
    sb->setRange(static_cast<int>(r.lo), static_cast<int>(r.hi));
    sb->setSingleStep(static_cast<int>(step));
    connect(sb, &QSpinBox::valueChanged, this, [this, limit] { changed(limit); });
    return sb;
  }
  auto* sb = new QDoubleSpinBox(this);
  setRange(sb, r, decimals);
  sb->setSingleStep(step);
  connect(sb, &QDoubleSpinBox::valueChanged, this, [this, limit] { changed(limit); });
  return sb;
}

// Each trolley's limits in its own column, one row per number the table shows per trolley.
int DriveSettingsForm::addLimitRows(QGridLayout* grid, int row) {
  limits_title_ = new QLabel(this);
  grid->addWidget(limits_title_, row, 0);
  for (std::size_t i = 0; i < 2; ++i) {
    limits_columns_[i] = new QLabel(this);
    grid->addWidget(limits_columns_[i], row, static_cast<int>(i) + 1);
  }
  ++row;
  for (const NumberField<DriveLimits>& f : fields::kLimits) {
    if (f.tab != DriveTabPlace::PerTrolley) continue;
    LimitRow lr{&f, new QLabel(this), {}};
    grid->addWidget(lr.label, row, 0);
    for (std::size_t i = 0; i < 2; ++i) {
      lr.boxes[i] = numberBox(*f.range, f.decimals, f.step, true);
      lr.boxes[i]->setObjectName(QStringLiteral("limit%1_%2").arg(limits_.size()).arg(i + 1));
      grid->addWidget(lr.boxes[i], row, static_cast<int>(i) + 1);
    }
    limits_.push_back(lr);
    ++row;
  }
  return row;
}

// The numbers the pair shares (spacing error limit, cycle period, the swing and tilt limits),
// their unit as a suffix. The cycle period is a timing, not a limit: it leaves the built-in rig
// following D.
int DriveSettingsForm::addPairRows(QGridLayout* grid, int row) {
  for (const NumberField<DrivesConfig>& f : fields::kTop) {
    if (f.tab != DriveTabPlace::Pair) continue;
    const bool limit = std::string_view(f.key) != "cycle_period_ms";
    PairRow pr{&f, new QLabel(this), numberBox(*f.range, f.decimals, f.step, limit)};
    pr.box->setObjectName(QStringLiteral("pair_%1").arg(QString::fromLatin1(f.key)));
    // An optional supervision (the swing trip, the tilt limit) is off at 0, outside its range.
    if (f.optional) static_cast<QDoubleSpinBox*>(pr.box)->setMinimum(0);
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
  for (std::size_t i = 0; i < 2; ++i) {
    loadTransport(transports_[i], cfg.drives[i]);
    for (const LimitRow& lr : limits_)
      setBox(lr.boxes[i], lr.field->get(cfg.drives[i].limits).value_or(0));
  }
  for (const PairRow& pr : pair_) setBox(pr.box, pr.field->get(cfg).value_or(0));
  speed_->load(cfg);
  loading_ = false;
}

void DriveSettingsForm::follow(const DrivesConfig& cfg) {
  speed_->follow(cfg);
}

void DriveSettingsForm::showIssues(const std::vector<ValidationIssue>& issues) {
  speed_->showIssues(issues);
}

DrivesConfig DriveSettingsForm::applied(DrivesConfig cfg) const {
  // The speed block first: a profile chosen now scales its speed words to that reference speed.
  speed_->apply(cfg);
  for (std::size_t i = 0; i < 2; ++i) {
    DriveConfig& d = cfg.drives[i];
    const TransportRow& r = transports_[i];
    d.transport = static_cast<Transport>(r.transport->currentData().toInt());
    d.tcp.host = r.host->text().trimmed().toStdString();
    d.tcp.port = static_cast<std::uint16_t>(r.port->value());
    d.serial.device = r.device->text().trimmed().toStdString();
    d.serial.format.baud = static_cast<unsigned>(r.baud->currentData().toInt());
    d.serial.format.parity = r.parity->currentData().toString().at(0).toLatin1();
    d.unit_id = static_cast<std::uint8_t>(r.unit->value());
    apply_profile(d, static_cast<drivers::ProfileId>(r.profile->currentData().toInt()));
    for (const LimitRow& lr : limits_) lr.field->set(d.limits, boxValue(lr.boxes[i]));
  }
  for (const PairRow& pr : pair_) {
    const double v = boxValue(pr.box);
    if (pr.field->optional && v == 0)
      *pr.field->optional(cfg) = std::nullopt;  // off
    else
      pr.field->set(cfg, v);
  }
  return cfg;
}

void DriveSettingsForm::setLimitsLocked(bool locked) {
  limits_locked_ = locked;
  for (const LimitRow& lr : limits_) {
    if (!lr.field->commissioning) continue;
    for (QAbstractSpinBox* b : lr.boxes) b->setEnabled(!locked);
  }
  for (const PairRow& pr : pair_)
    if (pr.field->commissioning) pr.box->setEnabled(!locked);
  retranslateLockTips();
}

void DriveSettingsForm::retranslateLockTips() {
  const QString tip =
      limits_locked_
          ? tr("A limit: changed only in commissioning mode (Drives tab), with the drives "
               "disconnected; each change is recorded.")
          : QString();
  for (const LimitRow& lr : limits_)
    for (QAbstractSpinBox* b : lr.boxes) b->setToolTip(lr.field->commissioning ? tip : QString());
  for (const PairRow& pr : pair_) pr.box->setToolTip(pr.field->commissioning ? tip : QString());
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
  for (std::size_t i = 0; i < 2; ++i) {
    TransportRow& r = transports_[i];
    r.title->setText(tr("<b>Trolley %1</b>").arg(i + 1));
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
    limits_columns_[i]->setText(tr("Trolley %1").arg(i + 1));
  }
  limits_title_->setText(tr("Limits"));
  for (const LimitRow& lr : limits_) lr.label->setText(drive_field_label(lr.field->label));
  for (const PairRow& pr : pair_) {
    pr.label->setText(drive_field_label(pr.field->label));
    if (pr.field->optional) static_cast<QDoubleSpinBox*>(pr.box)->setSpecialValueText(tr("off"));
  }
  retranslateLockTips();
  load_button_->setText(tr("Load drives file…"));
  save_button_->setText(tr("Save drives file…"));
}

}  // namespace dualcrane
