#include "annex/annex_panel.h"

#include "models/annex_format.h"
#include "annex/annex_table_view.h"
#include "widgets/panel_title.h"

#include <QLabel>
#include <QVBoxLayout>

namespace crashspeed::ui {

AnnexPanel::AnnexPanel(const AnnexTable& table, QWidget* parent)
    : Retranslating(parent), table_(table), title_(new PanelTitle(1.2, this)), view_(new AnnexTableView(table, false, this)),
      notes_(new QLabel(this)) {
    setObjectName(QStringLiteral("panel-annex-") + QString::fromStdString(table.id));
    notes_->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(8, 6, 8, 6);
    layout->addWidget(title_);
    layout->addWidget(view_, 1);
    layout->addWidget(notes_);
    retranslate();
}

void AnnexPanel::retranslate() {
    title_->setTexts(annexTableTitle(table_), tr("GB/T 33195-2016 Annex B (informative)"));
    const QStringList notes = annexNotes(table_);
    notes_->setText(notes.join(QLatin1Char('\n')));
    notes_->setVisible(!notes.isEmpty());
}

} // namespace crashspeed::ui
