#include "reports/report_text.hpp"

#include "reports/html_writer.hpp"
#include "reports/markdown_writer.hpp"
#include "reports/report_document.hpp"
#include "reports/summary_document.hpp"

namespace dpcheck::reports {

std::string to_markdown(const RunRecord& r) { return render_markdown(build_document(r)); }

std::string to_html(const RunRecord& r) { return render_html(build_document(r)); }

std::string to_summary_markdown(const RunRecord& r) {
  for (double scale = 1.0;; scale /= 2) {
    std::string md = render_markdown(build_summary_document(r, scale));
    // At scale 1/64 every cap is at its floor; what remains is a few rows of short cells.
    if (md.size() <= kSummaryMaxBytes || scale < 1.0 / 64) return md;
  }
}

}  // namespace dpcheck::reports
