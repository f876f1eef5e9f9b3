#include <QtTest>
class Test_gbt : public QObject { Q_OBJECT private slots: void ok() { QVERIFY(true); } };
QTEST_APPLESS_MAIN(Test_gbt)
#include "test_gbt.moc"
