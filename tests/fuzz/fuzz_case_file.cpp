// Fuzzes the case-file loader (ui/casefile/case_json.h) with any bytes:
// readCase must never crash, hang or trip a sanitizer, and a file it loads
// must be a case that saves and loads again unchanged. Invariants, for every
// input that loads:
//  - the case is valid (validateCase), as every loaded case must be (a case
//    in memory is always savable);
//  - serializeCase, then readCase of those bytes, loads again, with the same
//    canonical content and SHA-256 (docs/case-format.md "Canonical content"),
//    and saving that one gives the same bytes again (saving is a fixed point
//    after one round: recorded results are fresh, keys in a fixed order);
//  - its canonical SHA-256 is 64 lowercase hex digits.
// Both readings also go through the recovery path (loadRecovery's reader is
// readCase): a "recovery" object read back is the one written.
#include "fuzz_support.h"

#include "casefile/case_json.h"

#include <QByteArray>
#include <QDateTime>
#include <QString>

using namespace crashspeed;
using namespace crashspeed::casefile;

namespace {

const WriterInfo& writer() {
    static const WriterInfo w{QStringLiteral("CrashSpeed"), QStringLiteral("0.0.0-fuzz"), QStringLiteral("0000000"),
                              QDateTime(QDate(2024, 1, 2), QTime(3, 4, 5), Qt::UTC)};
    return w;
}

bool isSha256(const QString& s) {
    if (s.size() != 64) {
        return false;
    }
    for (const QChar c : s) {
        if (!((c >= QLatin1Char('0') && c <= QLatin1Char('9')) || (c >= QLatin1Char('a') && c <= QLatin1Char('f')))) {
            return false;
        }
    }
    return true;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const ReadResult first = readCase(bytes);
    if (!first.ok()) {
        FUZZ_CHECK(first.error.isError(), "a file refused without a reason");
        return 0;
    }
    const Case& c = *first.value;
    FUZZ_CHECK(!validateCase(c).isError(), "a loaded case is not valid");
    const QString sha = canonicalSha256(c);
    FUZZ_CHECK(isSha256(sha), "the canonical SHA-256 is not 64 hex digits");

    // Saved and opened again: the same case.
    const QByteArray saved = serializeCase(c, writer(), first.recovery);
    FUZZ_CHECK(!saved.isEmpty(), "a valid case serialises to nothing");
    const ReadResult second = readCase(saved);
    if (!second.ok()) {
        const QByteArray why = second.error.text().toUtf8();
        FUZZ_CHECK(second.ok(), why.constData());
    }
    const Case& again = *second.value;
    FUZZ_CHECK(canonicalContent(again) == canonicalContent(c), "the canonical content changed on save and reopen");
    FUZZ_CHECK(canonicalSha256(again) == sha, "the canonical SHA-256 changed on save and reopen");
    FUZZ_CHECK(second.recovery == first.recovery, "the recovery object changed on save and reopen");
    FUZZ_CHECK(second.writtenBy.has_value() && *second.writtenBy == writer(), "written_by is not the writer's");
    // Saving is a fixed point after one round.
    FUZZ_CHECK(serializeCase(again, writer(), second.recovery) == saved, "saving the reopened case gives other bytes");
    return 0;
}
