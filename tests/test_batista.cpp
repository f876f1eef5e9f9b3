#include <QtTest>
class TestBatista : public QObject { Q_OBJECT private slots: void ok() { QVERIFY(true); } };
QTEST_APPLESS_MAIN(TestBatista)
#include "test_batista.moc"
