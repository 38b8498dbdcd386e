// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QStringList>
#include <QTranslator>
#include <memory>

namespace dualcrane {

// Switches the UI language at run time: installs the studio's catalogue (embedded under
// ":/i18n" by the application) and Qt's own, which sends LanguageChange to every widget.
class LanguageSwitcher : public QObject {
  Q_OBJECT

 public:
  explicit LanguageSwitcher(QObject* parent = nullptr);
  ~LanguageSwitcher() override;

  static QStringList available();                  // {"en", "zh_CN"}
  static QString nativeName(const QString& code);  // "English", "简体中文"

  // Where catalogues are looked for after ":/i18n" (tests point at the build tree).
  void addSearchPath(const QString& dir) { paths_.append(dir); }
  // English is the source language and always succeeds; another language fails (and leaves
  // the current one) when its catalogue is missing.
  bool setLanguage(const QString& code);
  QString language() const { return language_; }

 private:
  QStringList paths_;
  std::unique_ptr<QTranslator> app_;
  std::unique_ptr<QTranslator> qt_;
  QString language_ = QStringLiteral("en");
};

}  // namespace dualcrane
