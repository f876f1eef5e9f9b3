// A data column "language" with the interface's two languages, for GUI tests
// that check a property in both (en, zh_CN).
#pragma once

#include <QtTest>

namespace crashspeed::test {

inline void addLanguageRows() {
    QTest::addColumn<QString>("language");
    QTest::newRow("en") << QStringLiteral("en");
    QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
}

} // namespace crashspeed::test
