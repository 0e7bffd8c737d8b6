#pragma once
// report.pdf for the change-request package: report.html printed by headless Chromium
// (Debian's `chromium`). The page header and footer (change request, page numbers) come
// from the report's own print stylesheet, so a browser's "Print" gives the same pages.
#include <filesystem>
#include <optional>
#include <string>

namespace dpcheck::cli {

/// The chromium executable on PATH, or nothing.
std::optional<std::filesystem::path> find_chromium();

/// Prints html to pdf with chromium (at most 300 s); returns the page count. Throws
/// std::runtime_error with chromium's last log line when it fails.
int print_pdf(const std::filesystem::path& chromium, const std::filesystem::path& html,
              const std::filesystem::path& pdf);

/// Pages in a PDF: its "/Type /Page" objects (not "/Pages", the tree's inner nodes).
int pdf_page_count(const std::string& pdf);

}  // namespace dpcheck::cli
