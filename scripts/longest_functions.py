#!/usr/bin/env python3
"""Lists the longest functions of src/ (lines from `fn` to its closing brace).

Usage: scripts/longest_functions.py [SRC_DIR] [COUNT]   (defaults: src 10)
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from import_graph import strip  # noqa: E402


def functions(text):
    """(name, first line, line count) of every function with a body."""
    found = []
    for m in re.finditer(r"(?<![A-Za-z0-9_])fn\s+([A-Za-z_][A-Za-z0-9_]*)", text):
        i, depth = m.end(), 0
        # The body starts at the first `{` outside the signature's parentheses; a `;`
        # first means a declaration without a body.
        while i < len(text):
            c = text[i]
            if c in "([<":
                depth += 1
            elif c in ")]>" and depth:
                depth -= 1
            elif c == ";" and depth == 0:
                break
            elif c == "{" and depth == 0:
                break
            i += 1
        if i >= len(text) or text[i] != "{":
            continue
        body, depth = i, 0
        while i < len(text):
            depth += {"{": 1, "}": -1}.get(text[i], 0)
            i += 1
            if depth == 0:
                break
        first = text.count("\n", 0, m.start()) + 1
        found.append((m.group(1), first, text.count("\n", m.start(), i) + 1))
    return found


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else "src"
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 10
    rows = []
    for root, _, files in os.walk(src):
        for f in files:
            if f.endswith(".rs"):
                path = os.path.join(root, f)
                text = strip(open(path, encoding="utf-8").read())
                for name, line, length in functions(text):
                    rows.append((length, f"{os.path.relpath(path, src)}:{line}", name))
    for length, at, name in sorted(rows, reverse=True)[:count]:
        print(f"{length:5} {at} {name}")


if __name__ == "__main__":
    main()
