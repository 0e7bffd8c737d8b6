#!/usr/bin/env python3
"""The README's layout drawing checked against the code's #include lines.

A unit is a file stem in a room (verify/plan.hpp and verify/plan.cpp are the unit
verify/plan); unit A depends on unit B when one of A's files includes one of B's. Two
claims of the README's "Layout" section are checked:
  1. no two units depend on each other, directly or through others (no loop between files);
  2. the arrows between rooms drawn there ("room -> other, other") are exactly the rooms
     each room's files include: an arrow the code lacks, or an include the drawing lacks,
     is an error, and so is a loop between rooms.
--self-test runs the checks on small made-up trees, one good and three bad, and fails
unless it accepts the good one and names the fault in each bad one.
"""
import argparse
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
ARROW = re.compile(r"^([a-z_]+)\s*->\s*(.*)$")


def read_drawing(readme_text):
    """The arrows of the fenced block under '## Layout': {room: set of rooms}."""
    m = re.search(r"^## Layout\n(.*?)(?=^## |\Z)", readme_text, re.M | re.S)
    if not m:
        raise ValueError("README.md has no '## Layout' section")
    block = re.search(r"^```text\n(.*?)^```", m.group(1), re.M | re.S)
    if not block:
        raise ValueError("the Layout section has no ```text block of arrows")
    arrows = {}
    for line in block.group(1).splitlines():
        line = line.strip()
        if not line:
            continue
        a = ARROW.match(line)
        if not a:
            raise ValueError("layout line not of the form 'room -> room, room': " + line)
        targets = a.group(2).strip()
        arrows[a.group(1)] = (
            set() if targets == "(nothing)" else {t.strip() for t in targets.split(",")}
        )
    return arrows


def unit_graph(files):
    """files: {path: text}. Returns {unit: set of units} over the given files."""
    def unit(path):
        return path.rsplit(".", 1)[0]

    graph = {unit(p): set() for p in files}
    for path, text in files.items():
        for inc in INCLUDE.findall(text):
            if inc in files and unit(inc) != unit(path):
                graph[unit(path)].add(unit(inc))
    return graph


def cycles(graph):
    """Strongly connected components of more than one node, each sorted."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(100000)
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def room_graph(graph):
    rooms = {}
    for u, deps in graph.items():
        a = u.split("/")[0]
        rooms.setdefault(a, set())
        for w in deps:
            b = w.split("/")[0]
            if a != b:
                rooms[a].add(b)
    return rooms


def check(files, drawing):
    """Error lines (empty when the drawing and the code agree and nothing loops)."""
    errors = []
    graph = unit_graph(files)
    for comp in cycles(graph):
        errors.append("files depend on each other in a loop: " + ", ".join(comp))
    code = room_graph(graph)
    for room in sorted(set(code) | set(drawing)):
        drawn = drawing.get(room)
        if drawn is None:
            errors.append(f"room {room}/ has code but no line in the layout drawing")
            continue
        if room not in code:
            errors.append(f"the drawing has a room {room}/ that has no code")
            continue
        for extra in sorted(code[room] - drawn):
            errors.append(f"{room}/ includes {extra}/, but the drawing has no arrow {room} -> {extra}")
        for missing in sorted(drawn - code[room]):
            errors.append(f"the drawing has {room} -> {missing}, but no file of {room}/ includes {missing}/")
    for comp in cycles(code):
        errors.append("rooms depend on each other in a loop: " + ", ".join(comp))
    return errors


def source_rooms(root):
    """Top-level folders holding C++ sources, tests and build trees aside."""
    out = []
    for name in sorted(os.listdir(root)):
        folder = os.path.join(root, name)
        if name.startswith(".") or name in ("tests", "build") or not os.path.isdir(folder):
            continue
        if any(f.endswith((".hpp", ".cpp")) for f in os.listdir(folder)):
            out.append(name)
    return out


def read_tree(root, rooms):
    files = {}
    for room in rooms:
        folder = os.path.join(root, room)
        if not os.path.isdir(folder):
            continue
        for name in sorted(os.listdir(folder)):
            if name.endswith((".hpp", ".cpp")):
                with open(os.path.join(folder, name), encoding="utf-8") as f:
                    files[room + "/" + name] = f.read()
    return files


def self_test():
    good = {
        "low/a.hpp": "",
        "low/a.cpp": '#include "low/a.hpp"\n',
        "high/b.hpp": '#include "low/a.hpp"\n',
        "high/b.cpp": '#include "high/b.hpp"\n#include "high/c.hpp"\n',
        "high/c.hpp": "",
    }
    drawing = {"high": {"low"}, "low": set()}
    failures = []
    if check(good, drawing):
        failures.append("a good tree was refused: " + "; ".join(check(good, drawing)))
    loop = dict(good)
    loop["high/c.cpp"] = '#include "high/b.hpp"\n'  # b.cpp -> c, c.cpp -> b
    bad = [
        (loop, drawing, "loop: high/b, high/c"),
        (good, {"high": set(), "low": set()}, "includes low/, but the drawing has no arrow"),
        (good, {"high": {"low"}, "low": {"high"}}, "no file of low/ includes high/"),
    ]
    for files, d, expected in bad:
        errs = check(files, d)
        if not any(expected in e for e in errs):
            failures.append(f"expected an error containing '{expected}', got {errs}")
    for f in failures:
        print("SELF-TEST FAILED:", f)
    return 1 if failures else 0


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--root", help="the source tree")
    p.add_argument("--readme", help="README.md")
    p.add_argument("--self-test", action="store_true")
    a = p.parse_args()
    if a.self_test:
        return self_test()
    with open(a.readme, encoding="utf-8") as f:
        drawing = read_drawing(f.read())
    files = read_tree(a.root, sorted(set(source_rooms(a.root)) | set(drawing)))
    errors = check(files, drawing)
    for e in errors:
        print("LAYOUT:", e)
    graph = unit_graph(files)
    print(f"{len(graph)} units in {len(drawing)} rooms; "
          f"{sum(len(v) for v in graph.values())} dependencies between units; "
          f"{len(errors)} errors")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
