#include "panel/link_dialog.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QVBoxLayout>

namespace crashspeed::ui {

LinkDialog::LinkDialog(const QString& symbol, const QString& unit, std::vector<LinkCandidate> candidates, QWidget* parent)
    : QDialog(parent), candidates_(std::move(candidates)), heading_(new QLabel(this)), list_(new QListWidget(this)),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this)) {
    setObjectName(QStringLiteral("link-dialog"));
    setWindowTitle(tr("Take from Calculation"));
    heading_->setWordWrap(true);
    heading_->setTextFormat(Qt::PlainText);
    list_->setObjectName(QStringLiteral("link-candidates"));
    list_->setAccessibleName(tr("Outputs %1 may take").arg(symbol));
    for (const LinkCandidate& c : candidates_) {
        list_->addItem(c.text);
    }
    if (candidates_.empty()) {
        heading_->setText(tr("No other calculation of the case gives an output in %1 that %2 may take (an output of "
                             "another unit, or of a calculation that takes inputs from this one, would not do).")
                              .arg(unit.isEmpty() ? tr("this unit") : unit, symbol));
        list_->hide();
    } else {
        heading_->setText(tr("%1 takes the value and band of the output chosen, and follows it when it changes:").arg(symbol));
        list_->setCurrentRow(0);
    }
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(!candidates_.empty());
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(list_, &QListWidget::itemActivated, this, &QDialog::accept);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(heading_);
    layout->addWidget(list_, 1);
    layout->addWidget(buttons_);
    list_->setMinimumWidth(list_->sizeHintForColumn(0) + 24);
}

std::optional<casefile::InputLink> LinkDialog::chosen() const {
    const int row = list_->currentRow();
    if (result() != QDialog::Accepted || row < 0 || row >= static_cast<int>(candidates_.size())) {
        return std::nullopt;
    }
    return candidates_[static_cast<std::size_t>(row)].link;
}

QIcon linkIcon() {
    QIcon icon;
    for (const int size : {16, 24, 32, 48}) {
        QPixmap pixmap(size, size);
        pixmap.fill(Qt::transparent);
        QPainter p(&pixmap);
        p.setRenderHint(QPainter::Antialiasing);
        p.setPen(QPen(QColor(0x15, 0x65, 0xc0), size / 10.0, Qt::SolidLine, Qt::RoundCap));
        p.translate(size / 2.0, size / 2.0);
        p.rotate(-45);
        const double w = size * 0.42;
        const double h = size * 0.26;
        // Two links, overlapping by a third.
        p.drawRoundedRect(QRectF(-w + w / 6, -h / 2, w, h), h / 2, h / 2);
        p.drawRoundedRect(QRectF(-w / 6, -h / 2, w, h), h / 2, h / 2);
        p.end();
        icon.addPixmap(pixmap);
    }
    return icon;
}

} // namespace crashspeed::ui
