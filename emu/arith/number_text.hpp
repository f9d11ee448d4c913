// Text forms of C30 numbers shared by every tool: hex words, `ee:mmmmmmmm`
// extended values, and decimal values that read back to the same bits.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "arith/formats.hpp"

namespace c30 {

enum class FloatFormat { Short, Single, Extended };

// "ee:mmmmmmmm" (lowercase hex, exponent byte then mantissa word).
std::string format_extended(Extended x);
// "0x" + 8 hex digits (4 for short words).
std::string format_word(uint32_t word, int hex_digits = 8);

// The shortest decimal that encodes back to the same value in `format`
// (at most 17 significant digits); "0" for zero.
std::string shortest_decimal(Extended x, FloatFormat format);
// Every digit of the exact value (C30 values are finite binary fractions).
std::string exact_decimal(Extended x);

// Parses "ee:mmmmmmmm" (1-2 and 1-8 hex digits); nullopt if malformed.
std::optional<Extended> parse_extended(std::string_view text);
// Parses "0x" + hex digits (or bare hex when `require_prefix` is false) that fit
// in `max_digits` hex digits; nullopt if malformed or too wide.
std::optional<uint32_t> parse_hex_word(std::string_view text, int max_digits, bool require_prefix);
// Parses a decimal floating-point number (as strtod, whole string), or inf, infinity
// or nan with an optional sign in any case; nullopt otherwise (hex floats too).
std::optional<double> parse_decimal(std::string_view text);
// Parses a decimal integer in -2^31..2^32-1 as a 32-bit word; nullopt otherwise.
std::optional<uint32_t> parse_int_word(std::string_view text);

}  // namespace c30
