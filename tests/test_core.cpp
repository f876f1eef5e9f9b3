#include <QtTest>
class TestCore : public QObject { Q_OBJECT private slots: void ok() { QVERIFY(true); } };
QTEST_APPLESS_MAIN(TestCore)
#include "test_core.moc"
