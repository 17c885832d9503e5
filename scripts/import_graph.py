#!/usr/bin/env python3
"""Measures the `crate::` import graph of src/: which top-level modules import which,
the loops among them, and the imports that run upward against a layer order.

Usage: scripts/import_graph.py [SRC_DIR]  (default: src)

Paths are read from `use crate::...` (groups expanded), `super::` paths that leave
their module, and inline `crate::x::y` paths; comments and string literals are skipped.
"""
import os
import re
import sys
from collections import defaultdict

# Lowest first; a module may import only its own layer and the layers before it.
LAYERS = [
    ["geometry", "parallel"],
    ["model"],
    ["scenario"],
    ["physics"],
    ["sensing"],
    ["goals"],
    ["control"],
    ["noise"],
    ["record"],
    ["sim"],
    ["expect", "theory", "reference"],
    ["run"],
    ["campaign"],
    ["plot", "replay"],
    ["default_plugins"],
    ["cli"],
    ["lib", "main"],
]


def strip(text):
    """The text with comments, string and char literals blanked out."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            depth, i = 1, i + 2
            while i < n and depth:
                if text.startswith("/*", i):
                    depth, i = depth + 1, i + 2
                elif text.startswith("*/", i):
                    depth, i = depth - 1, i + 2
                else:
                    out.append("\n" if text[i] == "\n" else "")
                    i += 1
        elif c == "r" and re.match(r'r#*"', text[i:]) and not (i and (text[i - 1].isalnum() or text[i - 1] == "_")):
            hashes = re.match(r'r(#*)"', text[i:]).group(1)
            end = text.find('"' + hashes, i + 2 + len(hashes))
            end = n if end < 0 else end + 1 + len(hashes)
            out.append("\n" * text.count("\n", i, end) + '""')
            i = end
        elif c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append("\n" * text.count("\n", i, j) + '""')
            i = j + 1
        elif c == "'":
            m = re.match(r"'(\\.[^']*|[^\\'])'", text[i:])
            if m:
                out.append("' '")
                i += len(m.group(0))
            else:
                out.append(c)
                i += 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


IDENT = re.compile(r"\s*(r#)?([A-Za-z_][A-Za-z0-9_]*)")


def parse_tree(s, i):
    """Paths (lists of segments) of the use-tree at s[i:], and the end position."""
    s_len = len(s)
    while i < s_len and s[i].isspace():
        i += 1
    if i < s_len and s[i] == "{":
        paths, i = [], i + 1
        while True:
            while i < s_len and s[i] in " \t\n,":
                i += 1
            if i >= s_len or s[i] == "}":
                return paths, i + 1
            sub, i = parse_tree(s, i)
            paths.extend(sub)
    if i < s_len and s[i] == "*":
        return [[]], i + 1
    m = IDENT.match(s, i)
    if not m:
        return [[]], i
    seg, i = m.group(2), m.end()
    rest = re.match(r"\s*::\s*", s[i:])
    if rest and not s[i + rest.end():].startswith("<"):
        sub, i = parse_tree(s, i + rest.end())
        return [[seg] + p for p in sub], i
    alias = re.match(r"\s+as\s+[A-Za-z_][A-Za-z0-9_]*", s[i:])
    if alias:
        i += alias.end()
    return [[seg]], i


def module_path(rel):
    parts = rel[:-3].split("/")
    if parts[-1] == "mod":
        parts.pop()
    if parts in (["lib"], ["main"]):
        return parts
    return parts


def inline_modules(text):
    """(start, end, name) of every `mod name { ... }` written inside the file."""
    found = []
    for m in re.finditer(r"(?<![A-Za-z0-9_])mod\s+([A-Za-z_][A-Za-z0-9_]*)\s*\{", text):
        depth, i = 1, m.end()
        while i < len(text) and depth:
            depth += {"{": 1, "}": -1}.get(text[i], 0)
            i += 1
        found.append((m.end(), i, m.group(1)))
    return found


def imports(path, rel):
    """(line, target path) for every crate path the file names."""
    text = strip(open(path, encoding="utf-8").read())
    file_module = module_path(rel)
    if file_module in (["lib"], ["main"]):
        file_module = []
    inline = inline_modules(text)
    found = []
    for m in re.finditer(r"(?<![A-Za-z0-9_])\$?(crate|super)\s*::", text):
        line = text.count("\n", 0, m.start()) + 1
        if text[: m.start()].rstrip().endswith("::"):
            continue  # part of a longer super::super:: chain, read from its start
        here = file_module + [name for (s, e, name) in inline if s <= m.start() < e]
        paths, _ = parse_tree(text, m.end())
        for p in paths:
            if m.group(1) == "crate":
                target = p
            else:
                base = here[:-1]
                while p and p[0] == "super":
                    base, p = base[:-1], p[1:]
                target = base + p
            found.append((line, target))
    return found


def layer_of(path):
    for n, names in enumerate(LAYERS):
        if path and path[0] in names:
            return n
    return None


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else "src"
    edges = defaultdict(int)
    upward = []
    total = 0
    for root, _, files in os.walk(src):
        for f in sorted(files):
            if not f.endswith(".rs"):
                continue
            path = os.path.join(root, f)
            rel = os.path.relpath(path, src)
            here = module_path(rel)
            for line, target in imports(path, rel):
                if not target:
                    continue
                a, b = here[0], target[0]
                if a == b or b in ("self", "super"):
                    continue
                total += 1
                edges[(a, b)] += 1
                la, lb = layer_of([a]), layer_of([b])
                if la is None or lb is None or lb > la:
                    upward.append(f"{rel}:{line}: {a} -> {'::'.join(target)}")
    graph = defaultdict(set)
    for a, b in edges:
        graph[a].add(b)
    print(f"imports between top-level modules: {total}")
    print(f"upward imports: {len(upward)}")
    for u in upward:
        print("  " + u)
    print("loops (strongly connected groups):")
    for group in sccs(graph):
        if len(group) > 1:
            print("  " + " ".join(sorted(group)))


def sccs(graph):
    index, low, stack, on, out = {}, {}, [], set(), []
    nodes = set(graph) | {b for v in graph.values() for b in v}

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = set()
            while True:
                w = stack.pop()
                on.discard(w)
                group.add(w)
                if w == v:
                    break
            out.append(group)

    sys.setrecursionlimit(10000)
    for v in sorted(nodes):
        if v not in index:
            visit(v)
    return out


if __name__ == "__main__":
    main()
