#include <QtTest>
class Test_bands : public QObject { Q_OBJECT private slots: void ok() { QVERIFY(true); } };
QTEST_APPLESS_MAIN(Test_bands)
#include "test_bands.moc"
