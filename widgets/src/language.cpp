// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/language.hpp"

#include <QCoreApplication>
#include <QEvent>
#include <QLibraryInfo>

namespace dualcrane {

LanguageSwitcher::LanguageSwitcher(QObject* parent) : QObject(parent) {
  paths_ << QStringLiteral(":/i18n");
}

LanguageSwitcher::~LanguageSwitcher() {
  if (app_) QCoreApplication::removeTranslator(app_.get());
  if (qt_) QCoreApplication::removeTranslator(qt_.get());
}

QStringList LanguageSwitcher::available() {
  return {QStringLiteral("en"), QStringLiteral("zh_CN")};
}

QString LanguageSwitcher::nativeName(const QString& code) {
  if (code == QLatin1String("zh_CN")) return QStringLiteral("简体中文");
  return QStringLiteral("English");
}

bool LanguageSwitcher::setLanguage(const QString& code) {
  if (!available().contains(code)) return false;
  const bool english = code == QLatin1String("en");
  // Load before removing anything: a failed switch keeps the current language.
  auto app = std::make_unique<QTranslator>();
  bool found = false;
  for (const QString& dir : paths_) {
    if (app->load(QStringLiteral("dualcrane_") + code, dir)) {
      found = true;
      break;
    }
  }
  if (!found && !english) return false;
  auto qt = std::make_unique<QTranslator>();
  const bool qt_found = !english && qt->load(QStringLiteral("qtbase_") + code,
                                             QLibraryInfo::path(QLibraryInfo::TranslationsPath));

  // Installing and removing translators is what sends LanguageChange to every widget.
  if (app_) QCoreApplication::removeTranslator(app_.get());
  if (qt_) QCoreApplication::removeTranslator(qt_.get());
  app_.reset();
  qt_.reset();
  if (found && QCoreApplication::installTranslator(app.get())) app_ = std::move(app);
  if (qt_found && QCoreApplication::installTranslator(qt.get())) qt_ = std::move(qt);
  language_ = code;
  // QApplication posts LanguageChange to each window; deliver it now, so that every text is in
  // the new language when this returns (a screenshot taken next must not mix the two).
  QCoreApplication::sendPostedEvents(nullptr, QEvent::LanguageChange);
  return true;
}

}  // namespace dualcrane
