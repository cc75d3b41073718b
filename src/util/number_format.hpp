#pragma once
/// @file number_format.hpp
/// The one way myofem writes a number as text: CSV cells, JSON, logs and
/// error messages. The text is printf's (%.Ng, %.Nf) in the "C" locale
/// whatever the process's locale, made by std::to_chars, so outputs are the
/// same bytes on every machine and every run.
///
/// It lives in util, not io, because the model's error messages need it too
/// (src/model may not include src/io; io writes the model's results).

#include <cstdint>
#include <string>

namespace myofem {

/// Significant digits of a CSV or JSON number: enough for what the model
/// computes, few enough that runs on one machine agree byte for byte.
inline constexpr int output_digits = 12;

/// Significant digits that read back as the very same double.
inline constexpr int round_trip_digits = 17;

/// `value` as printf's %.<significant>g: "0.1", "1e-08", "-nan", "inf".
/// @param[in] significant digits, 1..40
std::string format_number(double value, int significant = output_digits);

/// `value` as printf's %.<decimals>f: "3.1416".
/// @param[in] decimals digits after the point, 0..40
std::string format_fixed(double value, int decimals);

/// `value` as lowercase hexadecimal, zero-padded to `digits` (a fingerprint).
std::string format_hex(std::uint64_t value, int digits = 16);

/// `text` right-aligned in a field of `width` characters (printf's %<width>s);
/// text already as wide or wider is returned whole.
std::string align_right(std::string text, std::size_t width);

/// `text` left-aligned in a field of `width` characters (printf's %-<width>s).
std::string align_left(std::string text, std::size_t width);

}  // namespace myofem
