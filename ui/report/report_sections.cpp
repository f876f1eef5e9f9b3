// The report's body as HTML, section by section (GB/T 33195-2016 4.2.6):
// the case, the identification process (every calculation, its inputs,
// results, warnings, errata, chart and Monte Carlo run), the technical
// basis, the opinion, the signatures, the attachments and the hash.
#include "report/report_builder.h"

#include "report/report_formula.h"
#include "report/report_labels.h"
#include "report/report_opinion.h"
#include "report/report_text.h"

#include "errata.h"

#include <QCryptographicHash>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace crashspeed::report::detail {

using casefile::Language;

QString Builder::L(const char* key) const { return label(key, lang); }
QString Builder::orNone(const QString& s) const { return s.trimmed().isEmpty() ? L("none") : para(s); }

QString Builder::html() {
    QString h;
    h += QStringLiteral("<html><body>");
    titleBlock(h);
    basicInformation(h);
    caseFacts(h);
    materialsSection(h);
    analysisSection(h);
    opinionSection(h);
    signatureSection(h);
    attachmentSection(h);
    integritySection(h);
    h += QStringLiteral("</body></html>");
    return h;
}

void Builder::row(QString& h, const char* key, const QString& valueHtml) const {
    h += QStringLiteral("<tr><td width=\"24%\" bgcolor=\"#f0f0f0\">%1</td><td>%2</td></tr>").arg(esc(L(key)), valueHtml);
}

QString Builder::examinersHtml() const {
    QStringList list;
    for (const auto& e : c.metadata.examiners) {
        list << (e.certificate.isEmpty() ? para(e.name)
                                         : QStringLiteral("%1（%2 %3）").arg(para(e.name), esc(L("certificate")), para(e.certificate)));
    }
    return list.isEmpty() ? L("none") : list.join(QStringLiteral("<br/>"));
}

void Builder::titleBlock(QString& h) const {
    const casefile::Metadata& m = c.metadata;
    if (!m.institution.trimmed().isEmpty()) {
        h += QStringLiteral("<p align=\"center\" class=\"institution\">%1</p>").arg(para(m.institution));
    }
    h += QStringLiteral("<h1 align=\"center\">%1</h1>").arg(esc(L("title")));
    h += QStringLiteral("<p align=\"center\">%1</p>").arg(esc(L("subtitle")));
    h += QStringLiteral("<p align=\"center\">%1</p>").arg(orNone(m.caseNumber));
}

void Builder::basicInformation(QString& h) const {
    const casefile::Metadata& m = c.metadata;
    h += QStringLiteral("<h2>%1</h2>").arg(esc(L("section.basic")));
    h += tableStart();
    row(h, "commissioningParty", orNone(m.commissioningParty));
    row(h, "commissionedMatter", esc(L("commissionedMatterText")));
    row(h, "accepted", m.accepted.isValid() ? m.accepted.toString(Qt::ISODate) : L("none"));
    row(h, "materials", orNone(m.materials));
    row(h, "reportDate", esc(generated.date().toString(Qt::ISODate)));
    row(h, "institution", orNone(m.institution));
    row(h, "examiners", examinersHtml());
    h += QStringLiteral("</table>");
}

void Builder::caseFacts(QString& h) const {
    h += QStringLiteral("<h2>%1</h2><p>%2</p>").arg(esc(L("section.facts")), orNone(c.metadata.summary));
}

void Builder::materialsSection(QString& h) const {
    const casefile::Metadata& m = c.metadata;
    h += QStringLiteral("<h2>%1</h2>").arg(esc(L("section.materials")));
    h += tableStart();
    row(h, "vehicleData", orNone(m.vehicleData));
    row(h, "damage", orNone(m.damage));
    if (!m.notes.trimmed().isEmpty()) {
        row(h, "notes", para(m.notes));
    }
    if (!c.attachments.empty()) {
        QStringList list;
        for (std::size_t i = 0; i < c.attachments.size(); ++i) {
            const QByteArray roleKey = "role." + casefile::roleId(c.attachments[i].role).toLatin1();
            list << esc(L("attachment").arg(i + 1)) + QStringLiteral(" ") + esc(L(roleKey.constData()));
        }
        row(h, "section.attachmentsShort", list.join(QStringLiteral("<br/>")));
    }
    h += QStringLiteral("</table>");
}

void Builder::analysisSection(QString& h) {
    h += QStringLiteral("<h2>%1</h2>").arg(esc(L("section.analysis")));
    h += QStringLiteral("<p>%1</p>").arg(esc(L("analysisIntro")));
    basisPart(h);
    int figure = 0;
    for (std::size_t i = 0; i < c.calculations.size(); ++i) {
        calculation(h, i, figure);
    }
}

void Builder::basisPart(QString& h) const {
    h += QStringLiteral("<h3>%1</h3><ul>").arg(esc(L("part.basis")));
    h += QStringLiteral("<li>%1</li>").arg(esc(L("technicalBasis1")));
    const bool batista = std::any_of(outcomes.begin(), outcomes.end(), [](const auto& o) {
        return o.form != nullptr && o.form->group == "batista";
    });
    if (batista) {
        h += QStringLiteral("<li>%1</li>").arg(esc(L("technicalBasis2")));
    }
    h += QStringLiteral("<li>%1</li></ul>")
             .arg(esc(L("softwareLine").arg(casefile::softwareVersion(), casefile::softwareCommit())));
}

void Builder::opinionSection(QString& h) const {
    const QString opinion = reportOpinion(c, outcomes, lang);
    h += QStringLiteral("<h2>%1</h2><p>%2</p>").arg(esc(L("section.opinion")),
                                                   opinion.trimmed().isEmpty() ? esc(L("opinionEmpty")) : para(opinion));
}

QString Builder::tableStart() const {
    return QStringLiteral("<table width=\"100%\" border=\"1\" cellspacing=\"0\" cellpadding=\"3\" style=\"border-collapse: collapse\">");
}
QString Builder::headerRow(const QStringList& cells, const std::vector<int>& widths) const {
    QString r = QStringLiteral("<thead><tr>");
    for (qsizetype i = 0; i < cells.size(); ++i) {
        const QString width = static_cast<std::size_t>(i) < widths.size()
                                  ? QStringLiteral(" width=\"%1%\"").arg(widths[static_cast<std::size_t>(i)])
                                  : QString();
        r += QStringLiteral("<th bgcolor=\"#dddddd\" align=\"left\"%1>%2</th>").arg(width, esc(cells[i]));
    }
    return r + QStringLiteral("</tr></thead>");
}

QString Builder::number(double v) const { return casefile::exactNumber(v); }

QString Builder::img(const QString& name, double width, QSize pixels) {
    const double height = width * pixels.height() / std::max(1, pixels.width());
    return QStringLiteral("<img src=\"%1\" width=\"%2\" height=\"%3\"/>")
        .arg(name)
        .arg(std::max(1, static_cast<int>(std::lround(width))))
        .arg(std::max(1, static_cast<int>(std::lround(height))));
}

QString Builder::formula(const QString& tex) {
    formulas << tex;
    return QStringLiteral("<img src=\"%1\"/>").arg(formulaImageName(formulas.size() - 1));
}

void Builder::signatureSection(QString& h) const {
    // The anchor names the block from which the signature block is kept
    // on one page (report.cpp keepTogether).
    h += QStringLiteral("<h2><a name=\"%1\"></a>%2</h2>").arg(QLatin1String(kSignatureAnchor), esc(L("section.signature")));
    h += QStringLiteral("<table width=\"100%\" border=\"1\" cellspacing=\"0\" cellpadding=\"10\" style=\"border-collapse: collapse\">");
    const auto& ex = c.metadata.examiners;
    const std::size_t rows = std::max<std::size_t>(ex.size(), 2);
    for (std::size_t i = 0; i < rows; ++i) {
        const QString name = i < ex.size() ? para(ex[i].name) : QString();
        const QString cert = i < ex.size() && !ex[i].certificate.isEmpty()
                                 ? QStringLiteral("<br/><small>%1 %2</small>").arg(esc(L("certificate")), para(ex[i].certificate))
                                 : QString();
        h += QStringLiteral("<tr><td width=\"30%\" bgcolor=\"#eeeeee\">%1</td><td width=\"30%\">%2%3</td>"
                            "<td width=\"40%\"><br/><br/>%4: </td></tr>")
                 .arg(esc(L("examinerSignature")), name, cert, esc(L("date")));
    }
    h += QStringLiteral("<tr><td bgcolor=\"#eeeeee\">%1</td><td>%2</td><td><br/><br/><br/><br/>%3: </td></tr>")
             .arg(esc(L("institutionSeal")), orNone(c.metadata.institution), esc(L("date")));
    h += QStringLiteral("</table>");
}

void Builder::attachmentSection(QString& h) const {
    h += QStringLiteral("<h2 style=\"page-break-before: always\">%1</h2>").arg(esc(L("section.attachments")));
    if (c.attachments.empty()) {
        h += QStringLiteral("<p>%1</p>").arg(esc(L("noAttachments")));
    }
    for (std::size_t i = 0; i < c.attachments.size(); ++i) {
        const casefile::Attachment& a = c.attachments[i];
        const QByteArray roleKey = "role." + casefile::roleId(a.role).toLatin1();
        // Its description, not its file name (a document names no files).
        h += QStringLiteral("<h3>%1 %2</h3>").arg(esc(L("attachment").arg(i + 1)), esc(L(roleKey.constData())));
        if (!a.description.isEmpty()) {
            h += QStringLiteral("<p>%1</p>").arg(para(a.description));
        }
        const QString sha256 = QString::fromLatin1(QCryptographicHash::hash(a.data, QCryptographicHash::Sha256).toHex());
        if (a.mimeType.startsWith(QLatin1String("image/"))) {
            const QSize size = i < imageSizes.size() ? imageSizes[i] : QSize();
            if (!size.isValid()) {
                h += QStringLiteral("<p>%1</p>").arg(esc(L("imageUnreadable")));
            } else {
                // Fit the page width, and at most 60 % of a page's height.
                const double w = std::min(bodyWidth, bodyWidth * 1.414 * 0.6 * size.width() / size.height());
                h += QStringLiteral("<p align=\"center\">%1</p>").arg(img(QStringLiteral("report://attachment/%1").arg(i), w, size));
            }
        } else {
            const TextExcerpt x = textExcerpt(a.data, lang);
            if (x.partial()) {
                QString note = x.shownLines < x.lines
                                   ? L("text.partial").arg(count(x.lines), count(x.characters), count(x.shownLines))
                                   : L("text.whole").arg(count(x.lines), count(x.characters));
                if (x.cutLines > 0) {
                    note += QLatin1Char(' ') + L("text.cutLines").arg(count(x.cutLines), count(kMaxLineCharacters));
                }
                note += QLatin1Char(' ') + L("text.fullInCase");
                h += QStringLiteral("<p><b>%1</b></p>").arg(esc(note));
            }
            // Wrapped at the page's edge, never cut there.
            h += QStringLiteral("<pre style=\"white-space: pre-wrap\">%1</pre>").arg(x.html);
        }
        h += QStringLiteral("<p><small>%1</small></p>").arg(esc(L("bytes").arg(count(a.data.size()), sha256)));
    }
}

void Builder::integritySection(QString& h) const {
    h += QStringLiteral("<h2>%1</h2>").arg(esc(L("section.integrity")));
    h += QStringLiteral("<p>%1</p>").arg(esc(L("hashIntro")));
    h += QStringLiteral("<p><b>SHA-256:</b> %1</p>").arg(sha);
    h += QStringLiteral("<p align=\"center\">— %1 —</p>").arg(esc(L("endOfReport")));
}

} // namespace crashspeed::report::detail
