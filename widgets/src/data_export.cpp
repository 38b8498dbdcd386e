// SPDX-License-Identifier: GPL-3.0-or-later
#include "data_export.hpp"

#include <qcustomplot.h>

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QUuid>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <system_error>

#include "dualcrane/config.hpp"
#include "run_series.hpp"

namespace dualcrane {

namespace {

const char* const kColumns[] = {
    "x1_m",       "x2_m",       "v1_m_s",   "a1_m_s2",  "dtheta1_deg", "dtheta2_deg", "dtheta3_deg",
    "tension1_n", "tension2_n", "force1_n", "force2_n", "payload_x_m", "payload_y_m"};

void write_sample(std::ostream& o, const SimSample& s, const Angles& eq) {
  o << ',' << s.x1 << ',' << s.x2 << ',' << s.v1 << ',' << s.a1 << ','
    << (s.theta1 - eq.theta1) * kDegPerRad << ',' << (s.theta2 - eq.theta2) * kDegPerRad << ','
    << (s.theta3 - eq.theta3) * kDegPerRad << ',' << s.tension1 << ',' << s.tension2 << ','
    << s.force1 << ',' << s.force2 << ',' << s.payload_x << ',' << s.payload_y;
}

QString temp_sibling(const QString& path) {
  const QFileInfo fi(path);
  return fi.absolutePath() + QStringLiteral("/.") + fi.fileName() + QStringLiteral(".") +
         QUuid::createUuid().toString(QUuid::Id128).left(12) + QStringLiteral(".part");
}

std::filesystem::path fs_path(const QString& p) {
  return std::filesystem::path(QFile::encodeName(p).toStdString());
}

}  // namespace

std::string preview_csv(const PreviewResult& r) {
  std::ostringstream o;
  o << std::setprecision(12);
  o << "# dualcrane preview: shaper " << to_string(r.config.shaper.type);
  // A custom sequence was designed for no period of the case: the one it is judged against.
  if (r.config.shaper.type == ShaperType::Custom)
    o << ", judged against period " << r.shaped.reference_period_s << " s\n";
  else
    o << ", design period " << r.shaped.design_period_s << " s\n";
  o << "t_s";
  for (const char* run : {"unshaped_", "shaped_"}) {
    for (const char* c : kColumns) o << ',' << run << c;
  }
  o << '\n';
  const auto& u = r.unshaped.sim.samples;
  const auto& s = r.shaped.sim.samples;
  const std::size_t n = std::min(u.size(), s.size());
  for (std::size_t i = 0; i < n; ++i) {
    o << u[i].t;
    write_sample(o, u[i], r.unshaped.sim.equilibrium);
    write_sample(o, s[i], r.shaped.sim.equilibrium);
    o << '\n';
  }
  return o.str();
}

void write_text_atomically(const QString& path, const std::string& text) {
  write_file_atomically(QFile::encodeName(path).toStdString(), text);
}

bool export_plot(QCustomPlot* plot, const QString& path, QString* error, int width, int height) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  const QString tmp = temp_sibling(path);
  // A plot on a tab never shown has no real size yet; export it at a print-friendly one.
  const bool shown = plot->isVisible() && plot->width() >= 400 && plot->height() >= 300;
  if (width <= 0) width = shown ? plot->width() : 1200;
  if (height <= 0) height = shown ? plot->height() : 800;
  bool ok = false;
  if (suffix == QLatin1String("pdf")) {
    ok = plot->savePdf(tmp, width, height, QCP::epNoCosmetic, QStringLiteral("dualcrane-studio"),
                       plot->objectName());
  } else if (suffix == QLatin1String("png")) {
    ok = plot->savePng(tmp, width, height, 2.0);
  } else {
    if (error) {
      *error = QCoreApplication::translate("dualcrane::Export",
                                           "Unknown image type \"%1\": use .png or .pdf.")
                   .arg(suffix);
    }
    return false;
  }
  std::error_code ec;
  if (ok) std::filesystem::rename(fs_path(tmp), fs_path(path), ec);
  if (!ok || ec) {
    std::filesystem::remove(fs_path(tmp), ec);
    if (error) {
      *error = QCoreApplication::translate("dualcrane::Export", "Could not write %1.").arg(path);
    }
    return false;
  }
  return true;
}

}  // namespace dualcrane
