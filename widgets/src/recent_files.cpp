// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/recent_files.hpp"

#include <QAction>
#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace dualcrane {

namespace {
const QString kKey = QStringLiteral("files/recent");
}

RecentFiles::RecentFiles(QSettings* settings, QMenu* menu, QObject* parent)
    : QObject(parent), settings_(settings), menu_(menu) {
  files_ = settings_->value(kKey).toStringList();
  while (files_.size() > kMax) files_.removeLast();
  rebuild();
}

void RecentFiles::add(const QString& path) {
  if (path.startsWith(QLatin1String(":/"))) return;  // presets have their own menu
  const QString abs = QFileInfo(path).absoluteFilePath();
  files_.removeAll(abs);
  files_.prepend(abs);
  while (files_.size() > kMax) files_.removeLast();
  store();
  rebuild();
}

void RecentFiles::remove(const QString& path) {
  files_.removeAll(QFileInfo(path).absoluteFilePath());
  store();
  rebuild();
}

void RecentFiles::store() {
  settings_->setValue(kKey, files_);
}

void RecentFiles::rebuild() {
  menu_->clear();
  int n = 0;
  for (const QString& f : files_) {
    ++n;
    const QString text = n < 10 ? QStringLiteral("&%1  %2").arg(n).arg(QFileInfo(f).fileName())
                                : QFileInfo(f).fileName();
    QAction* a = menu_->addAction(text);
    a->setToolTip(QDir::toNativeSeparators(f));
    a->setStatusTip(QDir::toNativeSeparators(f));
    connect(a, &QAction::triggered, this, [this, f] { emit openRequested(f); });
  }
  if (files_.isEmpty()) {
    QAction* none = menu_->addAction(tr("(none)"));
    none->setEnabled(false);
  } else {
    menu_->addSeparator();
    connect(menu_->addAction(tr("&Clear list")), &QAction::triggered, this, [this] {
      files_.clear();
      store();
      rebuild();
    });
  }
}

}  // namespace dualcrane
