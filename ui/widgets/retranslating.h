// The one rule of a widget whose texts follow the interface language: when
// the language changes (QEvent::LanguageChange, which every widget receives
// when shell/language.cpp swaps the translators), it sets its texts anew,
// once, before its Qt base class handles the event.
//
//     class AnnexPanel : public Retranslating<QWidget> {
//         Q_OBJECT   // in the derived class; moc sees QWidget's meta-object
//         ...
//         void retranslate() override;  // also called by the constructor
//     };
//
// A class that handles other change events too overrides changeEvent and
// passes every event on to Retranslating<Base>::changeEvent.
#pragma once

#include <QEvent>

namespace crashspeed::ui {

template <class Base>
class Retranslating : public Base {
public:
    using Base::Base;

protected:
    // Sets every text of the widget in the current language.
    virtual void retranslate() = 0;

    void changeEvent(QEvent* event) override {
        if (event->type() == QEvent::LanguageChange) {
            retranslate();
        }
        Base::changeEvent(event);
    }
};

} // namespace crashspeed::ui
