// "Take from Calculation…" (issue #17): the outputs of the other
// calculations of the case an input may take (same unit, no cycle:
// models/case_links.h), one a line; choosing one links the input.
#pragma once

#include "models/case_links.h"

#include <QDialog>
#include <QIcon>

#include <optional>
#include <vector>

class QDialogButtonBox;
class QLabel;
class QListWidget;

namespace crashspeed::ui {

class LinkDialog : public QDialog {
    Q_OBJECT

public:
    // `symbol`: the input's symbol as text; `unit` its unit as shown.
    LinkDialog(const QString& symbol, const QString& unit, std::vector<LinkCandidate> candidates,
               QWidget* parent = nullptr);

    QListWidget* list() const { return list_; }
    const std::vector<LinkCandidate>& candidates() const { return candidates_; }
    // The output chosen, once accepted.
    std::optional<casefile::InputLink> chosen() const;

private:
    std::vector<LinkCandidate> candidates_;
    QLabel* heading_;
    QListWidget* list_;
    QDialogButtonBox* buttons_;
};

// The link icon of the fields (two chain links), drawn to the style's size.
QIcon linkIcon();

} // namespace crashspeed::ui
