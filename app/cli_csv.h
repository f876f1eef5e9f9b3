// Streaming CSV (RFC 4180) reading and writing for `crashspeed-cli batch`.
// Rows are read one at a time into reused buffers, so a file of any length
// is processed in bounded memory.
#pragma once

#include <cstddef>
#include <cstdio>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace crashspeed::cli {

// A cell longer than this is rejected (the row fails; in the header: usage error).
inline constexpr std::size_t kMaxFieldBytes = std::size_t{1} << 20;

class CsvReader {
public:
    // Reads from `in`. When `copy` is given, every byte read is also written
    // to it (used to spool standard input for the second pass).
    explicit CsvReader(std::FILE* in, std::FILE* copy = nullptr);

    // Reads the next record, skipping blank lines. False at the end of the
    // input or on a read error (see readError()).
    bool next();

    // The record's fields; only the first maxFields() are stored.
    const std::vector<std::string>& fields() const { return fields_; }
    std::size_t storedCount() const { return count_ < maxFields_ ? count_ : maxFields_; }
    std::size_t fieldCount() const { return count_; }  // all fields of the record
    void setMaxFields(std::size_t n) { maxFields_ = n; }
    std::size_t maxFields() const { return maxFields_; }

    // Reads (and copies) the rest of the input without parsing it; true when
    // its bytes contain `pair` (two bytes) anywhere. A cheap pre-check before
    // a record-by-record search for it.
    bool restContains(const char (&pair)[3]);

    bool fieldTooLong() const { return tooLong_; }          // some field exceeded kMaxFieldBytes
    std::size_t tooLongIndex() const { return tooLongIndex_; }
    bool unterminatedQuote() const { return unterminated_; }  // the input ended inside quotes
    bool readError() const { return readError_; }
    bool copyError() const { return copyError_; }
    long long line() const { return recordLine_; }  // physical line where the record starts

private:
    bool fill();
    int get() {
        if (pos_ == len_ && !fill()) {
            return -1;
        }
        return static_cast<unsigned char>(buffer_[pos_++]);
    }
    int peek() {
        if (pos_ == len_ && !fill()) {
            return -1;
        }
        return static_cast<unsigned char>(buffer_[pos_]);
    }
    bool readRecord();
    void startField();
    void endField() { ++count_; }
    void append(char c) {
        if (++fieldBytes_ > kMaxFieldBytes) {
            if (!tooLong_) {
                tooLong_ = true;
                tooLongIndex_ = count_;
            }
            if (current_ != nullptr) {
                current_->clear();
                current_ = nullptr;
            }
            return;
        }
        if (current_ != nullptr) {
            current_->push_back(c);
        }
    }

    std::FILE* in_;
    std::FILE* copy_;
    std::vector<char> buffer_;
    std::size_t pos_ = 0;
    std::size_t len_ = 0;
    bool eof_ = false;
    bool first_ = true;
    bool readError_ = false;
    bool copyError_ = false;

    std::vector<std::string> fields_;
    std::string* current_ = nullptr;
    std::size_t fieldBytes_ = 0;
    std::size_t count_ = 0;
    std::size_t maxFields_ = 1024;
    bool tooLong_ = false;
    std::size_t tooLongIndex_ = 0;
    bool unterminated_ = false;
    bool firstQuoted_ = false;
    long long line_ = 1;
    long long recordLine_ = 0;
};

class CsvWriter {
public:
    explicit CsvWriter(std::FILE* out);
    // Every 64 KiB (and each raw() and flush()) goes to `sink`, which returns
    // false when it could not take them (the writer has failed() then).
    using Sink = std::function<bool(std::string_view bytes)>;
    explicit CsvWriter(Sink sink);
    CsvWriter();  // in memory: text() holds what is written
    std::string& text() { return buffer_; }
    ~CsvWriter();
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;

    void field(std::string_view text);  // quoted when needed
    void number(double value);          // shortest round-trip form; empty if not finite
    void empty();
    void endRow();
    void raw(std::string_view rows);  // whole rows written elsewhere
    bool flush();  // false on a write error
    bool failed() const { return failed_; }

private:
    void separator();
    void maybeFlush() {
        if ((out_ != nullptr || sink_) && buffer_.size() >= kFlushAt) {
            flush();
        }
    }
    bool put(std::string_view bytes);
    static constexpr std::size_t kFlushAt = std::size_t{1} << 16;
    std::FILE* out_;
    Sink sink_;
    std::string buffer_;
    bool rowStart_ = true;
    bool failed_ = false;
};

// Trims spaces and tabs at both ends.
std::string_view trimmed(std::string_view text);

} // namespace crashspeed::cli
