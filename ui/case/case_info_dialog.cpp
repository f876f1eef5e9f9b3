#include "case/case_info_dialog.h"

#include "casefile/attachment_rule.h"

#include <QCheckBox>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPixmap>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStringDecoder>
#include <QTableWidget>
#include <QTabWidget>
#include <QVBoxLayout>

namespace crashspeed::ui {
namespace {

QPlainTextEdit* longText(QWidget* parent, const QString& name) {
    auto* edit = new QPlainTextEdit(parent);
    edit->setObjectName(name);
    edit->setTabChangesFocus(true);
    edit->setMinimumHeight(edit->fontMetrics().lineSpacing() * 3 + 12);
    return edit;
}

QLineEdit* shortText(QWidget* parent, const QString& name) {
    auto* edit = new QLineEdit(parent);
    edit->setObjectName(name);
    edit->setMaxLength(casefile::limits::kMaxShortText);
    return edit;
}

} // namespace

CaseInfoDialog::CaseInfoDialog(const casefile::Metadata& metadata, const std::vector<casefile::Attachment>& attachments,
                               QWidget* parent)
    : Retranslating(parent), attachments_(attachments), tabs_(new QTabWidget(this)) {
    setObjectName(QStringLiteral("case-info-dialog"));
    auto label = [this](const char* text) {
        auto* l = new QLabel(this);
        labels_.emplace_back(l, text);
        return l;
    };

    // The case
    auto* general = new QWidget(tabs_);
    auto* form = new QFormLayout(general);
    caseNumber_ = shortText(general, QStringLiteral("case-number"));
    party_ = shortText(general, QStringLiteral("commissioning-party"));
    institution_ = shortText(general, QStringLiteral("institution"));
    acceptedGiven_ = new QCheckBox(general);
    acceptedGiven_->setObjectName(QStringLiteral("accepted-given"));
    accepted_ = new QDateEdit(general);
    accepted_->setObjectName(QStringLiteral("accepted"));
    accepted_->setCalendarPopup(true);
    accepted_->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
    accepted_->setDate(metadata.accepted.isValid() ? metadata.accepted : QDate::currentDate());
    acceptedGiven_->setChecked(metadata.accepted.isValid());
    accepted_->setEnabled(metadata.accepted.isValid());
    connect(acceptedGiven_, &QCheckBox::toggled, accepted_, &QWidget::setEnabled);
    auto* acceptedLine = new QHBoxLayout;
    acceptedLine->addWidget(acceptedGiven_);
    acceptedLine->addWidget(accepted_);
    acceptedLine->addStretch();
    examiners_ = new QTableWidget(0, 2, general);
    examiners_->setObjectName(QStringLiteral("examiners"));
    examiners_->horizontalHeader()->setStretchLastSection(true);
    examiners_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    examiners_->verticalHeader()->hide();
    for (const auto& e : metadata.examiners) {
        const int row = examiners_->rowCount();
        examiners_->insertRow(row);
        examiners_->setItem(row, 0, new QTableWidgetItem(e.name));
        examiners_->setItem(row, 1, new QTableWidgetItem(e.certificate));
    }
    addExaminer_ = new QPushButton(general);
    addExaminer_->setObjectName(QStringLiteral("add-examiner"));
    removeExaminer_ = new QPushButton(general);
    connect(addExaminer_, &QPushButton::clicked, this, [this] {
        if (examiners_->rowCount() >= casefile::limits::kMaxExaminers) {
            return;
        }
        const int row = examiners_->rowCount();
        examiners_->insertRow(row);
        examiners_->setItem(row, 0, new QTableWidgetItem);
        examiners_->setItem(row, 1, new QTableWidgetItem);
        examiners_->setCurrentCell(row, 0);
        examiners_->editItem(examiners_->item(row, 0));
    });
    connect(removeExaminer_, &QPushButton::clicked, this, [this] {
        if (examiners_->currentRow() >= 0) {
            examiners_->removeRow(examiners_->currentRow());
        }
    });
    auto* examinerButtons = new QVBoxLayout;
    examinerButtons->addWidget(addExaminer_);
    examinerButtons->addWidget(removeExaminer_);
    examinerButtons->addStretch();
    auto* examinerBox = new QHBoxLayout;
    examinerBox->addWidget(examiners_, 1);
    examinerBox->addLayout(examinerButtons);
    form->addRow(label(QT_TR_NOOP("Case &number:")), caseNumber_);
    form->addRow(label(QT_TR_NOOP("&Commissioning party:")), party_);
    form->addRow(label(QT_TR_NOOP("Date of &acceptance:")), acceptedLine);
    form->addRow(label(QT_TR_NOOP("&Institution:")), institution_);
    form->addRow(label(QT_TR_NOOP("&Examiners:")), examinerBox);
    labels_[0].first->setBuddy(caseNumber_);
    labels_[1].first->setBuddy(party_);
    labels_[2].first->setBuddy(acceptedGiven_);
    labels_[3].first->setBuddy(institution_);
    labels_[4].first->setBuddy(examiners_);

    // The facts
    auto* facts = new QWidget(tabs_);
    auto* factsForm = new QFormLayout(facts);
    summary_ = longText(facts, QStringLiteral("summary"));
    materials_ = longText(facts, QStringLiteral("materials"));
    vehicleData_ = longText(facts, QStringLiteral("vehicle-data"));
    damage_ = longText(facts, QStringLiteral("damage"));
    opinion_ = longText(facts, QStringLiteral("opinion"));
    notes_ = longText(facts, QStringLiteral("notes"));
    const std::pair<const char*, QPlainTextEdit*> longFields[] = {
        {QT_TR_NOOP("Case &summary:"), summary_},     {QT_TR_NOOP("Examination &materials:"), materials_},
        {QT_TR_NOOP("&Vehicle technical data:"), vehicleData_}, {QT_TR_NOOP("&Damage:"), damage_},
        {QT_TR_NOOP("&Opinion:"), opinion_},           {QT_TR_NOOP("No&tes:"), notes_}};
    opinionState_ = new QLabel(facts);
    opinionState_->setObjectName(QStringLiteral("opinion-state"));
    opinionState_->setWordWrap(true);
    confirmOpinion_ = new QCheckBox(facts);
    confirmOpinion_->setObjectName(QStringLiteral("confirm-opinion"));
    for (const auto& [text, edit] : longFields) {
        QLabel* l = label(text);
        l->setBuddy(edit);
        if (edit != opinion_) {
            factsForm->addRow(l, edit);
            continue;
        }
        // The opinion, and whether it is the draft from the results.
        auto* opinionBox = new QVBoxLayout;
        opinionBox->addWidget(edit);
        auto* stateLine = new QHBoxLayout;
        stateLine->addWidget(opinionState_, 1);
        stateLine->addWidget(confirmOpinion_);
        opinionBox->addLayout(stateLine);
        factsForm->addRow(l, opinionBox);
    }
    opinionState_->hide();
    confirmOpinion_->hide();
    connect(opinion_, &QPlainTextEdit::textChanged, this, &CaseInfoDialog::showOpinionState);
    connect(confirmOpinion_, &QCheckBox::toggled, this, &CaseInfoDialog::showOpinionState);

    // The attachments
    auto* files = new QWidget(tabs_);
    attachmentList_ = new QListWidget(files);
    attachmentList_->setObjectName(QStringLiteral("attachments"));
    preview_ = new QLabel(files);
    preview_->setObjectName(QStringLiteral("attachment-preview"));
    preview_->setAlignment(Qt::AlignCenter);
    preview_->setMinimumSize(240, 180);
    preview_->setFrameShape(QFrame::StyledPanel);
    preview_->setWordWrap(true);
    description_ = shortText(files, QStringLiteral("attachment-description"));
    addDiagram_ = new QPushButton(files);
    addDiagram_->setObjectName(QStringLiteral("add-scene-diagram"));
    addOther_ = new QPushButton(files);
    addOther_->setObjectName(QStringLiteral("add-attachment"));
    removeAttachment_ = new QPushButton(files);
    removeAttachment_->setObjectName(QStringLiteral("remove-attachment"));
    connect(addDiagram_, &QPushButton::clicked, this, [this] { chooseAttachment(casefile::Attachment::Role::SceneDiagram); });
    connect(addOther_, &QPushButton::clicked, this, [this] { chooseAttachment(casefile::Attachment::Role::Supplementary); });
    connect(removeAttachment_, &QPushButton::clicked, this, [this] {
        const int row = attachmentList_->currentRow();
        if (row >= 0 && row < static_cast<int>(attachments_.size())) {
            attachments_.erase(attachments_.begin() + row);
            refreshAttachments();
        }
    });
    connect(attachmentList_, &QListWidget::currentRowChanged, this, &CaseInfoDialog::showAttachment);
    connect(description_, &QLineEdit::textEdited, this, [this](const QString& text) {
        const int row = attachmentList_->currentRow();
        if (row >= 0 && row < static_cast<int>(attachments_.size())) {
            attachments_[static_cast<std::size_t>(row)].description = text;
        }
    });
    auto* fileButtons = new QHBoxLayout;
    fileButtons->addWidget(addDiagram_);
    fileButtons->addWidget(addOther_);
    fileButtons->addWidget(removeAttachment_);
    fileButtons->addStretch();
    auto* filesLayout = new QGridLayout(files);
    filesLayout->addWidget(attachmentList_, 0, 0);
    filesLayout->addWidget(preview_, 0, 1);
    QLabel* descriptionLabel = label(QT_TR_NOOP("&Description:"));
    descriptionLabel->setBuddy(description_);
    auto* descriptionLine = new QHBoxLayout;
    descriptionLine->addWidget(descriptionLabel);
    descriptionLine->addWidget(description_, 1);
    filesLayout->addLayout(descriptionLine, 1, 0, 1, 2);
    filesLayout->addLayout(fileButtons, 2, 0, 1, 2);
    filesLayout->setColumnStretch(0, 1);
    filesLayout->setColumnStretch(1, 1);

    tabs_->addTab(general, QString());
    tabs_->addTab(facts, QString());
    tabs_->addTab(files, QString());
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &CaseInfoDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(tabs_, 1);
    layout->addWidget(buttons);

    caseNumber_->setText(metadata.caseNumber);
    party_->setText(metadata.commissioningParty);
    institution_->setText(metadata.institution);
    summary_->setPlainText(metadata.summary);
    materials_->setPlainText(metadata.materials);
    vehicleData_->setPlainText(metadata.vehicleData);
    damage_->setPlainText(metadata.damage);
    opinion_->setPlainText(metadata.opinion);
    notes_->setPlainText(metadata.notes);
    retranslate();
    refreshAttachments();
    resize(fontMetrics().height() * 44, fontMetrics().height() * 34);
}

casefile::Metadata CaseInfoDialog::metadata() const {
    casefile::Metadata m;
    m.caseNumber = caseNumber_->text().trimmed();
    m.commissioningParty = party_->text().trimmed();
    m.accepted = acceptedGiven_->isChecked() ? accepted_->date() : QDate();
    m.institution = institution_->text().trimmed();
    for (int row = 0; row < examiners_->rowCount(); ++row) {
        const QTableWidgetItem* name = examiners_->item(row, 0);
        const QTableWidgetItem* certificate = examiners_->item(row, 1);
        casefile::Examiner e;
        e.name = name != nullptr ? name->text().trimmed() : QString();
        e.certificate = certificate != nullptr ? certificate->text().trimmed() : QString();
        if (!e.name.isEmpty()) {  // an empty row is no examiner
            m.examiners.push_back(e);
        }
    }
    m.summary = summary_->toPlainText();
    m.materials = materials_->toPlainText();
    m.vehicleData = vehicleData_->toPlainText();
    m.damage = damage_->toPlainText();
    m.opinion = opinionDrafted() ? QString() : opinion_->toPlainText();  // empty: the report drafts it
    m.notes = notes_->toPlainText();
    return m;
}

void CaseInfoDialog::accept() {
    // The long texts have a limit too: say so here rather than at saving.
    for (QPlainTextEdit* edit : {summary_, materials_, vehicleData_, damage_, opinion_, notes_}) {
        if (edit->toPlainText().size() > casefile::limits::kMaxLongText) {
            tabs_->setCurrentIndex(1);
            edit->setFocus();
            QMessageBox::warning(this, windowTitle(),
                                 tr("This text is longer than %1 characters, the most a case file takes.").arg(casefile::limits::kMaxLongText));
            return;
        }
    }
    QDialog::accept();
}

bool CaseInfoDialog::addAttachment(const QString& path, casefile::Attachment::Role role, QString* error) {
    auto fail = [error](const QString& why) {
        if (error != nullptr) {
            *error = why;
        }
        return false;
    };
    if (attachments_.size() >= static_cast<std::size_t>(casefile::limits::kMaxAttachments)) {
        return fail(tr("A case holds at most %1 attachments.").arg(casefile::limits::kMaxAttachments));
    }
    QFile file(path);
    if (QFileInfo(path).size() > casefile::limits::kMaxAttachmentBytes) {
        return fail(tr("%1 is larger than %2 MiB, the most an attachment may have.")
                        .arg(QFileInfo(path).fileName())
                        .arg(casefile::limits::kMaxAttachmentBytes / casefile::limits::kMebibyte));
    }
    if (!file.open(QIODevice::ReadOnly)) {
        return fail(tr("Cannot read %1: %2").arg(QDir::toNativeSeparators(path), file.errorString()));
    }
    const QByteArray bytes = file.read(casefile::limits::kMaxAttachmentBytes + 1);
    if (file.error() != QFileDevice::NoError) {
        return fail(tr("Cannot read %1: %2").arg(QDir::toNativeSeparators(path), file.errorString()));
    }
    const QString mime = casefile::attachmentMimeOf(bytes);
    if (!bytes.isEmpty() && (mime.isEmpty() || (role == casefile::Attachment::Role::SceneDiagram && !mime.startsWith(QLatin1String("image/"))))) {
        return fail(role == casefile::Attachment::Role::SceneDiagram
                        ? tr("The scene diagram must be a PNG or JPEG image.")
                        : tr("An attachment must be a PNG or JPEG image or a UTF-8 text file."));
    }
    casefile::Attachment a;
    a.role = role;
    a.name = casefile::attachmentNameFor(QFileInfo(path).fileName());
    a.mimeType = mime;
    a.data = bytes;
    // The case's own rule (what a saved case may hold), so that the case in
    // memory can always be saved.
    if (const QString why = casefile::attachmentDataProblem(a.data, a.mimeType, a.role); !why.isEmpty()) {
        return fail(tr("%1 cannot be attached: %2.").arg(QFileInfo(path).fileName(), why));
    }
    if (role == casefile::Attachment::Role::SceneDiagram) {
        a.description = tr("Road traffic accident scene diagram");
        // The scene diagram comes first, as the report prints it.
        attachments_.insert(attachments_.begin(), a);
    } else {
        attachments_.push_back(a);
    }
    refreshAttachments();
    return true;
}

void CaseInfoDialog::chooseAttachment(casefile::Attachment::Role role) {
    const bool diagram = role == casefile::Attachment::Role::SceneDiagram;
    const QString path = QFileDialog::getOpenFileName(
        this, diagram ? tr("Add the Scene Diagram") : tr("Add an Attachment"), QString(),
        diagram ? tr("Images (*.png *.jpg *.jpeg)") : tr("Images and texts (*.png *.jpg *.jpeg *.txt)"));
    if (path.isEmpty()) {
        return;
    }
    QString error;
    if (!addAttachment(path, role, &error)) {
        QMessageBox::warning(this, windowTitle(), error);
    }
}

void CaseInfoDialog::refreshAttachments() {
    const int current = attachmentList_->currentRow();
    attachmentList_->clear();
    for (const auto& a : attachments_) {
        QString role;
        switch (a.role) {
        case casefile::Attachment::Role::SceneDiagram: role = tr("scene diagram"); break;
        case casefile::Attachment::Role::Supplementary: role = tr("supplementary survey data"); break;
        case casefile::Attachment::Role::Other: role = tr("other"); break;
        }
        attachmentList_->addItem(QStringLiteral("%1 (%2)").arg(a.name, role));
    }
    attachmentList_->setCurrentRow(std::min(std::max(current, 0), static_cast<int>(attachments_.size()) - 1));
    showAttachment(attachmentList_->currentRow());
}

void CaseInfoDialog::showAttachment(int index) {
    const bool any = index >= 0 && index < static_cast<int>(attachments_.size());
    description_->setEnabled(any);
    removeAttachment_->setEnabled(any);
    if (!any) {
        preview_->setPixmap({});
        preview_->setText(tr("No attachment. Add the road traffic accident scene diagram here."));
        description_->clear();
        return;
    }
    const auto& a = attachments_[static_cast<std::size_t>(index)];
    description_->setText(a.description);
    if (a.mimeType.startsWith(QLatin1String("image/"))) {
        QImage image;
        image.loadFromData(a.data);
        preview_->setPixmap(QPixmap::fromImage(image.scaled(preview_->size() - QSize(8, 8), Qt::KeepAspectRatio, Qt::SmoothTransformation)));
    } else {
        preview_->setPixmap({});
        preview_->setText(QString::fromUtf8(a.data.left(400)));
    }
}

void CaseInfoDialog::setDraftOpinion(const QString& draft) {
    draft_ = draft;
    const bool drafted = opinion_->toPlainText().trimmed().isEmpty() && !draft.trimmed().isEmpty();
    if (drafted) {
        const QSignalBlocker block(opinion_);
        opinion_->setPlainText(draft);
    }
    drafting_ = drafted;
    opinionState_->setVisible(drafted);
    confirmOpinion_->setVisible(drafted);
    showOpinionState();
}

bool CaseInfoDialog::opinionDrafted() const {
    return !draft_.isEmpty() && opinion_->toPlainText() == draft_ && !confirmOpinion_->isChecked();
}

void CaseInfoDialog::showOpinionState() {
    if (!drafting_) {
        return;  // the case's own opinion: nothing to say
    }
    if (opinionDrafted()) {
        opinionState_->setText(tr("Drafted from the results: the report prints this draft, following the results, until you change or confirm it."));
    } else if (opinion_->toPlainText() == draft_) {
        opinionState_->setText(tr("Confirmed: the case keeps this opinion as written."));
    } else {
        opinionState_->setText(tr("Changed: the case keeps this opinion as written."));
    }
    confirmOpinion_->setEnabled(opinion_->toPlainText() == draft_);
}

void CaseInfoDialog::retranslate() {
    setWindowTitle(tr("Case Information"));
    for (const auto& [l, text] : labels_) {
        l->setText(tr(text));
    }
    tabs_->setTabText(0, tr("&Case"));
    tabs_->setTabText(1, tr("&Facts"));
    tabs_->setTabText(2, tr("Attach&ments"));
    acceptedGiven_->setText(tr("given"));
    examiners_->setHorizontalHeaderLabels({tr("Name"), tr("Certificate number")});
    addExaminer_->setText(tr("Add"));
    removeExaminer_->setText(tr("Remove"));
    addDiagram_->setText(tr("Add Scene &Diagram…"));
    addOther_->setText(tr("Add &Other…"));
    removeAttachment_->setText(tr("&Remove"));
    confirmOpinion_->setText(tr("Con&firm"));
    confirmOpinion_->setToolTip(tr("Keep the drafted opinion as written, whatever the results become"));
    showOpinionState();
    refreshAttachments();
}

} // namespace crashspeed::ui
