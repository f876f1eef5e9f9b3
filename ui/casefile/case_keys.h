// The field names of the case file (docs/case-format.md), each written out
// once: the writer (case_json_write.cpp), the reader and its unknown-field
// checks (case_json_read.cpp), the validator's locations (case_validate.cpp)
// and the readable order of the indented file (json_text.cpp) all use them.
// A name that several objects share (version, notes, name, inputs, value,
// min, max) is one constant.
#pragma once

#include <QLatin1String>

#include <array>

namespace crashspeed::casefile::key {

// One declaration for each object, naming the fields it adds.
// The root object.
inline constexpr QLatin1String format{"format"}, version{"version"}, metadata{"metadata"},
    calculations{"calculations"}, attachments{"attachments"}, writtenBy{"written_by"},
    recovery{"recovery"};
// written_by (and version, commit), recovery.
inline constexpr QLatin1String software{"software"}, commit{"commit"}, saved{"saved"},
    originalPath{"original_path"};
// metadata (and notes), an examiner (name, certificate).
inline constexpr QLatin1String caseNumber{"case_number"}, commissioningParty{"commissioning_party"},
    accepted{"accepted"}, institution{"institution"}, examiners{"examiners"}, summary{"summary"},
    materials{"materials"}, vehicleData{"vehicle_data"}, damage{"damage"}, opinion{"opinion"},
    name{"name"}, certificate{"certificate"};
// A calculation (and inputs, uncertainty, recorded).
inline constexpr QLatin1String form{"form"}, label{"label"}, notes{"notes"};
// A calculation's input (value, a range's min and max, or choice; basis), its basis.
inline constexpr QLatin1String inputs{"inputs"}, value{"value"}, min{"min"}, max{"max"},
    choice{"choice"}, basis{"basis"}, kind{"kind"}, text{"text"}, note{"note"}, table{"table"},
    row{"row"}, column{"column"};
// A linked input's link (format version 3): the calculation (1-based) and its output.
inline constexpr QLatin1String link{"link"}, calculation{"calculation"}, output{"output"};
// The uncertainty set-up (and inputs), an uncertain input (distribution and
// min, max, mean, sd, mode), a correlation (first, second, r).
inline constexpr QLatin1String uncertainty{"uncertainty"}, samples{"samples"}, seed{"seed"},
    percentiles{"percentiles"}, correlations{"correlations"}, distribution{"distribution"},
    mean{"mean"}, sd{"sd"}, mode{"mode"}, first{"first"}, second{"second"}, r{"r"};
// The recorded results (version, commit, outputs, error): an output (value,
// min, max), the error (code, message).
inline constexpr QLatin1String recorded{"recorded"}, outputs{"outputs"}, error{"error"},
    code{"code"}, message{"message"};
// An attachment (and name).
inline constexpr QLatin1String role{"role"}, mime{"mime"}, description{"description"},
    data{"data"};

// The readable order of the fields in the indented file; other keys
// (parameter and output ids) follow in alphabetical order.
inline constexpr std::array writeOrder{
    format, software, version, writtenBy, recovery, metadata, calculations, attachments,
    // written_by, recovery
    commit, saved, originalPath,
    // metadata
    caseNumber, commissioningParty, accepted, institution, examiners, summary, materials, vehicleData, damage, opinion,
    // examiner, calculation, attachment
    name, certificate, form, label, role, mime, description, notes,
    // uncertainty (samples … correlations) inside a calculation
    samples, seed, percentiles, inputs, uncertainty, correlations, recorded,
    // uncertain input, correlation
    distribution, mean, sd, first, second, r,
    // input, basis, recorded output
    value, min, mode, max, choice, link, calculation, output, basis, kind, text, table, row, column, note, outputs, error, code, message, data};

} // namespace crashspeed::casefile::key
