#include "verify/input_limits.hpp"

#include <fstream>
#include <stdexcept>

#include "text/utf8.hpp"

namespace dpcheck::verify {

std::string read_bounded_file(const std::filesystem::path& file, std::uintmax_t limit,
                              std::string_view accepted) {
  namespace fs = std::filesystem;
  const auto refuse = [&](const std::string& problem) {
    return std::invalid_argument(excerpt(file.string()) + ": " + problem +
                                 "; accepted: " + std::string(accepted));
  };
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (fs::is_directory(status)) throw refuse("is a directory");
  if (fs::is_regular_file(status)) {
    const std::uintmax_t size = fs::file_size(file, ec);
    if (!ec && size > limit)
      throw refuse("is " + std::to_string(size) + " bytes, over the limit of " +
                   std::to_string(limit));
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw refuse("cannot be read");
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > limit)
      throw refuse("is over the limit of " + std::to_string(limit) + " bytes");
  }
  if (in.bad()) throw refuse("read error");
  return text;
}

int json_too_deep_line(std::string_view text, int max_depth) {
  int depth = 0, line = 1;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (in_string) {
      if (c == '\\')
        ++i;  // the escaped character cannot end the string
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return line;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return 0;
}

std::string excerpt(std::string_view s) {
  const bool cut = s.size() > kMaxExcerpt;
  std::string out = text::printable_text(s.substr(0, kMaxExcerpt));
  return cut ? out + "..." : out;
}

std::string clip_message(std::string_view s) {
  if (s.size() <= kMaxMessage) return std::string(s);
  return text::printable_text(s.substr(0, kMaxMessage)) + "... (" +
         std::to_string(s.size() - kMaxMessage) + " more bytes)";
}

}  // namespace dpcheck::verify
