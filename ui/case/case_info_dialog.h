// The case information (案件信息): case number, commissioning party (委托方),
// date of acceptance (受理时间), institution (鉴定机构), examiners (鉴定人),
// case summary (简要案情), examination materials (检材), vehicle technical data
// (车辆相关技术参数), damage (损坏状况), opinion (鉴定意见, drafted from the
// results when the case has none), notes, and the
// attachments, the scene diagram (道路交通事故现场图) first. OK makes it one
// undoable edit of the case.
#pragma once

#include "casefile/case_model.h"
#include "widgets/retranslating.h"

#include <QDialog>

#include <vector>

class QCheckBox;
class QDateEdit;
class QLabel;
class QLineEdit;
class QListWidget;
class QPlainTextEdit;
class QPushButton;
class QTableWidget;
class QTabWidget;

namespace crashspeed::ui {

class CaseInfoDialog : public Retranslating<QDialog> {
    Q_OBJECT

public:
    CaseInfoDialog(const casefile::Metadata& metadata, const std::vector<casefile::Attachment>& attachments,
                   QWidget* parent = nullptr);

    // The opinion drafted from the results (report/report_opinion.h). When
    // the case has no opinion, the field shows the draft, marked as drafted
    // until the examiner changes or confirms it; a draft left as it is is
    // kept as no opinion, so that the report drafts it from the results it
    // prints.
    void setDraftOpinion(const QString& draft);
    bool opinionDrafted() const;

    casefile::Metadata metadata() const;
    std::vector<casefile::Attachment> attachments() const { return attachments_; }

    // Adds a file as an attachment (an image: the scene diagram when the
    // role is SceneDiagram); false with error set when it cannot be.
    bool addAttachment(const QString& path, casefile::Attachment::Role role, QString* error = nullptr);
    QTabWidget* tabs() const { return tabs_; }
    void accept() override;  // checks the limits first

private:
    void retranslate() override;
    void refreshAttachments();
    void showAttachment(int index);
    void chooseAttachment(casefile::Attachment::Role role);
    void showOpinionState();


    std::vector<casefile::Attachment> attachments_;
    QTabWidget* tabs_;
    QLineEdit* caseNumber_;
    QLineEdit* party_;
    QCheckBox* acceptedGiven_;
    QDateEdit* accepted_;
    QLineEdit* institution_;
    QTableWidget* examiners_;
    QPushButton* addExaminer_;
    QPushButton* removeExaminer_;
    QPlainTextEdit* summary_;
    QPlainTextEdit* materials_;
    QPlainTextEdit* vehicleData_;
    QPlainTextEdit* damage_;
    QPlainTextEdit* opinion_;
    QPlainTextEdit* notes_;
    QLabel* opinionState_;
    QCheckBox* confirmOpinion_;
    QString draft_;
    bool drafting_ = false;  // the case had no opinion, and the field shows the draft
    QListWidget* attachmentList_;
    QLabel* preview_;
    QLineEdit* description_;
    QPushButton* addDiagram_;
    QPushButton* addOther_;
    QPushButton* removeAttachment_;
    std::vector<std::pair<QLabel*, const char*>> labels_;
};

} // namespace crashspeed::ui
