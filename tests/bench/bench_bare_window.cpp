// Start-up reference for bench_ui: a bare Qt Widgets window with one chart,
// which quits as soon as it has been painted (like crashspeed --quit-when-shown).
#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QMainWindow>
#include <QTimer>

namespace {

class QuitOnPaint : public QObject {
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
    QuitOnPaint quit;
    app.installEventFilter(&quit);  // the first widget painted, as crashspeed does
    window.show();
    return QApplication::exec();
}
