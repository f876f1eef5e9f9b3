// Helpers shared by the libFuzzer targets: a reader that turns the fuzzer's
// bytes into choices and doubles, and a check that aborts with a message
// (assert() is compiled out in RelWithDebInfo).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string_view>

#include "registry.h"

#include <sanitizer/common_interface_defs.h>

// The message goes through the sanitizers' report channel, which libFuzzer
// keeps open under -close_fd_mask=2 (fuzz_csv needs that: runBatch writes to
// stderr).
#define FUZZ_CHECK(condition, what)                                                      \
    do {                                                                                 \
        if (!(condition)) {                                                              \
            ::crashspeed::fuzz::fail(__FILE__, __LINE__, #condition, what);              \
        }                                                                                \
    } while (false)

namespace crashspeed::fuzz {

[[noreturn]] inline void fail(const char* file, int line, const char* condition, const char* what) {
    char text[1024];
    std::snprintf(text, sizeof text, "FUZZ_CHECK failed at %s:%d: %s (%s)", file, line, condition, what);
    __sanitizer_report_error_summary(text);
    std::abort();
}

class Bytes {
public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    bool empty() const { return pos_ >= size_; }
    std::size_t left() const { return size_ - pos_; }

    // The next byte, 0 once the input is used up.
    std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }

    // A number in [0, n) (n > 0).
    std::size_t below(std::size_t n) { return n == 0 ? 0 : byte() % n; }

    // Eight raw bytes as a double (any bit pattern: NaN, ±inf, denormals).
    double raw() {
        std::uint64_t bits = 0;
        for (int i = 0; i < 8; ++i) {
            bits = (bits << 8) | byte();
        }
        double value = 0;
        std::memcpy(&value, &bits, sizeof value);
        return value;
    }

    // A fraction in [0, 1] from two bytes.
    double unit() {
        const unsigned hi = byte();
        const unsigned lo = byte();
        return static_cast<double>((hi << 8) | lo) / 65535.0;
    }

    // A double for a parameter whose valid range is [min, max]: mostly inside
    // the range (where the physics runs), often at or just past its ends, and
    // sometimes hostile (NaN, ±inf, denormals, huge, negative).
    double value(double min, double max, double nominal) {
        constexpr double inf = std::numeric_limits<double>::infinity();
        switch (byte() % 24) {
        case 0: return std::numeric_limits<double>::quiet_NaN();
        case 1: return inf;
        case 2: return -inf;
        case 3: return std::numeric_limits<double>::denorm_min();
        case 4: return -std::numeric_limits<double>::denorm_min();
        case 5: return std::numeric_limits<double>::max();
        case 6: return std::numeric_limits<double>::lowest();
        case 7: return 0.0;
        case 8: return -0.0;
        case 9: return min;
        case 10: return max;
        case 11: return std::nextafter(min, inf);
        case 12: return std::nextafter(max, -inf);
        case 13: return std::nextafter(min, -inf);
        case 14: return std::nextafter(max, inf);
        case 15: return nominal;
        case 16: return raw();
        case 17: return min + (max - min) * 1e-12 * unit();  // crowding the minimum
        case 18: return max - (max - min) * 1e-12 * unit();  // crowding the maximum
        case 19: return -min;
        default: return min + (max - min) * unit();
        }
    }

    // The unused rest of the input as text.
    std::string_view rest() {
        const auto* text = reinterpret_cast<const char*>(data_ + pos_);
        const std::size_t n = left();
        pos_ = size_;
        return {text, n};
    }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

// The form a byte picks: every form of the registry, in turn.
inline const FormSpec& formOf(std::uint8_t byte) {
    const auto& all = forms();
    return all[byte % all.size()];
}

// True when the bytes are well-formed UTF-8 (no overlongs, no surrogates).
inline bool validUtf8(std::string_view text) {
    std::size_t i = 0;
    while (i < text.size()) {
        const auto c = static_cast<unsigned char>(text[i]);
        std::size_t n = 0;
        unsigned min = 0;
        unsigned cp = 0;
        if (c < 0x80) {
            ++i;
            continue;
        } else if ((c & 0xE0U) == 0xC0U) {
            n = 1, min = 0x80, cp = c & 0x1FU;
        } else if ((c & 0xF0U) == 0xE0U) {
            n = 2, min = 0x800, cp = c & 0x0FU;
        } else if ((c & 0xF8U) == 0xF0U) {
            n = 3, min = 0x10000, cp = c & 0x07U;
        } else {
            return false;
        }
        if (i + n >= text.size()) {  // truncated sequence
            return false;
        }
        for (std::size_t k = 1; k <= n; ++k) {
            const auto d = static_cast<unsigned char>(text[i + k]);
            if ((d & 0xC0U) != 0x80U) {
                return false;
            }
            cp = (cp << 6) | (d & 0x3FU);
        }
        if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
            return false;
        }
        i += n + 1;
    }
    return true;
}

} // namespace crashspeed::fuzz
