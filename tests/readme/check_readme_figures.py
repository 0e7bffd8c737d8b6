#!/usr/bin/env python3
"""Re-derives the figures README.md quotes from a run from the output of the command the
README names for them, to the digits the README prints.

    check_readme_figures.py --dpcheck EXE --readme README.md --work DIR
        runs `dpcheck verify -q`, the default configuration the README's figures come from
        (about a minute on 2 cores), and checks against its results.json: the memo table,
        the AP-101 lambda table, "In double approx_dp accepts up to", the lambda-per-attitude
        figures, the findings F-1 ... F-7 (each figure against the run's own finding), the
        variant x plan table and the TOL12 design; and that the debris Monte Carlo paragraph
        names its command and the configuration's rate bins. (The findings and the plan
        table depend on --cases: F-5's angle error and the properties' counterexamples.)
    ... --evidence
        also runs the Monte Carlo paragraph's own command (10^6 trials, about 15 s of CPU
        more) and checks every figure of that paragraph. Label `readme-evidence`.

A figure matches when the program's value, rounded (half even) at the README's last digit,
equals the README's text. Exit 0 when every figure matches, 1 with one line per mismatch.
"""
import argparse
import json
import re
import shlex
import subprocess
import sys
from decimal import ROUND_CEILING, ROUND_HALF_EVEN, Decimal

VARIANTS = ("approx_dp", "exact_dp", "unitized_endpoints", "cross_product")
NUMBER = r"[+\-\u2212]?\d+(?:\.\d+)?(?:e[+\-]?\d+)?"


def dec(text):
    return Decimal(text.replace("\u2212", "-"))


def matches(text, value):
    """text (as the README prints it) is value rounded at text's last digit."""
    want = dec(text)
    got = value if isinstance(value, Decimal) else Decimal(repr(float(value)))
    return got.quantize(Decimal(1).scaleb(want.as_tuple().exponent), ROUND_HALF_EVEN) == want


class Checker:
    def __init__(self):
        self.problems = []
        self.checked = 0

    def figure(self, where, text, value):
        self.checked += 1
        if not matches(text, value):
            self.problems.append(f"{where}: the README says {text}, the run gives {value}")

    def bound(self, where, text, value):
        """"within text": value <= text, and text is value rounded up at its last digit."""
        self.checked += 1
        want = dec(text)
        got = Decimal(repr(float(value)))
        if got.quantize(Decimal(1).scaleb(want.as_tuple().exponent), ROUND_CEILING) != want:
            self.problems.append(f"{where}: the README says within {text}, the run gives {value}")

    def fail(self, message):
        self.problems.append(message)


def section(readme, heading):
    """The text from a heading line to the next heading of any level."""
    start = readme.find("\n" + heading + "\n")
    if start < 0:
        return None
    end = readme.find("\n#", start + len(heading) + 2)
    return readme[start:end if end >= 0 else len(readme)]


def table_rows(text, first_header):
    """Rows (lists of cells) of the Markdown table whose header's first cell is first_header."""
    lines = text.split("\n")
    for i, line in enumerate(lines):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("|") and cells[0] == first_header:
            rows = [cells]
            for row in lines[i + 2:]:
                if not row.startswith("|"):
                    break
                rows.append([c.strip() for c in row.strip().strip("|").split("|")])
            return rows
    return None


def paragraph_with(text, phrase):
    """The paragraph (or list item, continuation lines included) holding phrase (matched
    across line breaks), as one line."""
    found = re.search(r"\s+".join(map(re.escape, phrase.split())), text)
    if not found:
        return None
    i = found.start()
    start = max(text.rfind("\n- ", 0, i), text.rfind("\n\n", 0, i))
    ends = [e for e in (text.find("\n- ", i), text.find("\n\n", i)) if e >= 0]
    return " ".join(text[start:min(ends) if ends else len(text)].split())


def run_verify(exe, args, out):
    cmd = [exe, "verify", *args, "-q", "--out", out]
    r = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if r.returncode not in (0, 1):
        sys.exit(f"{' '.join(cmd)}: exit {r.returncode}: {r.stderr.strip()}")
    with open(f"{out}/results.json", encoding="utf-8") as f:
        return json.load(f)


def check_memo_table(c, readme, rec):
    text = section(readme, "## What the memo says, and what dpcheck measures")
    rows = table_rows(text or "", "memo")
    if not rows:
        return c.fail("README: the memo table (first header cell 'memo') not found")
    memo = rec["memo_values"]
    # row (first cell starts with) -> the record's keys for its numbers, in the order quoted
    keys = {"eq. (1)": ["memo.eps_direction_max_rad", "memo.eps_direction_max_arcsec"],
            "eq. (3)": ["memo.eps_los_max_rad", "memo.eps_los_max_arcsec"],
            "eq. (4)": ["memo.tol12"],
            "eq. (5)": ["memo.lambda_approx_deg_s"],
            '"59% greater"': ["memo.degradation"]}
    for row in rows[1:]:
        key = next((k for k in keys if row[0].startswith(k)), None)
        if key is None:
            c.fail(f"README memo table: row '{row[0]}' has no known source")
            continue
        numbers = re.findall(r"(?<![\w.])" + NUMBER, row[2])
        if len(numbers) != len(keys[key]):
            c.fail(f"README memo table, row {key}: {len(numbers)} numbers, expected "
                   f"{len(keys[key])}")
            continue
        for n, k in zip(numbers, keys[key]):
            value = Decimal(memo[k]["decimal"])
            if k == "memo.degradation":
                value *= 100  # quoted in %
            c.figure(f"memo table, {key} ({k})", n, value)


def lambda_sources(rec):
    """(variant, column) -> (lambda, excess) from the record."""
    ideal = rec["memo_values"]["memo.lambda_ideal_deg_s"]["value"]
    out = {}
    for a in rec["accuracy"]:
        if a["scalar"] == "double":
            out[(a["variant"], "double")] = (a["lambda_deg_s"], a["lambda_deg_s"] / ideal - 1)
    column = {("hfp32", "guard-digit"): "hfp32, guard digit", ("hfp32", "wide"): "hfp32, wide add",
              ("hfp64", "guard-digit"): "hfp64"}
    for l in rec["flight_arithmetic"]["lambdas"]:
        col = column.get((l["scalar"], l["add_policy"]))
        if col:
            out[(l["variant"], col)] = (l["lambda_deg_s"], l["excess"])
    return out


def check_cell(c, where, cell, source):
    m = re.fullmatch(r"(" + NUMBER + r")(?: \((" + NUMBER + r") %\))?", cell)
    if not m:
        return c.fail(f"{where}: cell '{cell}' is not 'LAMBDA' or 'LAMBDA (EXCESS %)'")
    lam, excess = source
    c.figure(where, m.group(1), lam)
    if m.group(2):
        c.figure(where + " (excess %)", m.group(2), Decimal(repr(excess)) * 100)


def check_flight_table(c, readme, rec):
    text = section(readme, "### In the flight computer's arithmetic")
    rows = table_rows(text or "", "variant")
    if not rows:
        return c.fail("README: the AP-101 lambda table (first header cell 'variant') not found")
    src = lambda_sources(rec)
    for row in rows[1:]:
        for col, cell in zip(rows[0][1:], row[1:]):
            if (row[0], col) not in src:
                c.fail(f"README AP-101 table: no source for {row[0]}, column '{col}'")
                continue
            check_cell(c, f"AP-101 table, {row[0]}, {col}", cell, src[(row[0], col)])
    para = paragraph_with(readme, "In double approx_dp accepts up to")
    m = para and re.search(r"accepts up to (" + NUMBER + ") deg/s", para)
    if not m:
        return c.fail("README: 'In double approx_dp accepts up to N deg/s' not found")
    c.figure("'In double approx_dp accepts up to'", m.group(1), src[("approx_dp", "double")][0])


def check_attitude(c, readme, rec):
    para = paragraph_with(readme, "Measured from approx_dp's decisions through the chain")
    if not para:
        return c.fail("README: 'Measured from approx_dp's decisions through the chain' not found")
    lam = {(l["variant"], l["tracker"]): l for l in rec["system"]["lambdas"]}
    y = lam[("approx_dp", "-Y")]
    m = re.search(r"\((\d+)-point grid, within (" + NUMBER + r") of the derivation\)", para)
    if not m:
        return c.fail("README lambda per attitude: '(N-point grid, within E of the derivation)'")
    steps = json.loads(rec["provenance"]["config_canonical"])["system"]["outer_roll_steps"]
    if int(m.group(1)) != steps:
        c.fail(f"README lambda per attitude: {m.group(1)}-point grid, the run has {steps}")
    worst = max(l["max_rel_dev"] for l in rec["system"]["lambdas"] if l["variant"] == "approx_dp")
    c.bound("lambda per attitude, deviation from the derivation", m.group(2), worst)
    m = re.search(r"λ = (" + NUMBER + r") deg/s at outer roll 0° and (" + NUMBER +
                  r") deg/s at 90°", para)
    if not m:
        return c.fail("README lambda per attitude: 'λ = A deg/s at outer roll 0° and B deg/s at 90°'")
    c.figure("lambda per attitude, -Y at 0°", m.group(1), y["at0_deg_s"])
    c.figure("lambda per attitude, -Y at 90°", m.group(2), y["at90_deg_s"])
    m = re.search(r"mean over outer roll is (" + NUMBER + r") deg/s \((" + NUMBER + r") %\)", para)
    if not m:
        return c.fail("README lambda per attitude: 'mean over outer roll is M deg/s (E %)'")
    ideal = rec["memo_values"]["memo.lambda_ideal_deg_s"]["value"]
    c.figure("lambda per attitude, mean", m.group(1), y["mean_deg_s"])
    c.figure("lambda per attitude, mean excess %", m.group(2),
             Decimal(repr(y["mean_deg_s"] / ideal - 1)) * 100)


# The findings F-n: every figure the README's F-n bullet quotes is one the run's own F-n
# (results.json "findings") prints, to at least the README's digits. Numbers that are not
# run figures (equation and section numbers, the ids of requirements, assumptions and
# arithmetics, formula constants) are removed first; hex words and powers of two must appear
# as they are.
NOT_A_FIGURE = [r"\bF-\d+", r"\bM-\d+", r"\beq\. \(\d+\)", r"\bfix \d\b",
                r"\bsec(?:tion|\.) \d+(?:\.\d+)*", r"\b[A-Z]+-[A-Z0-9-]*[A-Z0-9]\b",
                r"\b[UVPW]\d\b", r"\b(?:hfp|mp|VV|VX)\d+[A-Z0-9]*", r"\d+(?=·)", r"(?<=[√/])\d+",
                r"\bx-y\b", r"\bfour-gimbal\b", r"\b10\^\d+", r"[+\-]?0x[0-9a-f.]+p[+\-]?\d+"]
WORD = r"X'[0-9A-F]+'|\b2\^[+\-]?\d+"


def finding_tokens(text):
    """(words, numbers) of a finding's text: hex words and powers of two as strings, the
    other figures as number strings."""
    text = text.replace("\u2212", "-")
    words = re.findall(WORD, text)
    text = re.sub(WORD, " ", text)
    for pattern in NOT_A_FIGURE:
        text = re.sub(pattern, " ", text)
    return words, re.findall(r"(?<![\w.])" + NUMBER, text)


def printed_as(readme_number, program_number):
    """The program's number, printed with at least the README's digits, rounds to it. Signs
    are compared by the prose ("stricter", "below"), not here."""
    want, got = abs(dec(readme_number)), abs(dec(program_number))
    exponent = want.as_tuple().exponent
    return got.as_tuple().exponent <= exponent and \
        got.quantize(Decimal(1).scaleb(exponent), ROUND_HALF_EVEN) == want


def readme_findings(readme):
    """{"F-1": text, ...} from the README's list of findings."""
    start = readme.find("dpcheck also found what the memo got wrong")
    end = readme.find("\n### ", start)
    if start < 0:
        return {}
    return {m.group(1): " ".join(m.group(2).split()) for m in
            re.finditer(r"\n- \*\*(F-\d+)\.\*\*(.*?)(?=\n- \*\*F-|\Z)",
                        readme[start:end if end >= 0 else len(readme)], re.S)}


def check_findings(c, readme, rec):
    quoted = readme_findings(readme)
    if not quoted:
        return c.fail("README: the list of findings (- **F-1.** ...) not found")
    program = {f["id"]: f["text"] for f in rec["findings"]}
    for fid, text in quoted.items():
        if fid not in program:
            c.fail(f"README {fid}: the run reports no {fid}")
            continue
        words, numbers = finding_tokens(text)
        p_words, p_numbers = finding_tokens(program[fid])
        for w in words:
            c.checked += 1
            if w not in p_words:
                c.fail(f"README {fid}: '{w}' is not in the run's {fid}")
        for n in numbers:
            c.checked += 1
            if not any(printed_as(n, p) for p in p_numbers):
                c.fail(f"README {fid}: {n} is not a figure of the run's {fid} "
                       f"(it gives {', '.join(p_numbers)})")
    for fid in program:
        if fid.startswith("F-") and fid not in quoted:
            c.fail(f"README: the run reports {fid}, the README's list of findings does not")


def check_plan_table(c, readme, rec):
    """The variant x plan table of "Arithmetic plans": every cell against plans.verdicts."""
    text = section(readme, "## Arithmetic plans: the gate judges a change in the arithmetic it "
                           "will fly in")
    rows = table_rows(text or "", "variant")
    if not rows:
        return c.fail("README: the variant x plan table (first header cell 'variant') not found")
    verdicts = {(v["variant"], v["plan"]): v for v in rec["plans"]["verdicts"]}
    cell_re = re.compile(r"(PASS|FAIL ([A-Z0-9, -]+)): (" + NUMBER + r") %, (" + NUMBER +
                         r") ×, far (\d+) / (\d+)")
    seen = set()
    for row in rows[1:]:
        for plan, cell in zip(rows[0][1:], row[1:]):
            v = verdicts.get((row[0], plan))
            if v is None:
                c.fail(f"README plan table: the run has no {row[0]} in {plan}")
                continue
            seen.add((row[0], plan))
            m = cell_re.fullmatch(cell.replace("\u2212", "-"))
            if not m:
                c.fail(f"README plan table, {row[0]} in {plan}: cell '{cell}' is not "
                       f"'PASS|FAIL IDS: L %, R ×, far A / B'")
                continue
            c.checked += 1
            failing = [] if m.group(1) == "PASS" else [x.strip() for x in m.group(2).split(",")]
            if (m.group(1) == "PASS") != v["passed"] or failing != v["failing"]:
                c.fail(f"README plan table, {row[0]} in {plan}: '{m.group(1)}', the run gives "
                       f"{'PASS' if v['passed'] else 'FAIL ' + ', '.join(v['failing'])}")
            where = f"plan table, {row[0]} in {plan}"
            c.figure(where + ", lambda excess %", m.group(3), Decimal(repr(v["lambda_excess"])) * 100)
            c.figure(where + ", ratio", m.group(4), v["ratio"])
            c.figure(where + ", far accepted", m.group(5), v["far_excess_trials"])
            c.figure(where + ", far rejected", m.group(6), v["far_missed_trials"])
    for key, v in verdicts.items():
        if v["production"] and key not in seen:
            c.fail(f"README plan table: no cell for {key[0]} in {key[1]}")
    para = paragraph_with(text or "", "What TOL12 would make it work")
    m = para and re.search(r"exact_dp in SCALAR:\s*`(X'[0-9A-F]+')`, (\w+) steps? below "
                           r"STS-1's, λ (" + NUMBER + r") %", para)
    if not m:
        return c.fail("README: 'exact_dp in SCALAR: `X'...'`, N steps below STS-1's, λ E %' "
                      "not found")
    v = verdicts[("exact_dp", "SCALAR")]
    c.checked += 1
    if m.group(1) != v["tol12_word"]:
        c.fail(f"README TOL12 design: {m.group(1)}, the run gives {v['tol12_word']}")
    words = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5}
    c.figure("TOL12 design, steps below STS-1's", str(words.get(m.group(2), -1)),
             -v["tol12_steps"])
    c.figure("TOL12 design, lambda excess %", m.group(3), Decimal(repr(v["tol12_excess"])) * 100)


def check_reading_list(c, readme, report_md):
    """"Reading the report" names every section of report.md, in the report's order."""
    start = readme.find("**Reading the report:**")
    end = readme.find("\n\n", readme.find("\n1. *", start))
    listed = re.findall(r"^\s*([1-9]\d*)\. \*([^*]+)\*", readme[start:end], re.M)
    sections = [line[3:].strip().replace("\\", "") for line in report_md.split("\n")
                if line.startswith("## ")]
    c.checked += 1
    titles = [t for _, t in listed]
    if start < 0 or titles != sections:
        c.fail(f"README 'Reading the report' lists {titles}; report.md's sections are {sections}")


MC_PHRASE = "the 50 % rates are"


def mc_paragraph(c, readme):
    para = paragraph_with(readme, MC_PHRASE)
    if not para:
        c.fail(f"README: the debris Monte Carlo paragraph ('{MC_PHRASE}') not found")
        return None, None
    m = re.search(r"`dpcheck verify ([^`]*)`", para)
    if not m:
        c.fail("README Monte Carlo paragraph: no `dpcheck verify ...` command")
        return para, None
    return para, shlex.split(m.group(1))


def check_mc_config(c, para, args, rec):
    """The paragraph's trials and bins are those of its command with the run's configuration."""
    m = re.search(r"(\d+) rate bins", para)
    bins = rec["system"]["rate_bins"]
    if not m or int(m.group(1)) != bins:
        c.fail(f"README Monte Carlo paragraph: '{m.group(0) if m else 'N rate bins'}', the "
               f"configuration of its command has {bins}")
    if "--mc-trials" not in args or re.search(r"With 10\^(\d+) trials", para) is None or \
            10 ** int(re.search(r"With 10\^(\d+) trials", para).group(1)) != \
            int(args[args.index("--mc-trials") + 1]):
        c.fail("README Monte Carlo paragraph: 'With 10^N trials' and its command's --mc-trials "
               "differ")


def check_mc_figures(c, para, rec):
    acc = {(a["variant"], a["arithmetic"]): a for a in rec["system"]["acceptance"]}
    ideal = acc[("ideal", "oracle")]
    if rec["system"]["trials"] != 10 ** 6:
        c.fail(f"Monte Carlo evidence run: {rec['system']['trials']} trials, not 10^6")
    m = re.search(r"rates are: ideal (" + NUMBER + ") deg/s", para)
    if not m:
        return c.fail("README Monte Carlo paragraph: 'rates are: ideal R deg/s'")
    c.figure("Monte Carlo, ideal 50 % rate", m.group(1), ideal["rate50_deg_s"])
    double_part, _, hfp_part = para.partition("In hfp32")
    pattern = r"(approx_dp|exact_dp|unitized_endpoints|cross_product|the three fixes) (" + \
        NUMBER + r") \((" + NUMBER + r") ×"
    seen = set()
    for arith, part in (("double", double_part), ("hfp32", hfp_part)):
        for name, rate, ratio in re.findall(pattern, part):
            names = ("exact_dp", "unitized_endpoints", "cross_product") \
                if name == "the three fixes" else (name,)
            for v in names:
                seen.add((v, arith))
                c.figure(f"Monte Carlo, {v} in {arith}, 50 % rate", rate, acc[(v, arith)]["rate50_deg_s"])
                c.figure(f"Monte Carlo, {v} in {arith}, ratio", ratio, acc[(v, arith)]["ratio_to_ideal"])
        for names in re.findall(r"(\w+) and (\w+) with identical decisions", part):
            for v in names:
                a = acc[(v, arith)]
                c.checked += 1
                if a["excess_trials"] != 0 or a["missed_trials"] != 0:
                    c.fail(f"Monte Carlo: {v} in {arith} does not decide as the ideal test")
        for v, n in re.findall(r"(\w+) (\d+) trials? stricter", part):
            a = acc[(v, arith)]
            c.checked += 1
            if a["excess_trials"] != 0 or a["missed_trials"] != int(n):
                c.fail(f"Monte Carlo: {v} in {arith} rejects {a['missed_trials']} trials the "
                       f"ideal test accepts and accepts {a['excess_trials']} it rejects; the "
                       f"README says {n} stricter")
    for v in VARIANTS:
        for arith in ("double", "hfp32"):
            if (v, arith) not in seen:
                c.fail(f"README Monte Carlo paragraph: no 50 % rate for {v} in {arith}")
    m = re.search(r"accepts (" + NUMBER + r") % of the debris \[(" + NUMBER + "), (" + NUMBER +
                  r")\] against the ideal (" + NUMBER + r") % \[(" + NUMBER + "), (" + NUMBER +
                  r")\], and (" + NUMBER + r") % of all debris that the ideal test rejects", para)
    if not m:
        return c.fail("README Monte Carlo paragraph: approx_dp's debris fractions not found")
    a = acc[("approx_dp", "double")]
    for i, (rec_, key) in enumerate([(a, "debris_fraction"), (a, "debris_lo"), (a, "debris_hi"),
                                     (ideal, "debris_fraction"), (ideal, "debris_lo"),
                                     (ideal, "debris_hi"), (a, "excess_fraction")]):
        c.figure(f"Monte Carlo, {rec_['variant']} {key} %", m.group(i + 1),
                 Decimal(repr(rec_[key])) * 100)
    m = re.search(r"rejects\* star passes from (" + NUMBER + ") deg/s", para)
    if m:
        c.figure("Monte Carlo, exact_dp in hfp32 rejects from", m.group(1),
                 acc[("exact_dp", "hfp32")]["rate50_deg_s"])


def check_evidence_f7(c, readme, rec):
    """F-7's "at 10^6 trials ... unitized_endpoints does too": the evidence run's F-7 names it."""
    text = readme_findings(readme).get("F-7", "")
    m = re.search(r"at 10\^6 trials[^.]*?(\w+) does too", text)
    f7 = next((f["text"] for f in rec["findings"] if f["id"] == "F-7"), "")
    c.checked += 1
    if not m or m.group(1) + " in SCALAR" not in f7:
        c.fail(f"README F-7: at 10^6 trials the run's F-7 does not name "
               f"{m.group(1) if m else 'the variant the README names'}")


def self_test():
    """The comparison can fail: one unit in the last printed digit is a mismatch."""
    assert matches("0.0542467", 0.05424668861389037)
    assert not matches("0.0542468", 0.05424668861389037)
    assert not matches("0.054247", 0.05424668861389037 + 1e-6)
    assert matches("\u22123.45", Decimal("-3.4536"))
    assert not matches("3.45", Decimal("-3.4536"))
    assert matches("2.66666026668e-9", Decimal("2.66666026668495232e-09"))
    assert not matches("2.66666026669e-9", Decimal("2.66666026668495232e-09"))
    # a finding's figure: the program must print at least the README's digits
    assert printed_as("1.60", "+1.60") and printed_as("0.206", "0.2063")
    assert not printed_as("1.60", "+1.6") and not printed_as("0.207", "0.2063")
    assert finding_tokens("eq. (1) F-6 X'41100002' 2^-20 is 375 times, V3 = 0") == \
        (["X'41100002'", "2^-20"], ["375", "0"])


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--dpcheck", required=True)
    p.add_argument("--readme", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--evidence", action="store_true")
    a = p.parse_args()
    self_test()
    with open(a.readme, encoding="utf-8") as f:
        readme = f.read()
    c = Checker()
    rec = run_verify(a.dpcheck, [], f"{a.work}/default")
    check_memo_table(c, readme, rec)
    check_flight_table(c, readme, rec)
    check_attitude(c, readme, rec)
    check_findings(c, readme, rec)
    check_plan_table(c, readme, rec)
    with open(f"{a.work}/default/report.md", encoding="utf-8") as f:
        check_reading_list(c, readme, f.read())
    para, args = mc_paragraph(c, readme)
    if para and args is not None:
        check_mc_config(c, para, args, rec)
        if a.evidence:
            if "--out" in args or "-q" in args:
                c.fail("README Monte Carlo command: give it without --out and -q")
            evidence = run_verify(a.dpcheck, args, f"{a.work}/evidence")
            check_mc_figures(c, para, evidence)
            check_evidence_f7(c, readme, evidence)
    for problem in c.problems:
        print(f"{a.readme}: {problem}")
    print(f"{a.readme}: {c.checked} figures compared, {len(c.problems)} problems")
    return 1 if c.problems or c.checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
