#include "shell/about.h"

#include "errata.h"
#include "git_version.h"

#include <QCoreApplication>
#include <QStringList>

namespace crashspeed::ui {
namespace {

struct About {
    Q_DECLARE_TR_FUNCTIONS(crashspeed::ui::About)
};

// The ids of the core's errata (core/errata.h) of one reference ('B' Batista,
// 'G' GB/T 33195), in the registry's order: "B1, B2, …".
QString errataIds(char reference) {
    QStringList ids;
    for (const Erratum& e : errata()) {
        if (e.id[0] == reference) {
            ids << QString::fromLatin1(e.id);
        }
    }
    return ids.join(QStringLiteral(", "));
}

} // namespace

QString versionText() {
    return About::tr("version %1 (git commit %2)")
        .arg(QStringLiteral(CRASHSPEED_VERSION), QStringLiteral(CRASHSPEED_GIT_COMMIT));
}

QString aboutText() {
    return About::tr("<h3>CrashSpeed</h3>"
                     "<p>Reconstruction of vehicle speeds in road traffic accidents.</p>"
                     "<p>%1<br>Qt %2</p>"
                     "<p><b>References</b></p>"
                     "<ul>"
                     "<li>M. Batista, <i>A Simple Throw Model for Frontal Vehicle-Pedestrian Collisions</i>, 2008 (Safety and Security in Traffic): the throw model and its five spreadsheets (Figs. 2, 3, 6, 7, 8), with the errata %3 applied.</li>"
                     "<li>GB/T 33195-2016 <i>道路交通事故车辆速度鉴定</i> (Identification for the speed of vehicle involved in road traffic accident): Annex A Table A.1 (14 typical accident forms) and Annex B Tables B.1–B.5, with the errata %4 applied.</li>"
                     "</ul>"
                     "<p>Results are computed by the CrashSpeed core; every number shown can be reproduced with <tt>crashspeed-cli eval</tt>.</p>")
        .arg(versionText(), QString::fromLatin1(qVersion()), errataIds('B'), errataIds('G'));
}

} // namespace crashspeed::ui
