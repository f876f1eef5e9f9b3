// The interface language, switchable at run time: swaps the application's
// translator and Qt's own (qtbase_zh_CN), sets the default locale; every
// widget then receives QEvent::LanguageChange and retranslates itself.
#pragma once

#include <QObject>
#include <QTranslator>

namespace crashspeed::ui {

class Language : public QObject {
    Q_OBJECT

public:
    explicit Language(QObject* parent = nullptr);
    ~Language() override;

    static QStringList codes();                     // "en", "zh_CN"
    static QString displayName(const QString& code);  // in that language
    static bool isKnown(const QString& code);

    // Applies a language; false (and no change) for an unknown code.
    bool apply(const QString& code);
    QString current() const { return current_; }

signals:
    void changed(const QString& code);

private:
    QTranslator app_;
    QTranslator qt_;
    bool installed_ = false;
    QString current_;
};

} // namespace crashspeed::ui
