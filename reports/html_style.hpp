#pragma once
// The report's stylesheet, inlined in report.html (the file must stand alone).
namespace dpcheck::reports {

inline constexpr const char* kReportCss = R"css(
:root { color-scheme: light; }
body { font-family: "DejaVu Sans", "Segoe UI", Roboto, Helvetica, Arial, sans-serif;
  color: #1b1f24; background: #ffffff; line-height: 1.45; margin: 0 auto; max-width: 1180px;
  padding: 1.2rem 1.6rem 3rem; }
h1 { font-size: 1.6rem; margin: 0.4rem 0 0.2rem; }
h2 { font-size: 1.3rem; border-bottom: 2px solid #d0d7de; padding-bottom: 0.2rem;
  margin-top: 2.2rem; }
h3 { font-size: 1.05rem; margin: 1.4rem 0 0.4rem; }
.subtitle { color: #57606a; margin-top: 0; }
nav ol { columns: 2; margin: 0.4rem 0; }
/* The first screen (issue 22): the decision, its evidence and caveats, in one box. */
.lead { border: 1px solid #d0d7de; border-left: 5px solid #57606a; border-radius: 4px;
  padding: 0.1rem 1rem 0.2rem; margin: 0.6rem 0 1rem; }
.lead ul { padding-left: 1.2rem; margin: 0.3rem 0; }
.lead li { margin: 0.15rem 0; }
a { color: #0969da; }
.table-wrap { overflow-x: auto; }
table { border-collapse: collapse; width: 100%; font-size: 0.84rem; margin: 0.5rem 0 1rem; }
/* Column widths from the document, as the browser's starting point: a long cell wraps inside
   its column instead of pushing the last columns off a 1200-px window or an A4 page, but a
   column is never narrower than its longest word (fixed layout broke "Requirement"). */
table.fixed { table-layout: auto; }
td code { overflow-wrap: normal; }
td code.free, .free { overflow-wrap: anywhere; }
/* No word or number in a table breaks: cells wrap at spaces only, and a token a browser could
   break after a hyphen, slash or plus is kept whole (class tok). Only what is neither word
   nor number (a case's hex floats, text with markup characters: class free) may break
   anywhere. */
th, td { border: 1px solid #d0d7de; padding: 0.28rem 0.45rem; text-align: left;
  vertical-align: top; overflow-wrap: normal; }
.tok { white-space: nowrap; overflow-wrap: normal; }
th { background: #f3f5f7; }
tbody tr:nth-child(even) { background: #fafbfc; }
.pass { background: #dafbe1; color: #116329; font-weight: bold; }
.fail { background: #ffebe9; color: #a40e26; font-weight: bold; }
.finding { background: #fff8c5; color: #7d4e00; font-weight: bold; }
.muted { color: #6e7781; }
strong.pass, strong.fail, strong.finding { padding: 0 0.3rem; border-radius: 3px; }
code, pre, td.code { font-family: "DejaVu Sans Mono", Consolas, monospace; font-size: 0.8rem; }
/* In a table, code follows the table's type: a table set smaller shrinks it too. */
td.code { font-size: inherit; }
td code { font-size: 0.9em; }
/* A long case or exact decimal wraps rather than widening the page. */
code { overflow-wrap: anywhere; }
pre { background: #f6f8fa; border: 1px solid #d0d7de; padding: 0.5rem 0.7rem;
  white-space: pre-wrap; overflow-wrap: anywhere; }
figure { margin: 1.2rem 0; }
figure svg { display: block; max-width: 100%; height: auto; border: 1px solid #eaeef2; }
figcaption { font-size: 0.9rem; margin-top: 0.4rem; max-width: 720px; }
/* Up to 1100 px: a table of seven columns or more in smaller type, so that its words, kept
   whole, still fit the window. */
@media screen and (max-width: 1100px) {
  table.wide { font-size: 0.7rem; }
}
/* An A4-wide window (794 px) or narrower: tighter cells, so that a verdict ("FINDING")
   keeps to its column. */
@media screen and (max-width: 900px) {
  body { padding: 0.8rem; }
  table { font-size: 0.76rem; }
  table.wide { font-size: 0.6rem; }  /* about the printed page's 7 pt */
  table.wide th, table.wide td { padding: 0.15rem 0.18rem; }
  th, td { padding: 0.2rem 0.25rem; }
}
@page { size: A4; margin: 12mm 11mm; }
@media print {
  body { max-width: none; padding: 0; font-size: 9.5pt; line-height: 1.3; }
  h2 { margin-top: 1.2rem; }
  nav { display: none; }
  /* The appendix, which a reader looks things up in, starts on a page of its own; the other
     sections follow on, so a short one does not leave most of a page blank. */
  #appendix-property-runs { break-before: page; }
  .table-wrap { overflow: visible; }
  /* Paper cannot scroll, and the type is smaller. Words and numbers never break, as on the
     screen; long code (hex-float cases) may break anywhere, so no table is wider than the
     page. */
  table { font-size: 6.6pt; line-height: 1.2; margin: 0.3rem 0 0.6rem; }
  table.wide { font-size: 6.3pt; }
  th, td { padding: 1px 3px; }
  th, td, td.pass, td.fail, td.finding, td.muted { overflow-wrap: normal; white-space: normal; }
  td code { overflow-wrap: normal; }
  td code.free, .free { overflow-wrap: anywhere; }
  .tok { white-space: nowrap; overflow-wrap: normal; }
  table code, td.code { font-size: 6.5pt; }
  thead { display: table-header-group; }
  /* A tall row may continue on the next page (under the repeated header): kept whole, the
     traceability matrix's rows left a fifth of each page blank. */
  figure, pre { break-inside: avoid; }
  h2, h3 { break-after: avoid; }
  .pass, .fail, .finding, th { -webkit-print-color-adjust: exact; print-color-adjust: exact; }
}
)css";

}  // namespace dpcheck::reports
