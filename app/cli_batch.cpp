// crashspeed-cli batch: one form evaluated for every row of a CSV file, in
// chunks over the cores, the output written whole or not at all.
#include "cli_commands.h"

#include "cli_csv.h"
#include "cli_inputs.h"
#include "cli_json.h"

#include "band.h"
#include "registry.h"

#include "casefile/safe_file.h"

#include <QFile>
#include <QFileInfo>
#include <QIODevice>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <string_view>
#include <thread>

namespace crashspeed::cli {

namespace {

bool isRangeText(const InputSpec& input, std::string_view text) {
    return !input.isChoice() && text.find("..") != std::string_view::npos;
}

std::string systemError() { return std::strerror(errno); }

struct FileCloser {
    void operator()(std::FILE* f) const {
        if (f != nullptr) {
            std::fclose(f);
        }
    }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

struct BatchColumns {
    std::vector<std::size_t> input;  // input index of each CSV column
};

// Validates the header row; on error returns the message (usage error).
std::optional<std::string> readHeader(const FormSpec& form, const CsvReader& reader,
                                      BatchColumns& columns) {
    if (reader.fieldTooLong()) {
        return "the header cell in column " + std::to_string(reader.tooLongIndex() + 1) +
               " is longer than 1 MB: the header must hold parameter ids";
    }
    if (reader.unterminatedQuote()) {
        return std::string("the header has a quoted cell that is never closed");
    }
    std::vector<bool> seen(form.inputs.size(), false);
    columns.input.clear();
    for (std::size_t k = 0; k < reader.storedCount(); ++k) {
        const std::string_view id = trimmed(reader.fields()[k]);
        if (id.empty()) {
            return "header column " + std::to_string(k + 1) +
                   " is empty: every column needs a parameter id of " + form.id + " (" +
                   joinIds(form.inputs) + ")";
        }
        const int index = form.inputIndex(id);
        if (index < 0) {
            return unknownParameterMessage(form, id).english() + " (header column " +
                   std::to_string(k + 1) + ")";
        }
        const auto i = static_cast<std::size_t>(index);
        if (seen[i]) {
            return "column " + std::string(id) + " appears twice in the header: give each parameter at most once";
        }
        seen[i] = true;
        columns.input.push_back(i);
    }
    if (reader.fieldCount() > reader.storedCount()) {
        return "the header has " + std::to_string(reader.fieldCount()) + " columns but " + form.id +
               " has only " + std::to_string(form.inputs.size()) + " parameters";
    }
    return std::nullopt;
}

// Output column names: every output id, then (with bands) ID_min and ID_max.
// A band column whose name is already taken (throw-reconstruction has outputs
// vc0, vc0_min and vc0_max) is named ID_band_min / ID_band_max instead, so that
// no two columns share a name.
std::vector<std::string> bandColumnNames(const FormSpec& form,
                                         const std::vector<std::string>& taken) {
    std::vector<std::string> names;
    auto isTaken = [&](const std::string& name) {
        for (const auto& t : taken) {
            if (t == name) {
                return true;
            }
        }
        for (const auto& t : names) {
            if (t == name) {
                return true;
            }
        }
        return false;
    };
    for (const auto& output : form.outputs) {
        for (const char* suffix : {"min", "max"}) {
            std::string name = output.id + "_" + suffix;
            if (isTaken(name)) {
                name = output.id + "_band_" + suffix;
            }
            names.push_back(std::move(name));
        }
    }
    return names;
}

// One record of the input, as the evaluation of pass 2 needs it.
struct BatchRecord {
    std::vector<std::string> fields;  // the stored fields
    std::size_t fieldCount = 0;
    bool unterminated = false;
    bool tooLong = false;
    std::size_t tooLongIndex = 0;
    long long line = 0;
};

// The output rows of a run of records, and its failures.
struct BatchChunk {
    std::vector<BatchRecord> records;
    std::size_t size = 0;  // records in use (the vector is reused)
    std::string csv;
    long long failed = 0;
    long long firstFailedLine = 0;
    std::string firstFailure;
};

// Evaluates the chunk's records into its CSV rows (input cells as given,
// the outputs, the bands with ranges, the error).
void evaluateChunk(const FormSpec& form, const BatchColumns& columns, bool anyRange, BatchChunk& chunk) {
    CsvWriter writer;  // in memory
    writer.text().swap(chunk.csv);
    writer.text().clear();
    chunk.failed = 0;
    chunk.firstFailure.clear();
    const std::size_t nCols = columns.input.size();
    const std::size_t nOut = form.outputs.size();
    const std::vector<double> defaults = form.defaults();
    std::vector<double> values(defaults.size());
    std::vector<InputValue> ranged(defaults.size());
    std::string error;
    EvalResult result;
    BandedResult banded;
    for (std::size_t row = 0; row < chunk.size; ++row) {
        const BatchRecord& record = chunk.records[row];
        error.clear();
        values.assign(defaults.begin(), defaults.end());
        bool rowRanged = false;
        if (record.unterminated) {
            error = "a quoted cell of this row is not closed before the end of the input";
        } else if (record.tooLong) {
            error = "the cell in column " + std::to_string(record.tooLongIndex + 1) + " is longer than 1 MB";
        } else if (record.fieldCount != nCols) {
            error = "this row has " + std::to_string(record.fieldCount) + (record.fieldCount == 1 ? " cell" : " cells") +
                    " but the header has " + std::to_string(nCols);
        } else {
            for (std::size_t i = 0; i < defaults.size(); ++i) {
                ranged[i] = InputValue::fixed(defaults[i]);
            }
            for (std::size_t k = 0; k < nCols; ++k) {
                const std::string_view cell = trimmed(record.fields[k]);
                if (cell.empty()) {
                    continue;  // default
                }
                const std::size_t i = columns.input[k];
                // The common cell, a plain number in range, without building a
                // ParsedValue: parseValue() gives the same value for it.
                if (!form.inputs[i].isChoice()) {
                    const auto number = parseNumber(cell);
                    if (number && form.inputs[i].contains(*number)) {
                        ranged[i] = InputValue::fixed(*number);
                        values[i] = *number;
                        continue;
                    }
                }
                ParsedValue parsed = parseValue(form.inputs[i], cell);
                if (parsed.error || !parsed.value) {
                    error = parsed.error ? parsed.error->english() : form.inputs[i].id + " could not be read";
                    break;
                }
                ranged[i] = *parsed.value;
                values[i] = parsed.value->value;
                rowRanged = rowRanged || parsed.value->ranged();
            }
        }
        const EvalResult* r = nullptr;
        if (error.empty()) {
            if (rowRanged) {
                banded = evaluateWithBands(form, ranged);
                r = &banded.nominal;
            } else {
                result = evaluate(form, values, false, true);  // the CSV has no warnings column
                r = &result;
            }
            if (!r->ok()) {
                error = r->error->english();
            }
        }
        // The input cells as given.
        for (std::size_t k = 0; k < nCols; ++k) {
            const bool cellTooLong = record.tooLong && record.tooLongIndex == k;
            if (k < record.fields.size() && k < record.fieldCount && !cellTooLong) {
                writer.field(record.fields[k]);
            } else {
                writer.empty();
            }
        }
        const bool ok = error.empty();
        for (std::size_t o = 0; o < nOut; ++o) {
            const auto value = ok ? r->output(static_cast<int>(o)) : std::nullopt;
            if (value) {
                writer.number(*value);
            } else {
                writer.empty();
            }
        }
        if (anyRange) {
            for (std::size_t o = 0; o < nOut; ++o) {
                std::optional<Band> band;
                if (ok && rowRanged) {
                    band = o < banded.bands.size() ? banded.bands[o] : std::nullopt;
                } else if (ok) {
                    if (const auto value = r->output(static_cast<int>(o))) {
                        band = Band{*value, *value};  // no range in this row: the band is the value
                    }
                }
                if (band) {
                    writer.number(band->min);
                    writer.number(band->max);
                } else {
                    writer.empty();
                    writer.empty();
                }
            }
        }
        if (ok) {
            writer.empty();
        } else {
            ++chunk.failed;
            const std::string message = oneLine(error);
            if (chunk.firstFailure.empty()) {
                chunk.firstFailure = message;
                chunk.firstFailedLine = record.line;
            }
            writer.field(message);
        }
        writer.endRow();
    }
    writer.text().swap(chunk.csv);
}

// Reads up to `capacity` records into the chunk; false when none is left.
bool readChunk(CsvReader& reader, BatchChunk& chunk, std::size_t capacity) {
    chunk.size = 0;
    if (chunk.records.size() < capacity) {
        chunk.records.resize(capacity);
    }
    while (chunk.size < capacity && reader.next()) {
        BatchRecord& record = chunk.records[chunk.size++];
        const std::size_t stored = reader.storedCount();
        record.fields.resize(stored);
        for (std::size_t k = 0; k < stored; ++k) {
            record.fields[k].assign(reader.fields()[k]);
        }
        record.fieldCount = reader.fieldCount();
        record.unterminated = reader.unterminatedQuote();
        record.tooLong = reader.fieldTooLong();
        record.tooLongIndex = reader.tooLongIndex();
        record.line = reader.line();
    }
    return chunk.size > 0;
}

std::string pathText(const QString& path) { return utf8(path); }

} // namespace

int runBatch(const BatchRequest& request) {
    const std::string formId = utf8(request.form);
    if (request.form.isEmpty()) {
        printError("batch needs a form id: crashspeed-cli batch FORM [--in F.csv] [--out F.csv]");
        return kExitUsage;
    }
    const FormSpec* form = findForm(formId);
    if (form == nullptr) {
        printError(unknownFormMessage(formId).english());
        return kExitUsage;
    }
    const bool fromStdin = request.inPath.isEmpty() || request.inPath == QLatin1String("-");
    const bool toStdout = request.outPath.isEmpty() || request.outPath == QLatin1String("-");
    const std::string inName = fromStdin ? std::string("standard input") : pathText(request.inPath);

    // Open the input (and, for standard input, a spool for the second pass).
    File inFile;
    File spool;
    std::FILE* in = stdin;
    if (!fromStdin) {
        const QFileInfo info(request.inPath);
        if (info.isDir()) {
            printError("cannot read " + inName + ": it is a directory");
            return kExitUsage;
        }
        inFile.reset(std::fopen(QFile::encodeName(request.inPath).constData(), "rb"));
        if (!inFile) {
            printError("cannot read " + inName + ": " + systemError());
            return kExitUsage;
        }
        in = inFile.get();
        if (!toStdout && sameFile(request.outPath, request.inPath)) {
            printError("--in and --out name the same file (" + inName +
                       "): writing would destroy the input; choose another output file");
            return kExitUsage;
        }
    } else {
        spool.reset(std::tmpfile());
        if (!spool) {
            printError("cannot create a temporary file to hold standard input: " + systemError());
            return kExitUsage;
        }
    }

    // Pass 1: the header, and whether any cell holds a range.
    BatchColumns columns;
    bool maybeRange = false;
    bool anyRange = false;
    {
        CsvReader reader(in, spool.get());
        reader.setMaxFields(form->inputs.size() + 1);
        if (!reader.next()) {
            if (reader.readError()) {
                printError("cannot read " + inName + ": " + systemError());
            } else {
                printError(inName + " is empty: the first row must be a header of parameter ids of " +
                           form->id + " (" + joinIds(form->inputs) + ")");
            }
            return kExitUsage;
        }
        if (auto problem = readHeader(*form, reader, columns)) {
            printError(*problem);
            return kExitUsage;
        }
        // Every range is written with "..": when the rest of the bytes hold
        // none, no cell is a range, and the rows need no parsing here.
        maybeRange = reader.restContains("..");
        if (reader.readError()) {
            printError("cannot read " + inName + ": " + systemError());
            return kExitUsage;
        }
        if (reader.copyError()) {
            printError("cannot spool standard input to a temporary file: " + systemError());
            return kExitUsage;
        }
    }
    std::FILE* source = fromStdin ? spool.get() : in;
    auto rewind = [&] {
        if (std::fflush(source) != 0 || std::fseek(source, 0, SEEK_SET) != 0) {
            printError("cannot read " + inName + " a second time: " + systemError());
            return false;
        }
        return true;
    };
    if (maybeRange) {
        // Pass 1b: whether a cell of an input column really is a range.
        if (!rewind()) {
            return kExitUsage;
        }
        CsvReader reader(source);
        reader.setMaxFields(form->inputs.size() + 1);
        reader.next();  // the header, validated above
        reader.setMaxFields(columns.input.size());
        while (!anyRange && reader.next()) {
            for (std::size_t k = 0; k < reader.storedCount(); ++k) {
                if (isRangeText(form->inputs[columns.input[k]], reader.fields()[k])) {
                    anyRange = true;
                    break;
                }
            }
        }
        if (reader.readError()) {
            printError("cannot read " + inName + ": " + systemError());
            return kExitUsage;
        }
    }
    if (!rewind()) {
        return kExitUsage;
    }

    // The output. A file goes through a SafeFile: it appears, complete,
    // only when every row is written, and a failure (a full disk) leaves
    // what was there before. An existing pipe or device (a FIFO, /dev/null,
    // /dev/stdout) is written as it comes, like standard output.
    File outFile;
    std::optional<casefile::SafeFile> safeOut;
    std::FILE* out = stdout;
    if (!toStdout) {
        const QFileInfo outInfo(request.outPath);
        if (outInfo.exists() && !outInfo.isFile() && !outInfo.isDir()) {
            outFile.reset(std::fopen(QFile::encodeName(request.outPath).constData(), "wb"));
            if (!outFile) {
                printError("cannot write " + pathText(request.outPath) + ": " + systemError());
                return kExitUsage;
            }
            out = outFile.get();
        } else {
            safeOut.emplace(request.outPath);
            if (!safeOut->open()) {
                printError(utf8(safeOut->errorString()));
                return kExitUsage;
            }
        }
    }
    QIODevice* device = safeOut ? safeOut->device() : nullptr;
    CsvWriter writer = device != nullptr ? CsvWriter([device](std::string_view bytes) {
        return device->write(bytes.data(), static_cast<qint64>(bytes.size())) == static_cast<qint64>(bytes.size());
    })
                                         : CsvWriter(out);

    // Pass 2: evaluate every row.
    CsvReader reader(source);
    reader.setMaxFields(form->inputs.size() + 1);
    reader.next();  // the header, validated above
    reader.setMaxFields(columns.input.size());

    const std::size_t nCols = columns.input.size();
    std::vector<std::string> header;
    for (std::size_t k = 0; k < nCols; ++k) {
        header.push_back(form->inputs[columns.input[k]].id);
    }
    for (const auto& output : form->outputs) {
        header.push_back(output.id);
    }
    if (anyRange) {
        for (auto& name : bandColumnNames(*form, header)) {
            header.push_back(std::move(name));
        }
    }
    header.emplace_back("error");
    for (const auto& name : header) {
        writer.field(name);
    }
    writer.endRow();

    // A failed write: the SafeFile names the error ("No space left on
    // device"); its commit fails and removes what was written.
    const auto writeFailed = [&] {
        if (safeOut) {
            safeOut->commit();
            printError(utf8(safeOut->errorString()));
        } else {
            printError("cannot write " + (toStdout ? std::string("standard output") : pathText(request.outPath)) +
                       ": " + systemError());
        }
        return kExitUsage;
    };
    if (!writer.flush()) {
        return writeFailed();
    }

    // Pass 2 proper: one chunk of rows per core is read, the chunks are
    // evaluated at once, one on each core, and written in input order; the
    // output is the same for any number of threads.
    constexpr std::size_t kChunkRows = 4096;
    const unsigned threads = std::max(1U, std::thread::hardware_concurrency());
    std::vector<BatchChunk> chunks(threads);
    long long rows = 0;
    long long failed = 0;
    long long firstFailedLine = 0;
    std::string firstFailure;
    bool more = true;
    while (more && !writer.failed()) {
        std::size_t filled = 0;
        while (filled < chunks.size() && (more = readChunk(reader, chunks[filled], kChunkRows))) {
            ++filled;
        }
        std::vector<std::thread> pool;
        for (std::size_t c = 1; c < filled; ++c) {
            pool.emplace_back([&, c] { evaluateChunk(*form, columns, anyRange, chunks[c]); });
        }
        if (filled > 0) {
            evaluateChunk(*form, columns, anyRange, chunks[0]);
        }
        for (auto& t : pool) {
            t.join();
        }
        for (std::size_t c = 0; c < filled; ++c) {
            rows += static_cast<long long>(chunks[c].size);
            failed += chunks[c].failed;
            if (firstFailure.empty() && !chunks[c].firstFailure.empty()) {
                firstFailure = chunks[c].firstFailure;
                firstFailedLine = chunks[c].firstFailedLine;
            }
            writer.raw(chunks[c].csv);
        }
    }
    const bool written = writer.flush();
    if (reader.readError()) {
        printError("cannot read " + inName + ": " + systemError());
        return kExitUsage;  // the SafeFile goes, unwritten
    }
    if (!written) {
        return writeFailed();
    }
    if (safeOut && !safeOut->commit()) {
        printError(utf8(safeOut->errorString()));
        return kExitUsage;
    }
    if (outFile) {
        if (std::fclose(outFile.release()) != 0) {
            printError("cannot write " + pathText(request.outPath) + ": " + systemError());
            return kExitUsage;
        }
    }
    if (failed > 0) {
        printError(std::to_string(failed) + " of " + std::to_string(rows) +
                   (rows == 1 ? " row" : " rows") + " failed; the first, on line " +
                   std::to_string(firstFailedLine) + ": " + firstFailure);
        return kExitDomain;
    }
    return kExitOk;
}

} // namespace crashspeed::cli
