// main() of crashspeed, the desktop application.
#include "app_setup.h"
#include "language.h"
#include "main_window.h"
#include "screenshot.h"
#include "zoom.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QSettings>
#include <QTimer>

#include <cstdio>

namespace {

// Quits once the window has painted for the first time (--quit-when-shown).
class QuitWhenShown : public QObject {
public:
    using QObject::QObject;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::Paint && !done_) {
            done_ = true;
            QTimer::singleShot(0, qApp, &QCoreApplication::quit);
        }
        return QObject::eventFilter(watched, event);
    }

private:
    bool done_ = false;
};

} // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    crashspeed::ui::setupApplication(app);

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("CrashSpeed: vehicle speed reconstruction for road traffic accidents"));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption langOption(QStringLiteral("lang"), QStringLiteral("Interface language for this run: en or zh_CN."),
                                        QStringLiteral("code"));
    const QCommandLineOption shotOption(QStringLiteral("screenshot-dir"),
                                        QStringLiteral("Render every panel and chart to DIR/<id>.png and exit."),
                                        QStringLiteral("DIR"));
    const QCommandLineOption quitOption(QStringLiteral("quit-when-shown"),
                                        QStringLiteral("Exit as soon as the main window has been shown."));
    parser.addOptions({langOption, shotOption, quitOption});
    parser.addPositionalArgument(QStringLiteral("case"), QStringLiteral("A case file to open."), QStringLiteral("[case.json]"));
    parser.process(app);

    const QString lang = parser.value(langOption);
    if (parser.isSet(langOption) && !crashspeed::ui::Language::isKnown(lang)) {
        std::fprintf(stderr, "crashspeed: unknown language \"%s\": use en or zh_CN\n", qPrintable(lang));
        return 2;
    }
    crashspeed::ui::Language language;
    language.apply(crashspeed::ui::startupLanguage(lang));
    crashspeed::ui::Zoom zoom;

    crashspeed::ui::MainWindow window(language, zoom);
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
    QuitWhenShown quitWhenShown;
    if (parser.isSet(quitOption)) {
        app.installEventFilter(&quitWhenShown);  // the first widget painted
    }
    window.show();
    if (!parser.isSet(quitOption)) {
        // Once the window is up: first a case left by a crash, then the
        // file named on the command line.
        const QStringList files = parser.positionalArguments();
        QTimer::singleShot(0, &window, [&window, files] {
            const bool restored = window.offerRecovery();
            if (!restored && !files.isEmpty()) {
                window.openCase(files.front());
            }
        });
    }
    return QApplication::exec();
}
