#!/usr/bin/env python3
"""Parses every ```yaml block of README.md and checks the CI snippets' structure.

    check_readme_yaml.py README.md     every block parses; the GitHub workflow and the GitLab
                                       pipeline have the shape their CI systems require
    check_readme_yaml.py --self-test   the checks reject known-bad snippets (negative controls)

The GitHub Actions workflow schema is not packaged for Debian 12, so the workflow is checked
against the schema's essentials by hand (check_github below), not against the full schema:
`on` present; `jobs` a non-empty mapping of valid ids; each job only known keys, `runs-on`,
a non-empty `steps` list; each step only known keys and exactly one of `run`/`uses`, both
strings; `with` and `env` mappings of scalars; `needs` naming existing jobs;
`strategy.matrix` a mapping of lists (or an expression). The GitLab pipeline: each job a
mapping with a `script` list of strings, `needs` naming existing jobs, `parallel` an
integer from 1 to 200, `artifacts.paths` a list of strings.
Exit 0 when every check passes, 1 with one line per problem otherwise.
"""
import re
import sys

import yaml

JOB_KEYS = {"name", "needs", "permissions", "runs-on", "environment", "concurrency", "outputs",
            "env", "defaults", "if", "steps", "timeout-minutes", "strategy", "continue-on-error",
            "container", "services", "uses", "with", "secrets"}
STEP_KEYS = {"id", "if", "name", "uses", "run", "working-directory", "shell", "with", "env",
             "continue-on-error", "timeout-minutes"}
TOP_KEYS = {"name", "run-name", "on", "permissions", "env", "defaults", "concurrency", "jobs"}
JOB_ID = re.compile(r"^[_a-zA-Z][a-zA-Z0-9_-]*$")
EXPRESSION = re.compile(r"^\$\{\{.*\}\}$", re.S)
GITLAB_RESERVED = {"default", "include", "stages", "variables", "workflow", "image", "services",
                   "cache", "before_script", "after_script"}


def is_scalar(v):
    return isinstance(v, (str, int, float, bool)) or v is None


def scalar_map(where, m, problems):
    if not isinstance(m, dict):
        problems.append(f"{where}: not a mapping")
        return
    for k, v in m.items():
        if not is_scalar(v):
            problems.append(f"{where}.{k}: not a scalar ({type(v).__name__})")


def known_keys(where, m, allowed, problems):
    """m is a mapping (else False); each key it has that allowed lacks is a problem."""
    if not isinstance(m, dict):
        problems.append(f"{where}: not a mapping")
        return False
    for k in m:
        if k not in allowed:
            problems.append(f"{where}: unknown key '{k}'")
    return True


def needs_list(where, needs, jobs, problems):
    names = [needs] if isinstance(needs, str) else needs
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        problems.append(f"{where}.needs: not a job name or a list of job names")
        return
    for n in names:
        if n not in jobs:
            problems.append(f"{where}.needs: '{n}' is not a job of this workflow")


def check_github(doc):
    problems = []
    # YAML 1.1 (PyYAML) reads the key `on` as the boolean true; GitHub reads it as "on".
    if True in doc:
        doc = {("on" if k is True else k): v for k, v in doc.items()}
    for k in doc:
        if k not in TOP_KEYS:
            problems.append(f"top level: unknown key '{k}'")
    if "on" not in doc:
        problems.append("top level: no 'on' (the events that start the workflow)")
    jobs = doc.get("jobs")
    if not isinstance(jobs, dict) or not jobs:
        return problems + ["jobs: not a non-empty mapping"]
    for jid, job in jobs.items():
        w = f"jobs.{jid}"
        if not isinstance(jid, str) or not JOB_ID.match(jid):
            problems.append(f"{w}: invalid job id")
        if not known_keys(w, job, JOB_KEYS, problems):
            continue
        if "needs" in job:
            needs_list(w, job["needs"], jobs, problems)
        if "uses" in job:  # a reusable-workflow call has neither runs-on nor steps
            continue
        if not isinstance(job.get("runs-on"), (str, list, dict)):
            problems.append(f"{w}: no runs-on")
        if "container" in job and not isinstance(job["container"], (str, dict)):
            problems.append(f"{w}.container: not an image name or a mapping")
        strategy = job.get("strategy")
        if strategy is not None:
            matrix = strategy.get("matrix") if isinstance(strategy, dict) else None
            if isinstance(matrix, str):
                if not EXPRESSION.match(matrix):
                    problems.append(f"{w}.strategy.matrix: a string that is not an expression")
            elif not isinstance(matrix, dict):
                problems.append(f"{w}.strategy.matrix: not a mapping")
            else:
                for k, v in matrix.items():
                    if k not in ("include", "exclude") and not (
                            isinstance(v, list) or (isinstance(v, str) and EXPRESSION.match(v))):
                        problems.append(f"{w}.strategy.matrix.{k}: not a list")
        steps = job.get("steps")
        if not isinstance(steps, list) or not steps:
            problems.append(f"{w}.steps: not a non-empty list")
            continue
        for i, step in enumerate(steps):
            ws = f"{w}.steps[{i}]"
            if not known_keys(ws, step, STEP_KEYS, problems):
                continue
            kinds = [k for k in ("run", "uses") if k in step]
            if len(kinds) != 1:
                problems.append(f"{ws}: has {len(kinds)} of run/uses, not exactly one")
            for k in kinds:
                if not isinstance(step[k], str) or not step[k].strip():
                    problems.append(f"{ws}.{k}: not a non-empty string")
            if "with" in step:
                if "uses" not in step:
                    problems.append(f"{ws}.with: without uses")
                scalar_map(f"{ws}.with", step["with"], problems)
            if "env" in step:
                scalar_map(f"{ws}.env", step["env"], problems)
    return problems


def check_gitlab(doc):
    problems = []
    jobs = {k: v for k, v in doc.items() if k not in GITLAB_RESERVED and not str(k).startswith(".")}
    if not jobs:
        return ["no jobs"]
    for jid, job in jobs.items():
        w = f"{jid}"
        if not isinstance(job, dict):
            problems.append(f"{w}: not a mapping")
            continue
        script = job.get("script")
        if not isinstance(script, list) or not script or not all(isinstance(s, str) for s in script):
            problems.append(f"{w}.script: not a non-empty list of strings")
        if "needs" in job:
            needs_list(w, job["needs"], jobs, problems)
        if "parallel" in job and not (isinstance(job["parallel"], int)
                                      and 1 <= job["parallel"] <= 200):
            problems.append(f"{w}.parallel: not an integer from 1 to 200")
        artifacts = job.get("artifacts")
        if artifacts is not None:
            paths = artifacts.get("paths") if isinstance(artifacts, dict) else None
            if not isinstance(paths, list) or not all(isinstance(p, str) for p in paths):
                problems.append(f"{w}.artifacts.paths: not a list of strings")
    return problems


def check_block(text, first_line=1):
    """Problems with one yaml block (first_line: the README line of its first line): a
    parse error, or the CI system's structure."""
    try:
        doc = yaml.safe_load(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" at README line {first_line + mark.line}, column {mark.column + 1}" if mark else ""
        return [f"not valid YAML{where}: {getattr(e, 'problem', None) or e}"]
    if not isinstance(doc, dict):
        return ["not a mapping"]
    return check_github(doc) if "jobs" in doc else check_gitlab(doc)


def yaml_blocks(readme):
    """(README line of the block's first line, text) of every ```yaml block."""
    blocks, lines = [], readme.split("\n")
    i = 0
    while i < len(lines):
        if lines[i].strip() == "```yaml":
            start, body = i + 1, []
            i += 1
            while i < len(lines) and lines[i].strip() != "```":
                body.append(lines[i])
                i += 1
            blocks.append((start + 1, "\n".join(body) + "\n"))
        i += 1
    return blocks


GOOD_GITHUB = """on: [push]
jobs:
  a:
    runs-on: ubuntu-latest
    strategy: {matrix: {index: [0, 1]}}
    steps:
      - uses: actions/upload-artifact@v4
        with:
          name: shard-${{ matrix.index }}
  b:
    needs: a
    runs-on: ubuntu-latest
    steps:
      - run: echo ${{ matrix.index }}
"""

BAD = {
    "flow mapping broken by ${{": GOOD_GITHUB.replace(
        "with:\n          name: shard-${{ matrix.index }}", "with: {name: shard-${{ matrix.index }}}"),
    "no on": GOOD_GITHUB.replace("on: [push]\n", ""),
    "no runs-on": GOOD_GITHUB.replace("    runs-on: ubuntu-latest\n    strategy", "    strategy"),
    "run and uses": GOOD_GITHUB.replace("      - run: echo", "      - uses: x/y@v1\n        run: echo"),
    "neither run nor uses": GOOD_GITHUB.replace("      - run: echo ${{ matrix.index }}",
                                                "      - name: nothing"),
    "with holding a mapping": GOOD_GITHUB.replace(
        "name: shard-${{ matrix.index }}", "name: {a: 1}"),
    "needs an unknown job": GOOD_GITHUB.replace("needs: a", "needs: shard"),
    "matrix a list": GOOD_GITHUB.replace("{matrix: {index: [0, 1]}}", "{matrix: [0, 1]}"),
    "steps a mapping": GOOD_GITHUB.replace("      - run: echo ${{ matrix.index }}",
                                           "      run: echo"),
    "unknown job key": GOOD_GITHUB.replace("    needs: a", "    needs: a\n    runs_on: x"),
    "gitlab script a string": "job:\n  script: make\n",
    "gitlab needs unknown": "a:\n  script: [make]\nb:\n  needs: [c]\n  script: [make]\n",
}


def self_test():
    failures = []
    if check_block(GOOD_GITHUB):
        failures.append(f"the good workflow is rejected: {check_block(GOOD_GITHUB)}")
    for name, text in BAD.items():
        if text == GOOD_GITHUB:
            failures.append(f"{name}: the negative control did not change the workflow")
        elif not check_block(text):
            failures.append(f"{name}: accepted")
    for f in failures:
        print(f"self-test: {f}")
    return 1 if failures else 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 2:
        print("usage: check_readme_yaml.py README.md | --self-test", file=sys.stderr)
        return 2
    with open(argv[1], encoding="utf-8") as f:
        blocks = yaml_blocks(f.read())
    if not blocks:
        print(f"{argv[1]}: no ```yaml block")
        return 1
    failed = False
    for line, text in blocks:
        for p in check_block(text, line):
            failed = True
            print(f"{argv[1]}: yaml block from line {line}: {p}")
    if not failed:
        print(f"{argv[1]}: {len(blocks)} yaml blocks parse and have their CI system's structure")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
