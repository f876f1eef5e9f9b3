// Exports of a case for other programs: CSV of every calculation's inputs and
// results, and a plain-text summary of the results for the clipboard.
#pragma once

#include "casefile/case_model.h"
#include "casefile/case_text.h"

#include <QByteArray>
#include <QString>

namespace crashspeed::casefile {

// CSV (RFC 4180, UTF-8, CRLF), one row per input and per output:
// calculation,form,label,kind,parameter,symbol,value,min,max,unit,basis.
// kind is "input" or "output"; numbers in full precision (C locale), an
// undefined output is empty; a failed calculation gets one "error" row.
// withBom prefixes a UTF-8 byte-order mark (Excel/WPS then read Chinese right).
QByteArray exportCsv(const Case& c, Language lang = Language::English, bool withBom = false);

// A short plain-text summary: the case number, then for every calculation its
// title, inputs with bases and results in km/h with their bands and warnings.
QString resultsSummary(const Case& c, Language lang = Language::English);

} // namespace crashspeed::casefile
