#pragma once
// Limits on every file verify and merge read whole (README, "Limits"): a size checked
// before the file is read, a nesting depth checked before a JSON text is parsed (nlohmann's
// serializer and the reader's recursion go as deep as the text does), and error messages
// that quote a short excerpt, never the input.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace dpcheck::verify {

inline constexpr std::uintmax_t kMiB = std::uintmax_t{1} << 20;
inline constexpr std::uintmax_t kMaxConfigBytes = 1 * kMiB;
inline constexpr std::uintmax_t kMaxBaselineBytes = 64 * kMiB;
inline constexpr std::uintmax_t kMaxShardBytes = 256 * kMiB;
/// Arrays and objects nested deeper than this are refused (a results.json nests 7 deep).
inline constexpr int kMaxJsonDepth = 64;
/// The longest quote of input in a message, and the longest message verify passes on.
inline constexpr std::size_t kMaxExcerpt = 80;
inline constexpr std::size_t kMaxMessage = 400;

/// The whole file, when it is at most limit bytes. Otherwise throws std::invalid_argument
/// "<file>: <problem>; accepted: <accepted>": it cannot be opened, is a directory, or is
/// larger than limit (a regular file's size is known before reading; anything else is read
/// to limit + 1 bytes at most).
std::string read_bounded_file(const std::filesystem::path& file, std::uintmax_t limit,
                              std::string_view accepted);

/// The line of the first '[' or '{' that opens a level deeper than max_depth (counted
/// outside JSON strings), or 0 when there is none.
int json_too_deep_line(std::string_view text, int max_depth = kMaxJsonDepth);

/// s for quoting in a message: control characters and invalid UTF-8 as \xNN, at most
/// kMaxExcerpt bytes of s, then "..." when cut.
std::string excerpt(std::string_view s);

/// A message from a library (nlohmann's quotes the token it stopped on, whatever its size)
/// cut to kMaxMessage bytes, saying how much was left out.
std::string clip_message(std::string_view s);

}  // namespace dpcheck::verify
