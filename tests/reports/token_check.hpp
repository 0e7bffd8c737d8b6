#pragma once
// Whether a table of report.html breaks a word or a number across lines, as laid out by
// headless Chromium at a given window width: every whitespace-separated token of every th and
// td is measured with a DOM Range, and a token whose boxes sit on more than one line is broken.
// Exempt: what is neither word nor number (class "free": the hex floats of a case, up to a
// hundred characters, to copy into `dpcheck replay`; text with markup characters). Where the
// HTML offers a break on purpose, the pieces are tokens of their own here: a long number's
// digit groups (five digits, a thin space between) and a path's or dotted key's segments
// (a <wbr> after each slash or dot); see html_writer.cpp.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace dpcheck::reports::testing {

inline const char* kTokenScript = R"js(
(function () {
  const broken = [];
  let tokens = 0;
  document.querySelectorAll('td, th').forEach((cell) => {
    const walker = document.createTreeWalker(cell, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      if (n.parentElement.closest('.free')) continue;
      const re = /\S+/g;
      for (let m = re.exec(n.textContent); m !== null; m = re.exec(n.textContent)) {
        ++tokens;
        const r = document.createRange();
        r.setStart(n, m.index);
        r.setEnd(n, m.index + m[0].length);
        const lines = new Set();
        for (const b of r.getClientRects()) if (b.width > 0) lines.add(Math.round(b.top));
        if (lines.size > 1) {
          const s = cell.closest('section');
          broken.push((s ? s.id : 'page') + ': "' + m[0].slice(0, 80) + '"');
        }
      }
    }
  });
  const pre = document.createElement('pre');
  pre.id = 'tokens';
  pre.textContent = 'TOKENS ' + tokens + '\n' + broken.map((b) => 'BROKEN ' + b).join('\n') + '\nEND';
  document.body.appendChild(pre);
})();
)js";

struct TokenCheck {
  int rc = -1;
  long tokens = 0;                  // tokens measured (0: the script did not run)
  std::vector<std::string> broken;  // "BROKEN <section>: "<token>""
};

/// Lays out html (report.html's text) at width px in headless Chromium, in dir, and returns
/// the tokens it breaks. The page's CSP, which would block the measuring script, is dropped.
inline TokenCheck check_tokens(std::string html, int width, const std::filesystem::path& dir) {
  const auto csp = html.find("<meta http-equiv=\"Content-Security-Policy\"");
  if (csp != std::string::npos) html.erase(csp, html.find('>', csp) + 1 - csp);
  html.replace(html.rfind("</body>"), 7,
               std::string("<script>") + kTokenScript + "</script></body>");
  const std::string tag = "tokens-" + std::to_string(width);
  const auto page = dir / (tag + ".html"), out = dir / (tag + ".out");
  std::ofstream(page, std::ios::binary) << html;
  const std::string cmd =
      "timeout 120 chromium --headless --no-sandbox --disable-gpu "
      "--no-first-run --disable-background-networking "
      "--disable-component-update --disable-sync --user-data-dir='" +
      (dir / ("profile-" + tag)).string() + "' --window-size=" + std::to_string(width) +
      ",1000 --dump-dom 'file://" + page.string() + "' >'" + out.string() + "' 2>/dev/null";
  TokenCheck t;
  t.rc = std::system(cmd.c_str());
  std::ifstream f(out);
  std::stringstream dom;
  dom << f.rdbuf();
  const std::string text = dom.str();
  const auto start = text.find("<pre id=\"tokens\">TOKENS ");
  if (start == std::string::npos) return t;
  std::istringstream in(text.substr(start + 17, text.find("END", start) - start - 17));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("TOKENS ", 0) == 0) t.tokens = std::stol(line.substr(7));
    if (line.rfind("BROKEN ", 0) == 0) t.broken.push_back(line);
  }
  return t;
}

}  // namespace dpcheck::reports::testing
