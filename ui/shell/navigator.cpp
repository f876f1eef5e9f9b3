#include "shell/navigator.h"

#include "annex_b.h"
#include "models/annex_format.h"
#include "teaching/teaching_entries.h"
#include "models/core_text.h"
#include "registry.h"

#include <QEvent>
#include <QHeaderView>
#include <QScrollBar>
#include <QStyle>

#include <algorithm>

namespace crashspeed::ui {
namespace {

constexpr int kIdRole = Qt::UserRole;
const QString kAnnexPrefix = QStringLiteral("annex:");

} // namespace

QString Navigator::annexEntry(const std::string& tableId) { return kAnnexPrefix + QString::fromStdString(tableId); }
bool Navigator::isAnnexEntry(const QString& id) { return id.startsWith(kAnnexPrefix); }

Navigator::Navigator(QWidget* parent) : Retranslating(parent) {
    setObjectName(QStringLiteral("navigator"));
    setHeaderHidden(true);
    setRootIsDecorated(true);
    setSelectionMode(QAbstractItemView::SingleSelection);
    // Long titles wrap (rows then differ in height) instead of being elided.
    setWordWrap(true);
    setTextElideMode(Qt::ElideNone);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    build();
    retranslate();
    expandAll();
    setMinimumWidth(neededWidth());
    connect(this, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
        if (item != nullptr && item->data(0, kIdRole).isValid()) {
            emit entrySelected(item->data(0, kIdRole).toString());
        }
    });
}

void Navigator::build() {
    batista_ = new QTreeWidgetItem(this);
    gbt_ = new QTreeWidgetItem(this);
    annex_ = new QTreeWidgetItem(this);
    teaching_ = new QTreeWidgetItem(this);
    for (QTreeWidgetItem* group : {batista_, gbt_, annex_, teaching_}) {
        group->setFlags(Qt::ItemIsEnabled);
    }
    setGroupFonts();
    for (const auto& form : forms()) {
        auto* item = new QTreeWidgetItem(form.group == "gbt" ? gbt_ : batista_);
        item->setData(0, kIdRole, QString::fromStdString(form.id));
    }
    for (const auto& table : annexTables()) {
        auto* item = new QTreeWidgetItem(annex_);
        item->setData(0, kIdRole, annexEntry(table.id));
    }
    for (const QString& id : TeachingEntries::all()) {
        auto* item = new QTreeWidgetItem(teaching_);
        item->setData(0, kIdRole, id);
    }
    for (QTreeWidgetItem* group : {batista_, gbt_, annex_, teaching_}) {
        group->setHidden(group->childCount() == 0);
    }
}

// The groups' headings in bold of the widget's font (an item's own font
// would not follow the zoom).
void Navigator::setGroupFonts() {
    QFont bold = font();
    bold.setBold(true);
    for (QTreeWidgetItem* group : {batista_, gbt_, annex_, teaching_}) {
        group->setFont(0, bold);
    }
}

void Navigator::changeEvent(QEvent* event) {
    Retranslating::changeEvent(event);
    if (event->type() == QEvent::FontChange) {
        setGroupFonts();
    }
    if (event->type() == QEvent::LanguageChange || event->type() == QEvent::FontChange) {
        // A minimum width, not a hint: the splitters keep it when the zoom grows.
        setMinimumWidth(neededWidth());
        doItemsLayout();
    }
}

int Navigator::neededWidth() const {
    int widest = 0;
    for (QTreeWidgetItem* group : {batista_, gbt_, annex_, teaching_}) {
        widest = std::max(widest, QFontMetrics(group->font(0)).horizontalAdvance(group->text(0)));
        for (int k = 0; k < group->childCount(); ++k) {
            const QString id = group->child(k)->data(0, kIdRole).toString();
            if (!isAnnexEntry(id) && !TeachingEntries::contains(id)) {  // a form: one level deeper
                widest = std::max(widest, indentation() + fontMetrics().horizontalAdvance(group->child(k)->text(0)));
            }
        }
    }
    // The item's text margins (the style's focus frame, on both sides), the
    // branch indentation of the items, the frame and the vertical scroll bar.
    const int margin = 2 * (style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, this) + 1) +
                       2 * fontMetrics().averageCharWidth();
    return widest + indentation() + margin + 2 * frameWidth() + verticalScrollBar()->sizeHint().width();
}

QSize Navigator::sizeHint() const { return {neededWidth(), QTreeWidget::sizeHint().height()}; }

void Navigator::retranslate() {
    setAccessibleName(tr("Forms and tables"));
    batista_->setText(0, tr("Pedestrian throw (Batista 2008)"));
    gbt_->setText(0, tr("GB/T 33195-2016 (Table A.1, 5.2)"));
    annex_->setText(0, tr("GB/T 33195-2016 Annex B"));
    teaching_->setText(0, TeachingEntries::groupTitle());
    for (QTreeWidgetItem* group : {batista_, gbt_, annex_, teaching_}) {
        for (int k = 0; k < group->childCount(); ++k) {
            QTreeWidgetItem* item = group->child(k);
            const QString id = item->data(0, kIdRole).toString();
            if (TeachingEntries::contains(id)) {
                item->setText(0, TeachingEntries::title(id));
                item->setToolTip(0, TeachingEntries::title(id));
                continue;
            }
            if (isAnnexEntry(id)) {
                if (const AnnexTable* table = findAnnexTable(id.mid(kAnnexPrefix.size()).toStdString())) {
                    item->setText(0, annexTableTitle(*table));
                    item->setToolTip(0, annexTableTitle(*table));
                }
                continue;
            }
            const FormSpec* form = findForm(id.toStdString());
            if (form == nullptr) {
                continue;
            }
            item->setText(0, formShortTitle(*form));
            item->setToolTip(0, QStringLiteral("%1\n%2").arg(formTitle(*form), formReference(*form)));
        }
    }
}

QStringList Navigator::entries() const {
    QStringList out;
    for (QTreeWidgetItem* group : {batista_, gbt_, annex_, teaching_}) {
        for (int k = 0; k < group->childCount(); ++k) {
            out << group->child(k)->data(0, kIdRole).toString();
        }
    }
    return out;
}

QTreeWidgetItem* Navigator::itemFor(const QString& id) const {
    for (QTreeWidgetItem* group : {batista_, gbt_, annex_, teaching_}) {
        for (int k = 0; k < group->childCount(); ++k) {
            if (group->child(k)->data(0, kIdRole).toString() == id) {
                return group->child(k);
            }
        }
    }
    return nullptr;
}

QString Navigator::currentEntry() const {
    return currentItem() != nullptr ? currentItem()->data(0, kIdRole).toString() : QString();
}

bool Navigator::selectEntry(const QString& id) {
    QTreeWidgetItem* item = itemFor(id);
    if (item == nullptr) {
        return false;
    }
    setCurrentItem(item);
    return true;
}

void Navigator::step(int delta) {
    const QStringList all = entries();
    if (all.isEmpty()) {
        return;
    }
    const auto at = all.indexOf(currentEntry());
    const auto n = all.size();
    const auto next = ((at < 0 ? 0 : at) + delta % n + n) % n;
    selectEntry(all[next]);
}

} // namespace crashspeed::ui
