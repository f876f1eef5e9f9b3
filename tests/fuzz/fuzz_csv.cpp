// Fuzzes the batch path of crashspeed-cli in process: the CSV reader
// (app/cli_csv.h) on its own, parseInputValue on every cell, and the whole of
// runBatch (app/cli_commands.h) from a file to a file. Byte 0 picks the form;
// the rest is the CSV. Invariants: no crash or sanitizer report; the exit
// status is 0, 2 or 3; unless it is a usage error (2), there is one output
// row per input record, every row has the header's width, no output cell is
// NaN or infinity, a failed row has no outputs, and every band holds its
// value. Run with -close_fd_mask=2: runBatch reports on stderr.
#include "fuzz_support.h"

#include "cli_commands.h"
#include "cli_csv.h"

#include "registry.h"
#include "value_parse.h"

#include <QString>

#include <string>
#include <unistd.h>

using namespace crashspeed;
using crashspeed::cli::CsvReader;

namespace {

// A row with a range runs a band search (thousands of evaluations): a few
// per input keep each run fast.
constexpr std::size_t kMaxRanges = 3;

std::string scratch(const char* name) {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir != nullptr && *dir != 0 ? dir : "/tmp") + "/crashspeed-fuzz-csv-" +
           std::to_string(::getpid()) + "-" + name;
}
const std::string& inPath() {
    static const std::string path = scratch("in.csv");
    return path;
}
const std::string& outPath() {
    static const std::string path = scratch("out.csv");
    return path;
}

struct Records {
    std::vector<std::vector<std::string>> rows;
    bool unterminated = false;
};

// Reads a whole file with CsvReader, checking the reader's own promises.
Records readAll(const std::string& path, std::size_t maxFields) {
    Records out;
    std::FILE* f = std::fopen(path.c_str(), "rb");
    FUZZ_CHECK(f != nullptr, "cannot reopen a scratch file");
    CsvReader reader(f);
    reader.setMaxFields(maxFields);
    long long lastLine = 0;
    while (reader.next()) {
        FUZZ_CHECK(reader.storedCount() <= reader.maxFields(), "more fields stored than allowed");
        FUZZ_CHECK(reader.storedCount() <= reader.fieldCount(), "stored more fields than read");
        FUZZ_CHECK(reader.fieldCount() >= 1, "a record without a field");
        FUZZ_CHECK(reader.line() > lastLine, "record lines do not increase");
        lastLine = reader.line();
        std::vector<std::string> row;
        for (std::size_t k = 0; k < reader.storedCount(); ++k) {
            FUZZ_CHECK(reader.fields()[k].size() <= cli::kMaxFieldBytes, "a field over the limit");
            row.push_back(reader.fields()[k]);
        }
        out.unterminated = out.unterminated || reader.unterminatedQuote();
        out.rows.push_back(std::move(row));
    }
    FUZZ_CHECK(!reader.readError(), "read error on a scratch file");
    std::fclose(f);
    return out;
}

bool writeFile(const std::string& path, std::string_view bytes) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) {
        return false;
    }
    const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    return std::fclose(f) == 0 && ok;
}

// An output cell: empty, or a finite number as parseNumber reads it.
std::optional<double> numberCell(const std::string& cell, const char* what) {
    if (cell.empty()) {
        return std::nullopt;
    }
    const auto value = parseNumber(cell);
    FUZZ_CHECK(value.has_value(), what);
    return value;
}

void checkOutput(const FormSpec& form, const Records& in, int exitCode) {
    const Records out = readAll(outPath(), 1U << 16);
    FUZZ_CHECK(!out.unterminated, "the output has an unterminated quote");
    FUZZ_CHECK(out.rows.size() == in.rows.size(), "not one output row per input record");
    const auto& header = out.rows.front();
    FUZZ_CHECK(!header.empty() && header.back() == "error", "the last column is not error");
    const std::size_t nOut = form.outputs.size();
    // The input columns, then the outputs, then (with ranges) min and max of each.
    std::size_t nCols = 0;
    bool bands = false;
    bool found = false;
    for (const std::size_t mult : {std::size_t{1}, std::size_t{3}}) {
        if (header.size() < 1 + mult * nOut) {
            continue;
        }
        const std::size_t cols = header.size() - 1 - mult * nOut;
        bool match = true;
        for (std::size_t o = 0; o < nOut && match; ++o) {
            match = header[cols + o] == form.outputs[o].id;
        }
        if (match) {
            nCols = cols;
            bands = mult == 3;
            found = true;
            break;
        }
    }
    FUZZ_CHECK(found, "the output header does not list the outputs");
    FUZZ_CHECK(nCols == in.rows.front().size(), "the output header does not repeat the input columns");
    bool anyFailed = false;
    for (std::size_t r = 1; r < out.rows.size(); ++r) {
        const auto& row = out.rows[r];
        FUZZ_CHECK(row.size() == header.size(), "an output row is not as wide as the header");
        const bool failed = !row.back().empty();
        anyFailed = anyFailed || failed;
        for (std::size_t o = 0; o < nOut; ++o) {
            const auto value = numberCell(row[nCols + o], "an output cell is not a finite number");
            FUZZ_CHECK(!failed || !value, "a failed row has an output");
            if (!bands) {
                continue;
            }
            const auto lo = numberCell(row[nCols + nOut + 2 * o], "a band cell is not a finite number");
            const auto hi = numberCell(row[nCols + nOut + 2 * o + 1], "a band cell is not a finite number");
            FUZZ_CHECK(lo.has_value() == hi.has_value(), "half a band");
            FUZZ_CHECK(!failed || !lo, "a failed row has a band");
            if (lo) {
                FUZZ_CHECK(*lo <= *hi, "band min > max");
            }
            if (value) {
                FUZZ_CHECK(lo && *lo <= *value && *value <= *hi, "the band does not hold the value");
            }
        }
    }
    FUZZ_CHECK((exitCode == cli::kExitDomain) == anyFailed, "exit status 3 exactly when a row failed");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) {
        return 0;
    }
    const FormSpec& form = fuzz::formOf(data[0]);
    const std::string_view csv(reinterpret_cast<const char*>(data + 1), size - 1);
    FUZZ_CHECK(writeFile(inPath(), csv), "cannot write a scratch file");

    // 1. The reader alone, and every cell as a value of its column's parameter.
    const Records in = readAll(inPath(), form.inputs.size() + 1);
    for (std::size_t r = 1; r < in.rows.size(); ++r) {
        for (std::size_t k = 0; k < in.rows[r].size(); ++k) {
            const InputSpec& input = form.inputs[k % form.inputs.size()];
            const ParsedValue parsed = parseInputValue(input, cli::trimmed(in.rows[r][k]));
            FUZZ_CHECK(parsed.value.has_value() != parsed.error.has_value(), "exactly one of value and error");
        }
    }

    // 2. The whole batch.
    std::size_t ranges = 0;
    for (std::size_t at = csv.find(".."); at != std::string_view::npos; at = csv.find("..", at + 2)) {
        ++ranges;
    }
    if (ranges > kMaxRanges) {
        return 0;
    }
    cli::BatchRequest request;
    request.form = QString::fromStdString(form.id);
    request.inPath = QString::fromStdString(inPath());
    request.outPath = QString::fromStdString(outPath());
    const int exitCode = cli::runBatch(request);
    FUZZ_CHECK(exitCode == cli::kExitOk || exitCode == cli::kExitUsage || exitCode == cli::kExitDomain,
               "unexpected exit status");
    if (exitCode != cli::kExitUsage) {
        checkOutput(form, in, exitCode);
    }
    return 0;
}
