#include <QtTest>
class Test_annex_b : public QObject { Q_OBJECT private slots: void ok() { QVERIFY(true); } };
QTEST_APPLESS_MAIN(Test_annex_b)
#include "test_annex_b.moc"
