// Opening and saving case files and recovery (autosave) files. Saving is
// atomic and checked (SafeFile): a failed save leaves the previous file intact.
#pragma once

#include "casefile/case_json.h"

#include <QString>

namespace crashspeed::casefile {

struct SaveResult {
    bool ok = false;
    QString error;  // why the save failed (the previous file is intact)
};

// Reads and validates a case file. Refuses a missing, unreadable or
// non-regular file and one over limits::kMaxFileBytes without reading it all.
ReadResult loadCase(const QString& path);

// Validates the case, recomputes its results and writes the file atomically.
SaveResult saveCase(const Case& c, const QString& path, const WriterInfo& writer = currentWriter());

// Recovery files: the same format with a "recovery" object naming the file
// they recover (empty for a case never saved). loadRecovery() gives
// ReadResult::recovery; a plain case file read as recovery has none.
SaveResult saveRecovery(const Case& c, const QString& recoveryPath, const RecoveryInfo& info,
                        const WriterInfo& writer = currentWriter());
ReadResult loadRecovery(const QString& recoveryPath);

} // namespace crashspeed::casefile
