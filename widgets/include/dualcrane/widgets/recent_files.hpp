// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QStringList>

class QMenu;
class QSettings;

namespace dualcrane {

// The most recently opened or saved configs, newest first, kept in the settings and shown as a
// menu (Alt+digit friendly: "&1 name").
class RecentFiles : public QObject {
  Q_OBJECT

 public:
  static constexpr int kMax = 8;

  RecentFiles(QSettings* settings, QMenu* menu, QObject* parent = nullptr);
  void add(const QString& path);
  void remove(const QString& path);
  QStringList files() const { return files_; }
  void retranslate() { rebuild(); }

 signals:
  void openRequested(const QString& path);

 private:
  void rebuild();
  void store();

  QSettings* settings_;
  QMenu* menu_;
  QStringList files_;
};

}  // namespace dualcrane
