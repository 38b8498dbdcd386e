// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QSize>
#include <QString>
#include <QStringList>

class QTextStream;

namespace dualcrane {

struct ScreenshotOptions {
  QString output;  // PNG path
  QString config;  // empty: the paper-simulation preset
  QSize size{1680, 1050};
  QString language = QStringLiteral("en");
  int tab = 0;  // which preview tab is in front
  int timeout_ms = 60000;
  QStringList translation_paths;
};

// `dualcrane-studio --screenshot`: the main window with its preview computed, grabbed to a PNG.
// Needs a QApplication (any platform, offscreen included). Returns the exit code: 0 written,
// 2 bad input (config, size, language; the message goes to `err`), 1 anything else.
int render_screenshot(const ScreenshotOptions& opt, QTextStream& err);

}  // namespace dualcrane
