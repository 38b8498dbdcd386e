// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/screenshot.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QPixmap>
#include <QSaveFile>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTextStream>
#include <QThread>
#include <QTimer>
#include <algorithm>
#include <optional>

#include "dualcrane/widgets/config_files.hpp"
#include "dualcrane/widgets/main_window.hpp"
#include "dualcrane/widgets/preview_controller.hpp"

namespace dualcrane {

namespace {

struct PreviewWait {
  bool failed = false;
  bool timed_out = false;
  QString failure;
};

// Shows `config` (the window's default case without) on the chosen tab at the chosen size and
// waits for its preview, or its failure, or the timeout.
PreviewWait show_and_wait(MainWindow& w, const std::optional<Config>& config,
                          const ScreenshotOptions& opt) {
  QEventLoop loop;
  PreviewWait out;
  // Only the newest request counts: the window previews its default case before `config`.
  const auto current = [&w] {
    return w.shownPreview() &&
           w.shownPreview()->generation == w.previewController()->requestedGeneration();
  };
  QObject::connect(&w, &MainWindow::previewShown, &loop, [&] {
    if (current()) loop.quit();
  });
  QObject::connect(w.previewController(), &PreviewController::failed, &loop,
                   [&](const QString&, const QString& message) {
                     out.failed = true;
                     out.failure = message;
                     loop.quit();
                   });
  QTimer::singleShot(opt.timeout_ms, &loop, [&] {
    out.timed_out = true;
    loop.quit();
  });

  // Opened as the user opens it, so the title and the status line name the file.
  if (config) w.openConfig(opt.config);
  w.tabs()->setCurrentIndex(std::clamp(opt.tab, 0, w.tabs()->count() - 1));
  w.resize(opt.size);
  w.show();
  if (!current()) loop.exec();
  return out;
}

// Layout, the plots' first paint and their coalesced replots (timers of some 40 ms) settle
// within a few hundred ms of the event loop.
void settle() {
  QElapsedTimer settle;
  settle.start();
  while (settle.elapsed() < 300) {
    QApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(5);
  }
}

}  // namespace

int render_screenshot(const ScreenshotOptions& opt, QTextStream& err) {
  if (opt.output.isEmpty()) {
    err << "dualcrane-studio: --screenshot needs a file name\n";
    return 2;
  }
  std::optional<Config> config;
  if (!opt.config.isEmpty()) {
    try {
      config = load_config_file(opt.config);
    } catch (const std::exception& e) {
      err << "dualcrane-studio: " << QString::fromUtf8(e.what()) << '\n';
      return 2;
    }
  }
  // A throwaway settings file: a screenshot neither reads nor changes the user's layout.
  QTemporaryDir scratch;
  MainWindowOptions wo;
  wo.settings_path = scratch.filePath(QStringLiteral("screenshot.ini"));
  wo.restore_session = false;
  wo.persist = false;
  wo.translation_paths = opt.translation_paths;
  MainWindow w(wo);
  if (opt.language != QLatin1String("en") && !w.setLanguage(opt.language)) {
    err << "dualcrane-studio: no translation for language \"" << opt.language << "\"\n";
    return 2;
  }
  const PreviewWait waited = show_and_wait(w, config, opt);
  if (waited.failed) {
    // The values parse and validate, but this case cannot be simulated: still bad input.
    err << "dualcrane-studio: " << waited.failure << '\n';
    return 2;
  }
  if (waited.timed_out) {
    err << "dualcrane-studio: timed out after " << opt.timeout_ms
        << " ms waiting for the preview\n";
    return 1;
  }
  settle();
  const QPixmap shot = w.grab();
  QSaveFile out(opt.output);
  if (shot.isNull() || !out.open(QIODevice::WriteOnly) || !shot.save(&out, "PNG") ||
      !out.commit()) {
    err << "dualcrane-studio: could not write " << opt.output << '\n';
    return 1;
  }
  return 0;
}

}  // namespace dualcrane
