// Start-up reference for bench_ui: a bare Qt Widgets window with one chart,
// which quits as soon as its first frame is complete (like crashspeed
// --quit-when-shown, through the same FirstFrame).
#include "shell/first_frame.h"

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QMainWindow>

int main(int argc, char** argv) {
    crashspeed::ui::startupMark("main");
    QApplication app(argc, argv);
    crashspeed::ui::startupMark("application");
    QMainWindow window;
    auto* series = new QLineSeries;
    for (int k = 0; k < 100; ++k) {
        series->append(k, k * k);
    }
    auto* chart = new QChart;
    chart->addSeries(series);
    chart->createDefaultAxes();
    window.setCentralWidget(new QChartView(chart));
    window.resize(1280, 800);
    crashspeed::ui::startupMark("main-window");
    crashspeed::ui::FirstFrame firstFrame;
    firstFrame.then([] { QCoreApplication::quit(); });
    window.show();
    crashspeed::ui::startupMark("shown");
    return QApplication::exec();
}
