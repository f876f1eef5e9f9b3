#include "teaching/teaching_entries.h"

#include "teaching/errata_view.h"
#include "teaching/verification_view.h"

namespace crashspeed::ui {

QString TeachingEntries::groupTitle() { return tr("Teaching and verification"); }

QString TeachingEntries::title(const QString& id) {
    if (id == verification()) {
        return tr("Paper verification (Batista 2008 Tables 1, 2, 6–8)");
    }
    if (id == errata()) {
        return tr("Errata of the references");
    }
    return {};
}

QWidget* TeachingEntries::create(const QString& id, QWidget* parent) {
    if (id == verification()) {
        return new VerificationView(parent);
    }
    if (id == errata()) {
        return new ErrataView(parent);
    }
    return nullptr;
}

} // namespace crashspeed::ui
