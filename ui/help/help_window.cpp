#include "help/help_window.h"

#include "models/core_text.h"
#include "registry.h"

#include <QAction>
#include <QEvent>
#include <QGuiApplication>
#include <QScreen>
#include <QHeaderView>
#include <QSignalBlocker>
#include <QSplitter>
#include <QToolBar>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace crashspeed::ui {

namespace {
constexpr int kUrlRole = Qt::UserRole;
}

HelpWindow::HelpWindow(HelpBrowser::ShortcutSource shortcuts, QWidget* parent)
    : Retranslating(parent, Qt::Window), contents_(new QTreeWidget(this)),
      browser_(new HelpBrowser(std::move(shortcuts), this)), back_(new QAction(this)), forward_(new QAction(this)),
      home_(new QAction(this)) {
    setObjectName(QStringLiteral("help-window"));
    contents_->setObjectName(QStringLiteral("help-contents"));
    contents_->setHeaderHidden(true);
    contents_->header()->setStretchLastSection(true);
    back_->setObjectName(QStringLiteral("help-back"));
    forward_->setObjectName(QStringLiteral("help-forward"));
    home_->setObjectName(QStringLiteral("help-home"));
    back_->setShortcut(QKeySequence::Back);
    forward_->setShortcut(QKeySequence::Forward);
    back_->setEnabled(false);
    forward_->setEnabled(false);
    connect(back_, &QAction::triggered, browser_, &QTextBrowser::backward);
    connect(forward_, &QAction::triggered, browser_, &QTextBrowser::forward);
    connect(home_, &QAction::triggered, this, [this] { showPage(help_url::contents()); });
    connect(browser_, &QTextBrowser::backwardAvailable, back_, &QAction::setEnabled);
    connect(browser_, &QTextBrowser::forwardAvailable, forward_, &QAction::setEnabled);
    connect(browser_, &QTextBrowser::sourceChanged, this, [this](const QUrl& url) {
        selectContentsItem(url);
        setWindowTitle(tr("CrashSpeed User Guide — %1").arg(browser_->documentTitle()));
    });
    connect(contents_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
        if (item != nullptr) {
            const QUrl url = item->data(0, kUrlRole).toUrl();
            if (url.isValid() && url != browser_->source()) {
                browser_->setSource(url, QTextDocument::HtmlResource);
            }
        }
    });

    auto* tools = new QToolBar(this);
    tools->setObjectName(QStringLiteral("help-toolbar"));
    tools->addActions({back_, forward_, home_});
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(contents_);
    splitter->addWidget(browser_);
    splitter->setStretchFactor(0, 0);
    splitter->setStretchFactor(1, 1);
    const int em = fontMetrics().horizontalAdvance(QLatin1Char('M'));
    splitter->setSizes({em * 24, em * 80});
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(tools);
    layout->addWidget(splitter);
    // Room for a form's tables, within the screen.
    QSize size(em * 104, fontMetrics().height() * 46);
    if (const QScreen* screen = parent != nullptr ? parent->screen() : QGuiApplication::primaryScreen()) {
        size = size.boundedTo(screen->availableSize() * 0.9);
    }
    resize(size);
    retranslate();
}

void HelpWindow::showPage(const QUrl& url) {
    if (url == browser_->source()) {
        browser_->reload();
    } else {
        browser_->setSource(url, QTextDocument::HtmlResource);
    }
    show();
    raise();
    activateWindow();
}

QUrl HelpWindow::currentPage() const { return browser_->source(); }

QTreeWidgetItem* HelpWindow::addItem(QTreeWidgetItem* parent, const QString& text, const QUrl& url) {
    auto* item = parent != nullptr ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(contents_);
    item->setText(0, text);
    item->setToolTip(0, text);
    item->setData(0, kUrlRole, url);
    return item;
}

void HelpWindow::buildContents() {
    const QSignalBlocker blocker(contents_);
    contents_->clear();
    addItem(nullptr, HelpPages::contentsTitle(), help_url::contents());
    QTreeWidgetItem* guide = addItem(nullptr, HelpPages::guideTitle(), help_url::guide());
    for (const HelpSection& section : HelpPages::guideSections()) {
        addItem(guide, section.title, help_url::guide(section.anchor));
    }
    QTreeWidgetItem* group = nullptr;
    std::string groupId;
    for (const FormSpec& form : forms()) {
        if (group == nullptr || form.group != groupId) {
            groupId = form.group;
            group = addItem(nullptr, HelpPages::groupTitle(form.group), {});
        }
        addItem(group, formTitle(form), help_url::form(QString::fromStdString(form.id)));
    }
    addItem(nullptr, HelpPages::shortcutsTitle(), help_url::shortcuts());
    contents_->expandAll();
    selectContentsItem(browser_->source());
}

void HelpWindow::selectContentsItem(const QUrl& url) {
    const QSignalBlocker blocker(contents_);
    for (QTreeWidgetItemIterator it(contents_); *it != nullptr; ++it) {
        if ((*it)->data(0, kUrlRole).toUrl() == url) {
            contents_->setCurrentItem(*it);
            return;
        }
    }
}

void HelpWindow::retranslate() {
    back_->setText(tr("Back"));
    forward_->setText(tr("Forward"));
    home_->setText(tr("Contents"));
    contents_->setAccessibleName(tr("Contents of the user guide"));
    browser_->setAccessibleName(tr("User guide page"));
    buildContents();
    if (browser_->source().isValid()) {
        browser_->reload();
    }
}

void HelpWindow::changeEvent(QEvent* event) {
    if ((event->type() == QEvent::FontChange || event->type() == QEvent::ApplicationFontChange) &&
        browser_->source().isValid()) {
        browser_->reload();  // the formulas typeset again in the zoomed font
    }
    Retranslating::changeEvent(event);
}

} // namespace crashspeed::ui
