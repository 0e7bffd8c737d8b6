#pragma once
// UTF-8 read once for the whole project: the configuration, baseline and shard readers, the
// CLI's error excerpts and every report writer's escaping decode through utf8_decode.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace dpcheck::text {

/// Length (1 to 4) of the well-formed UTF-8 sequence at s[i], with its code point in cp; 0
/// when it is not one (a stray or missing continuation byte, an overlong form, a surrogate,
/// a value above U+10FFFF).
std::size_t utf8_decode(std::string_view s, std::size_t i, std::uint32_t& cp);

/// The offset of the first byte that does not start or continue a well-formed UTF-8
/// sequence (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF), or npos.
std::size_t first_invalid_utf8(std::string_view s);

/// s for a one-line error message: control characters and bytes that are not UTF-8 as
/// \xNN escapes, so a NUL or a newline from a file cannot cut or forge the line.
std::string printable_text(std::string_view s);

}  // namespace dpcheck::text
