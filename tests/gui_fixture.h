// Shared fixture of the GUI tests (offscreen): throwaway settings in a
// temporary directory, the application identity and style, the English
// language (applied when the fixture is made), and a watchdog that closes any
// modal dialog a test did not expect and fails it; a throwaway folder for the
// recovery (autosave) files; and helpers that open and close a window, answer
// an expected message box and pick an Annex B cell. WindowSuite, below, is the
// base of the suites that test the main window.
#pragma once

#include "widgets/action_icons.h"
#include "annex/annex_picker.h"
#include "shell/app_setup.h"
#include "models/case_document.h"
#include "panel/input_row.h"
#include "shell/language.h"
#include "shell/main_window.h"
#include "shell/zoom.h"

#include <QApplication>
#include <QAbstractButton>
#include <QDialog>
#include <QDir>
#include <QLineEdit>
#include <QFile>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <QtTest>

#include <algorithm>
#include <functional>
#include <memory>

namespace crashspeed::test {

class UiTestFixture : public QObject {
public:
    UiTestFixture() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir_.path());
        QSettings::setPath(QSettings::IniFormat, QSettings::SystemScope, settingsDir_.path());
        QCoreApplication::setOrganizationName(QStringLiteral("CrashSpeedTest"));
        QCoreApplication::setApplicationName(QStringLiteral("CrashSpeedTest"));
        ui::installApplicationStyle();  // the application's own, as crashspeed runs
        ui::CaseDocument::setRecoveryDirectory(recoveryPath());
        watchdog_.setInterval(50);
        QObject::connect(&watchdog_, &QTimer::timeout, this, [this] { check(); });
        watchdog_.start();
        if (!language_.apply(QStringLiteral("en"))) {
            qFatal("the GUI test fixture cannot apply English");
        }
    }

    QString settingsPath() const { return settingsDir_.path(); }
    QString recoveryPath() const { return settingsDir_.filePath(QStringLiteral("recovery")); }
    // The recovery files there now (not their locks).
    QStringList recoveryFiles() const {
        QStringList out;
        for (const QFileInfo& info : QDir(recoveryPath()).entryInfoList({QStringLiteral("*.json")}, QDir::Files)) {
            out << info.absoluteFilePath();
        }
        return out;
    }
    void clearRecovery() { QDir(recoveryPath()).removeRecursively(); }
    ui::Language& language() { return language_; }
    ui::Zoom& zoom() { return zoom_; }

    // The next modal dialog is expected: handler runs on it (and should
    // accept or reject it).
    void expectDialog(std::function<void(QDialog*)> handler) {
        handler_ = std::move(handler);
        handled_ = false;
    }
    bool dialogHandled() const { return handled_; }
    // The next modal dialog is a message box: clicks its standard button, or
    // the button whose text (without "&") is buttonText. messageText() then
    // holds its text and informative text.
    void answerMessageBox(QMessageBox::StandardButton button) { answer(button, QString()); }
    void answerMessageBox(const QString& buttonText) { answer(QMessageBox::NoButton, buttonText); }
    QString messageText() const { return message_; }
    QString messageObjectName() const { return messageName_; }
    // Unexpected dialogs seen since the last call (each was closed).
    QStringList takeUnexpected() {
        QStringList out = unexpected_;
        unexpected_.clear();
        handled_ = false;
        return out;
    }
    // Fails the current test when a dialog nobody expected came since the
    // last call (a test's cleanup).
    void verifyNoUnexpectedDialog() {
        const QStringList unexpected = takeUnexpected();
        QVERIFY2(unexpected.isEmpty(), qPrintable(QStringLiteral("unexpected dialogs: ") + unexpected.join(QStringLiteral(", "))));
    }

    // A new main window in the fixture's language and zoom (of `size`, when
    // given), shown; false when the platform did not expose it.
    [[nodiscard]] bool openWindow(std::unique_ptr<ui::MainWindow>& window, QSize size = QSize()) {
        window = std::make_unique<ui::MainWindow>(language_, zoom_);
        if (size.isValid()) {
            window->resize(size);
        }
        window->show();
        return QTest::qWaitForWindowExposed(window.get());
    }

    // Closes `window` without a question: its case discarded, no recovery file
    // left (a test's cleanup; nothing when there is no window).
    static void closeWindow(std::unique_ptr<ui::MainWindow>& window) {
        if (window) {
            window->document()->discard();
            window.reset();
        }
    }

    // Picks cell (row, column) of the Annex B table behind `input`'s button
    // as a user does: clicks the button, selects the cell in the picker,
    // accepts it; false when no picker came or it did not have the cell.
    [[nodiscard]] bool pickAnnexCell(ui::InputRow* input, int row, int column) {
        auto picked = std::make_shared<bool>(false);
        expectDialog([row, column, picked](QDialog* dialog) {
            auto* picker = qobject_cast<ui::AnnexPicker*>(dialog);
            *picked = picker != nullptr && picker->selectCell(row, column);
            if (*picked) {
                picker->accept();
            } else {
                dialog->reject();
            }
        });
        QTest::mouseClick(input->annexButton(), Qt::LeftButton);
        if (!QTest::qWaitFor([this] { return dialogHandled(); })) {
            expectDialog(nullptr);  // no picker came: the next dialog is not for it
            return false;
        }
        return *picked;
    }

    // A writable copy of `source` at `path` (opening a case leaves a lock
    // beside it, so tests open copies); false when it cannot be made.
    [[nodiscard]] static bool writableCopy(const QString& source, const QString& path) {
        QFile::remove(path);
        return QFile::copy(source, path) && QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    }

private:
    void answer(QMessageBox::StandardButton button, const QString& buttonText) {
        message_.clear();
        messageName_.clear();
        expectDialog([this, button, buttonText](QDialog* dialog) {
            auto* box = qobject_cast<QMessageBox*>(dialog);
            if (box == nullptr) {
                unexpected_ << QStringLiteral("expected a message box, got ") + dialog->metaObject()->className();
                dialog->reject();
                return;
            }
            message_ = box->text() + QLatin1Char('\n') + box->informativeText();
            messageName_ = box->objectName();
            QAbstractButton* target = button != QMessageBox::NoButton ? box->button(button) : nullptr;
            for (QAbstractButton* b : box->buttons()) {
                if (target == nullptr && !buttonText.isEmpty() && b->text().remove(QLatin1Char('&')) == buttonText) {
                    target = b;
                }
            }
            if (target == nullptr) {
                unexpected_ << QStringLiteral("message box \"%1\" has no such button").arg(box->text());
                box->reject();
                return;
            }
            target->click();
        });
    }

    void check() {
        QWidget* modal = QApplication::activeModalWidget();
        if (modal == nullptr) {
            return;
        }
        auto* dialog = qobject_cast<QDialog*>(modal);
        // A progress dialog (a long report) asks nothing: it is left to finish,
        // unless a test expects it.
        if (!handler_ && qobject_cast<QProgressDialog*>(modal) != nullptr) {
            return;
        }
        if (handler_ && dialog != nullptr) {
            auto handler = std::move(handler_);
            handler_ = nullptr;
            handled_ = true;
            handler(dialog);
            return;
        }
        unexpected_ << modal->metaObject()->className() + QStringLiteral(" \"") + modal->windowTitle() + QLatin1Char('"');
        if (dialog != nullptr) {
            dialog->reject();
        } else {
            modal->close();
        }
    }

    QTemporaryDir settingsDir_;
    QTimer watchdog_;
    ui::Language language_;
    ui::Zoom zoom_;
    std::function<void(QDialog*)> handler_;
    bool handled_ = false;
    QString message_;
    QString messageName_;
    QStringList unexpected_;
};

// The base of a suite that tests the main window: the fixture, made once for
// the suite, and the window under test. By default each test starts in
// English with a new window (init) and ends with the window closed without a
// question and no dialog it did not expect (cleanup); a suite that starts or
// ends otherwise declares its own init() or cleanup() slot, which Qt Test
// calls instead (it looks the slot up in the suite's class first).
class WindowSuite : public QObject {
    Q_OBJECT

protected:
    // Shows the panel of form `formId` in the window under test and returns it.
    ui::FormPanel* showPanel(const QString& formId) {
        window_->showEntry(formId);
        return window_->formPanel(formId);
    }

    std::unique_ptr<UiTestFixture> fixture_;
    std::unique_ptr<ui::MainWindow> window_;

private slots:
    void initTestCase() { fixture_ = std::make_unique<UiTestFixture>(); }
    void init() {
        QVERIFY(fixture_->language().apply(QStringLiteral("en")));
        QVERIFY(fixture_->openWindow(window_));
    }
    void cleanup() {
        UiTestFixture::closeWindow(window_);
        fixture_->verifyNoUnexpectedDialog();
    }
};

// Types text into a field as a user does: select all, delete, type. Text
// that is not ASCII is inserted as an input method delivers it (full-width
// forms). Leave::tab then leaves the field, which makes the typing one undo
// step.
enum class Leave { stay, tab };
inline void typeInto(QLineEdit* edit, const QString& text, Leave leave = Leave::stay) {
    edit->setFocus();
    edit->selectAll();
    QTest::keyClick(edit, Qt::Key_Backspace);
    const bool ascii = std::all_of(text.begin(), text.end(), [](QChar c) { return c.unicode() < 128; });
    if (ascii) {
        QTest::keyClicks(edit, text);
    } else {
        edit->insert(text);
    }
    if (leave == Leave::tab) {
        QTest::keyClick(edit, Qt::Key_Tab);
    }
}

} // namespace crashspeed::test
