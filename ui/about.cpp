#include "about.h"

#include "git_version.h"

#include <QCoreApplication>

namespace crashspeed::ui {
namespace {

struct About {
    Q_DECLARE_TR_FUNCTIONS(crashspeed::ui::About)
};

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
                     "<li>M. Batista, <i>A Simple Throw Model for Frontal Vehicle-Pedestrian Collisions</i>, 2008 (Safety and Security in Traffic): the throw model and its five spreadsheets (Figs. 2, 3, 6, 7, 8), with the errata B1–B15 applied.</li>"
                     "<li>GB/T 33195-2016 <i>道路交通事故车辆速度鉴定</i> (Identification for the speed of vehicle involved in road traffic accident): Annex A Table A.1 (14 typical accident forms) and Annex B Tables B.1–B.5, with the errata G1–G9 applied.</li>"
                     "</ul>"
                     "<p>Results are computed by the CrashSpeed core; every number shown can be reproduced with <tt>crashspeed-cli eval</tt>.</p>")
        .arg(versionText(), QString::fromLatin1(qVersion()));
}

} // namespace crashspeed::ui
