#include "annex/annex_picker.h"

#include "annex/annex_table_view.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QScreen>
#include <QVBoxLayout>

#include <algorithm>

namespace crashspeed::ui {

AnnexPicker::AnnexPicker(const AnnexTable& table, const QString& symbol, QWidget* parent)
    : Retranslating(parent), table_(table), symbol_(symbol), intro_(new QLabel(this)),
      view_(new AnnexTableView(table, true, this)), notes_(new QLabel(this)),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this)) {
    setObjectName(QStringLiteral("annex-picker"));
    intro_->setWordWrap(true);
    notes_->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(intro_);
    layout->addWidget(view_, 1);
    layout->addWidget(notes_);
    layout->addWidget(buttons_);
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(view_, &QTableWidget::cellDoubleClicked, this, [this](int, int) {
        if (choice().valid()) {
            accept();
        }
    });
    connect(view_, &QTableWidget::itemSelectionChanged, this,
            [this] { buttons_->button(QDialogButtonBox::Ok)->setEnabled(choice().valid()); });
    retranslate();
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(false);
    fitToScreen();
}

// As large as the table needs (every column and row in view), within the
// screen: at 1440 × 900 Table B.1 shows without scrolling.
void AnnexPicker::fitToScreen() {
    const QScreen* on = parentWidget() != nullptr ? parentWidget()->screen() : screen();
    const QRect available = on->availableGeometry();
    const int width = std::min(layout()->sizeHint().width(), available.width() * 95 / 100);
    const int height = layout()->hasHeightForWidth() ? layout()->totalHeightForWidth(width) : layout()->sizeHint().height();
    resize(width, std::min(height, available.height() * 90 / 100));
}

AnnexChoice AnnexPicker::choice() const { return view_->choice(); }

bool AnnexPicker::selectCell(int row, int column) { return view_->selectCell(row, column); }

void AnnexPicker::retranslate() {
    setWindowTitle(tr("GB/T 33195-2016 Annex B — %1").arg(annexTableTitle(table_)));
    intro_->setText(tr("<b>%1</b><br>Choose the cell that fits the scene for %2; the input takes its range, and the cell is recorded as the value's basis.")
                        .arg(annexTableTitle(table_).toHtmlEscaped(), symbol_.toHtmlEscaped()));
    const QStringList notes = annexNotes(table_);
    notes_->setText(notes.join(QLatin1Char('\n')));
    notes_->setVisible(!notes.isEmpty());
    buttons_->button(QDialogButtonBox::Ok)->setText(tr("&Use this value"));
    buttons_->button(QDialogButtonBox::Cancel)->setText(tr("Cancel"));
}

} // namespace crashspeed::ui
