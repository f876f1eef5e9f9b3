// One rule for what an attachment may be (issue #18 §3): the names the format
// promises to refuse, the data, and the names the dialog makes from a file's.
#include "casefile/attachment_rule.h"
#include "casefile/case_json.h"

#include <QtTest>

using namespace crashspeed::casefile;

namespace {

Attachment textAttachment(const QString& name, const QByteArray& data) {
    return {.role = Attachment::Role::Supplementary, .name = name, .mimeType = QStringLiteral("text/plain"), .data = data};
}

Case caseWith(const Attachment& a) {
    Case c;
    c.attachments.push_back(a);
    return c;
}

} // namespace

class TestAttachmentRule : public QObject {
    Q_OBJECT

private slots:
    void namesRefused_data();
    void namesRefused();
    void namesTaken();
    void dataRule();
    void dialogNamesAreTaken();
};

void TestAttachmentRule::namesRefused_data() {
    QTest::addColumn<QString>("name");
    // The five of docs/case-format.md, then / and \ and the other controls.
    QTest::newRow("U+0085 NEL") << QStringLiteral("a\u0085b.txt");
    QTest::newRow("U+009B CSI") << QStringLiteral("a\u009Bb.txt");
    QTest::newRow("U+202E RLO") << QStringLiteral("report\u202Etxt.exe");
    QTest::newRow("U+200B ZWSP") << QStringLiteral("a\u200Bb.txt");
    QTest::newRow("DEL") << QStringLiteral("a\u007Fb.txt");
    QTest::newRow("U+2066 LRI") << QStringLiteral("a\u2066b.txt");
    QTest::newRow("U+2028 line separator") << QStringLiteral("a\u2028b.txt");
    QTest::newRow("tab") << QStringLiteral("a\tb.txt");
    QTest::newRow("slash") << QStringLiteral("dir/b.txt");
    QTest::newRow("backslash") << QStringLiteral("a\\b.txt");
    QTest::newRow("blank") << QStringLiteral("   ");
    QTest::newRow("256 characters") << QString(256, QLatin1Char('n'));
}

void TestAttachmentRule::namesRefused() {
    QFETCH(QString, name);
    QVERIFY(!attachmentNameProblem(name).isEmpty());
    const CaseError e = validateCase(caseWith(textAttachment(name, "x")));
    QVERIFY(e.isError());
    QCOMPARE(e.pointer, QStringLiteral("/attachments/0/name"));
}

void TestAttachmentRule::namesTaken() {
    for (const QString& name : {QStringLiteral("现场照片 1.txt"), QStringLiteral("a-b_c (2).txt"), QString(255, QLatin1Char('n')),
                                QStringLiteral("emoji \U0001F697.txt"), QStringLiteral("عربي.txt")}) {
        QVERIFY2(attachmentNameProblem(name).isEmpty(), qPrintable(name));
        QVERIFY2(!validateCase(caseWith(textAttachment(name, "x"))).isError(), qPrintable(name));
    }
}

void TestAttachmentRule::dataRule() {
    QVERIFY(attachmentDataProblem(QByteArray(), QStringLiteral("text/plain"), Attachment::Role::Other).contains(QStringLiteral("empty")));
    QCOMPARE(validateCase(caseWith(textAttachment(QStringLiteral("e.txt"), QByteArray()))).pointer, QStringLiteral("/attachments/0/data"));
    QVERIFY(!attachmentDataProblem("\xff\xfe", QStringLiteral("text/plain"), Attachment::Role::Other).isEmpty());
    QVERIFY(!attachmentDataProblem("text", QStringLiteral("image/png"), Attachment::Role::Other).isEmpty());
    Attachment diagram = textAttachment(QStringLiteral("d.txt"), "text");
    diagram.role = Attachment::Role::SceneDiagram;
    QCOMPARE(validateCase(caseWith(diagram)).pointer, QStringLiteral("/attachments/0/mime"));
    Attachment unknown = textAttachment(QStringLiteral("u.bin"), "text");
    unknown.mimeType = QStringLiteral("application/pdf");
    QCOMPARE(validateCase(caseWith(unknown)).pointer, QStringLiteral("/attachments/0/mime"));
    QCOMPARE(attachmentMimeOf("\x89PNG\r\n\x1a\nrest"), QStringLiteral("image/png"));
    QCOMPARE(attachmentMimeOf("\xff\xd8\xff\xe0"), QStringLiteral("image/jpeg"));
    QCOMPARE(attachmentMimeOf("plain"), QStringLiteral("text/plain"));
    QCOMPARE(attachmentMimeOf("\xff\xfe\x00"), QString());
}

// What the dialog makes of a file's name is always a name the rule takes.
void TestAttachmentRule::dialogNamesAreTaken() {
    QCOMPARE(attachmentNameFor(QStringLiteral("a\\b.txt")), QStringLiteral("a_b.txt"));
    QCOMPARE(attachmentNameFor(QStringLiteral("x\u202Etxt.exe")), QStringLiteral("x_txt.exe"));
    QCOMPARE(attachmentNameFor(QStringLiteral("\u200B")), QStringLiteral("_"));
    QCOMPARE(attachmentNameFor(QStringLiteral("   ")), QStringLiteral("attachment"));
    QCOMPARE(attachmentNameFor(QString(300, QLatin1Char('n'))).size(), 255);
    for (ushort u = 0; u < 0x3000; ++u) {
        const QString name = attachmentNameFor(QStringLiteral("f") + QChar(u) + QStringLiteral(".txt"));
        QVERIFY2(attachmentNameProblem(name).isEmpty(), qPrintable(QString::number(u, 16)));
    }
}

QTEST_GUILESS_MAIN(TestAttachmentRule)
#include "test_attachment_rule.moc"
