#include "cli_csv.h"

#include <charconv>
#include <cmath>
#include <string_view>
#include <utility>

namespace crashspeed::cli {

namespace {
constexpr std::size_t kChunk = std::size_t{1} << 16;
}

CsvReader::CsvReader(std::FILE* in, std::FILE* copy) : in_(in), copy_(copy), buffer_(kChunk) {}

bool CsvReader::fill() {
    if (eof_) {
        return false;
    }
    len_ = std::fread(buffer_.data(), 1, buffer_.size(), in_);
    pos_ = 0;
    if (len_ < buffer_.size()) {
        if (std::ferror(in_) != 0) {
            readError_ = true;
        }
        eof_ = true;
    }
    if (copy_ != nullptr && len_ > 0 && std::fwrite(buffer_.data(), 1, len_, copy_) != len_) {
        copyError_ = true;
    }
    if (first_) {
        first_ = false;
        if (len_ >= 3 && buffer_[0] == '\xEF' && buffer_[1] == '\xBB' && buffer_[2] == '\xBF') {
            pos_ = 3;  // UTF-8 byte order mark
        }
    }
    return pos_ < len_;
}

bool CsvReader::restContains(const char (&pair)[3]) {
    bool found = false;
    char previous = '\0';
    while (pos_ < len_ || fill()) {
        const std::string_view chunk(buffer_.data() + pos_, len_ - pos_);
        found = found || (previous == pair[0] && chunk.front() == pair[1]) ||
                chunk.find(std::string_view(pair, 2)) != std::string_view::npos;
        previous = chunk.back();
        pos_ = len_;
    }
    return found;
}

void CsvReader::startField() {
    fieldBytes_ = 0;
    if (count_ < maxFields_) {
        if (fields_.size() <= count_) {
            fields_.emplace_back();
        }
        current_ = &fields_[count_];
        current_->clear();
    } else {
        current_ = nullptr;
    }
}

bool CsvReader::readRecord() {
    enum class State { FieldStart, Unquoted, Quoted, QuoteInQuoted };
    count_ = 0;
    tooLong_ = false;
    unterminated_ = false;
    firstQuoted_ = false;
    recordLine_ = line_;
    bool sawAny = false;
    State state = State::FieldStart;
    startField();
    for (;;) {
        const int c = get();
        if (c < 0) {
            if (!sawAny) {
                return false;
            }
            unterminated_ = state == State::Quoted;
            endField();
            return true;
        }
        sawAny = true;
        const char ch = static_cast<char>(c);
        switch (state) {
        case State::Quoted:
            if (ch == '"') {
                state = State::QuoteInQuoted;
            } else {
                if (ch == '\n') {
                    ++line_;
                }
                append(ch);
            }
            continue;
        case State::QuoteInQuoted:
            if (ch == '"') {
                append('"');
                state = State::Quoted;
                continue;
            }
            break;  // a delimiter, a line end, or (lenient) text after the closing quote
        case State::FieldStart:
            if (ch == '"') {
                // A quoted field; spaces before the opening quote are dropped.
                if (current_ != nullptr) {
                    current_->clear();
                }
                fieldBytes_ = 0;
                if (count_ == 0) {
                    firstQuoted_ = true;
                }
                state = State::Quoted;
                continue;
            }
            if (ch == ' ' || ch == '\t') {
                append(ch);  // still at the start: a quote may follow
                continue;
            }
            break;
        case State::Unquoted:
            break;
        }
        if (ch == ',') {
            endField();
            startField();
            state = State::FieldStart;
        } else if (ch == '\n') {
            ++line_;
            endField();
            return true;
        } else if (ch == '\r') {
            ++line_;
            if (peek() == '\n') {
                ++pos_;
            }
            endField();
            return true;
        } else {
            append(ch);
            state = State::Unquoted;
        }
    }
}

bool CsvReader::next() {
    while (readRecord()) {
        const bool blank = count_ == 1 && !firstQuoted_ && !tooLong_ &&
                           (fields_.empty() || trimmed(fields_[0]).empty());
        if (!blank) {
            return true;
        }
    }
    return false;
}

std::string_view trimmed(std::string_view text) {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) {
        text.remove_prefix(1);
    }
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) {
        text.remove_suffix(1);
    }
    return text;
}

CsvWriter::CsvWriter(std::FILE* out) : out_(out) { buffer_.reserve(kFlushAt + 4096); }

CsvWriter::CsvWriter(Sink sink) : out_(nullptr), sink_(std::move(sink)) { buffer_.reserve(kFlushAt + 4096); }

bool CsvWriter::put(std::string_view bytes) {
    if (sink_) {
        return bytes.empty() || sink_(bytes);
    }
    return std::fwrite(bytes.data(), 1, bytes.size(), out_) == bytes.size();
}

CsvWriter::CsvWriter() : out_(nullptr) {}

CsvWriter::~CsvWriter() { flush(); }

void CsvWriter::raw(std::string_view rows) {
    if (out_ == nullptr && !sink_) {
        buffer_.append(rows);
        return;
    }
    if (!flush()) {
        return;
    }
    if (!put(rows)) {
        failed_ = true;
    }
}

void CsvWriter::separator() {
    if (!rowStart_) {
        buffer_.push_back(',');
    }
    rowStart_ = false;
}

void CsvWriter::field(std::string_view text) {
    separator();
    if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
        buffer_.append(text);
    } else {
        buffer_.push_back('"');
        for (char c : text) {
            if (c == '"') {
                buffer_.push_back('"');
            }
            buffer_.push_back(c);
        }
        buffer_.push_back('"');
    }
    maybeFlush();
}

void CsvWriter::number(double value) {
    separator();
    if (!std::isfinite(value)) {
        return;  // never reached: the core guarantees finite values
    }
    if (value == 0) {
        value = 0;  // no "-0"
    }
    // Straight into the buffer (24 characters hold any double's shortest form).
    const std::size_t at = buffer_.size();
    buffer_.resize(at + 32);
    const auto [end, ec] = std::to_chars(buffer_.data() + at, buffer_.data() + buffer_.size(), value);
    buffer_.resize(ec == std::errc() ? static_cast<std::size_t>(end - buffer_.data()) : at);
}

void CsvWriter::empty() { separator(); }

void CsvWriter::endRow() {
    buffer_.push_back('\n');
    rowStart_ = true;
    maybeFlush();
}

bool CsvWriter::flush() {
    if (out_ == nullptr && !sink_) {
        return true;
    }
    if (failed_) {
        buffer_.clear();  // nothing more goes out after a failed write
        return false;
    }
    if (!buffer_.empty()) {
        if (!put(buffer_)) {
            failed_ = true;
        }
        buffer_.clear();
    }
    if (out_ != nullptr && std::fflush(out_) != 0) {
        failed_ = true;
    }
    return !failed_;
}

} // namespace crashspeed::cli
