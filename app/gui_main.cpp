// main() of crashspeed, the desktop application.
#include "shell/app_setup.h"
#include "shell/first_frame.h"
#include "git_version.h"
#include "shell/language.h"
#include "shell/main_window.h"
#include "shell/screenshot.h"
#include "shell/zoom.h"

#include <QApplication>
#include <QCoreApplication>
#include <QCommandLineParser>
#include <QSettings>

#include <cstdio>

namespace {

struct Options {
    QCommandLineOption lang{QStringLiteral("lang"), QStringLiteral("Interface language for this run: en or zh_CN."),
                            QStringLiteral("code")};
    QCommandLineOption shot{QStringLiteral("screenshot-dir"),
                            QStringLiteral("Render every panel and chart to DIR/<id>.png and exit."), QStringLiteral("DIR")};
    QCommandLineOption quit{QStringLiteral("quit-when-shown"), QStringLiteral("Exit as soon as the main window has been shown.")};

    void addTo(QCommandLineParser& parser) const {
        parser.setApplicationDescription(QStringLiteral("CrashSpeed: vehicle speed reconstruction for road traffic accidents"));
        parser.addHelpOption();
        parser.addVersionOption();
        parser.addOptions({lang, shot, quit});
        parser.addPositionalArgument(QStringLiteral("case"), QStringLiteral("A case file to open."), QStringLiteral("[case.json]"));
    }
};

// --help and --version need no display: they are answered before the GUI starts.
bool asksForInformationOnly(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const QByteArray arg(argv[i]);
        if (arg == "-h" || arg == "--help" || arg == "--help-all" || arg == "-v" || arg == "--version") {
            return true;
        }
    }
    return false;
}

} // namespace

int main(int argc, char** argv) {
    crashspeed::ui::startupMark("main");
    const Options options;
    if (asksForInformationOnly(argc, argv)) {
        QCoreApplication core(argc, argv);
        QCoreApplication::setApplicationName(QStringLiteral("crashspeed"));
        QCoreApplication::setApplicationVersion(QStringLiteral(CRASHSPEED_VERSION " (" CRASHSPEED_GIT_COMMIT ")"));
        QCommandLineParser parser;
        options.addTo(parser);
        parser.process(core);  // prints and exits
        return 0;
    }
    QApplication app(argc, argv);
    crashspeed::ui::startupMark("application");
    crashspeed::ui::setupApplication(app);

    QCommandLineParser parser;
    options.addTo(parser);
    parser.process(app);
    const QCommandLineOption& langOption = options.lang;
    const QCommandLineOption& shotOption = options.shot;
    const QCommandLineOption& quitOption = options.quit;

    const QString lang = parser.value(langOption);
    if (parser.isSet(langOption) && !crashspeed::ui::Language::isKnown(lang)) {
        std::fprintf(stderr, "crashspeed: unknown language \"%s\": use en or zh_CN\n", qPrintable(lang));
        return 2;
    }
    crashspeed::ui::Language language;
    language.apply(crashspeed::ui::startupLanguage(lang));
    crashspeed::ui::Zoom zoom;

    crashspeed::ui::MainWindow window(language, zoom);
    crashspeed::ui::startupMark("main-window");
    if (parser.isSet(shotOption)) {
        QString error;
        const QStringList files = crashspeed::ui::renderScreenshots(window, parser.value(shotOption), &error);
        if (files.isEmpty()) {
            std::fprintf(stderr, "crashspeed: %s\n", qPrintable(error));
            return 1;
        }
        for (const QString& file : files) {
            std::printf("%s\n", qPrintable(file));
        }
        return 0;
    }
    zoom.setFactor(QSettings().value(QLatin1String(crashspeed::ui::settings_key::zoom), 1.0).toDouble());
    window.restoreSettings();
    crashspeed::ui::startupMark("first-panel");
    // After the first frame: the window icon (a PNG to decode), then a case
    // left by a crash, then the file named on the command line. With
    // --quit-when-shown, nothing but the exit.
    crashspeed::ui::FirstFrame firstFrame;
    if (parser.isSet(quitOption)) {
        firstFrame.then([] { QCoreApplication::quit(); });
    } else {
        const QStringList files = parser.positionalArguments();
        firstFrame.then([&app, &window, files] {
            crashspeed::ui::setApplicationIcon(app);
            const bool restored = window.offerRecovery();
            if (!restored && !files.isEmpty()) {
                window.openCase(files.front());
            }
        });
    }
    window.show();
    crashspeed::ui::startupMark("shown");
    return QApplication::exec();
}
