// Marks user-visible core text for lupdate while keeping the core free of Qt.
#pragma once

#ifndef QT_TRANSLATE_NOOP
#define QT_TRANSLATE_NOOP(scope, x) x
#endif

// Every translatable string of the core lives in the context "core"; the UI
// translates it with QCoreApplication::translate("core", text).
#define CS_TR(text) QT_TRANSLATE_NOOP("core", text)
