// SPDX-License-Identifier: GPL-3.0-or-later
// dualcrane-studio: the operator and tuning application.
#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QRegularExpression>
#include <QTextStream>
#include <cstdio>
#include <optional>
#include <variant>

#include "dualcrane/widgets/main_window.hpp"
#include "dualcrane/widgets/screenshot.hpp"
#include "dualcrane/widgets/soft_modal.hpp"

namespace {

constexpr int kBadInput = 2;

bool parse_size(const QString& text, QSize* out) {
  static const QRegularExpression re(QStringLiteral("^(\\d{2,5})x(\\d{2,5})$"));
  const auto m = re.match(text);
  if (!m.hasMatch()) return false;
  *out = QSize(m.captured(1).toInt(), m.captured(2).toInt());
  return true;
}

}  // namespace

// The offscreen platform says this once per window; it is no news to anyone reading the output
// of a --screenshot run in CI.
void quiet_offscreen(QtMsgType type, const QMessageLogContext& ctx, const QString& msg) {
  if (msg.contains(QLatin1String("does not support propagateSizeHints"))) return;
  QTextStream(stderr) << qFormatLogMessage(type, ctx, msg) << '\n';
}

namespace {

void set_identity() {
  QCoreApplication::setOrganizationName(QStringLiteral("dualcrane"));
  QCoreApplication::setApplicationName(QStringLiteral("dualcrane-studio"));
  QCoreApplication::setApplicationVersion(QStringLiteral(DUALCRANE_VERSION));
  QGuiApplication::setApplicationDisplayName(QStringLiteral("dualcrane studio"));
  QGuiApplication::setDesktopFileName(QStringLiteral("dualcrane-studio"));
  QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/dualcrane-studio.png")));
  // One look on every desktop, so screenshots in the docs match what operators see.
  QApplication::setStyle(QStringLiteral("Fusion"));
}

// The command line, parsed once: the config to open, the language, and a screenshot to render
// instead of opening the window.
struct StudioArgs {
  QString config, language;
  std::optional<dualcrane::ScreenshotOptions> screenshot;
};

// The screenshot's options from the parser (false: bad input, said on `err`).
bool screenshot_options(const QCommandLineParser& parser, const QCommandLineOption& size,
                        const QCommandLineOption& tab, QTextStream& err,
                        dualcrane::ScreenshotOptions* opt) {
  if (!parse_size(parser.value(size), &opt->size)) {
    err << "dualcrane-studio: --size must look like 1680x1050, got \"" << parser.value(size)
        << "\"\n";
    return false;
  }
  bool ok = false;
  opt->tab = parser.value(tab).toInt(&ok) - 1;
  if (!ok || opt->tab < 0 || opt->tab > 6) {
    err << "dualcrane-studio: --tab must be 1 to 7, got \"" << parser.value(tab) << "\"\n";
    return false;
  }
  return true;
}

// The arguments, or the exit code when they are bad (help and version exit here).
std::variant<StudioArgs, int> parse_arguments(QTextStream& err) {
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Anti-swing input shaping for two overhead cranes carrying one payload (Lu, Wu, Fang, Sun "
      "2018): tune the shaper, preview the move, run it on the drives (simulated by default)."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("config"),
                               QStringLiteral("Configuration to open (the CLI's JSON format)."),
                               QStringLiteral("[CONFIG]"));
  const QCommandLineOption screenshot(
      QStringLiteral("screenshot"),
      QStringLiteral("Render the main window with the preview computed to FILE (PNG) and exit."),
      QStringLiteral("FILE"));
  const QCommandLineOption size(QStringLiteral("size"),
                                QStringLiteral("Window size for --screenshot (default 1680x1050)."),
                                QStringLiteral("WxH"), QStringLiteral("1680x1050"));
  const QCommandLineOption tab(
      QStringLiteral("tab"),
      QStringLiteral("Preview tab in front for --screenshot, 1-7 (default 1)."),
      QStringLiteral("N"), QStringLiteral("1"));
  const QCommandLineOption language(QStringLiteral("language"),
                                    QStringLiteral("User interface language: en or zh_CN."),
                                    QStringLiteral("CODE"));
  parser.addOptions({screenshot, size, tab, language});
  if (!parser.parse(QCoreApplication::arguments())) {
    err << "dualcrane-studio: " << parser.errorText() << "\n";
    return kBadInput;
  }
  if (parser.isSet(QStringLiteral("help"))) parser.showHelp(0);
  if (parser.isSet(QStringLiteral("version"))) parser.showVersion();
  const QStringList args = parser.positionalArguments();
  if (args.size() > 1) {
    err << "dualcrane-studio: at most one configuration file, got " << args.size() << "\n";
    return kBadInput;
  }
  StudioArgs out;
  out.config = args.value(0);
  out.language = parser.value(language);
  if (parser.isSet(screenshot)) {
    dualcrane::ScreenshotOptions opt;
    opt.output = parser.value(screenshot);
    opt.config = out.config;
    if (!out.language.isEmpty()) opt.language = out.language;
    if (!screenshot_options(parser, size, tab, err, &opt)) return kBadInput;
    out.screenshot = opt;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  qInstallMessageHandler(quiet_offscreen);
  QApplication app(argc, argv);
  set_identity();
  QTextStream err(stderr);
  const auto parsed = parse_arguments(err);
  if (const int* code = std::get_if<int>(&parsed)) return *code;
  const StudioArgs& a = std::get<StudioArgs>(parsed);
  if (a.screenshot) return dualcrane::render_screenshot(*a.screenshot, err);

  dualcrane::MainWindow window;
  if (!a.language.isEmpty() && !window.setLanguage(a.language)) {
    err << "dualcrane-studio: no translation for language \"" << a.language << "\"\n";
    return kBadInput;
  }
  window.show();
  if (!a.config.isEmpty()) {
    QString error;
    if (!window.openConfig(a.config, &error)) {
      err << "dualcrane-studio: " << error << "\n";
      err.flush();
      dualcrane::show_warning(&window, QStringLiteral("dualcrane studio"), error);
    }
  }
  return app.exec();
}
