#!/usr/bin/env python3
"""docs/architecture.md's layer table agrees with the build: every cgvk_layer()
call of the CMake files has a row with the same dependencies and public
headers, every row has a call, and every folder of compiler/, runtime/ and
tools/ (but the public include folders) is some layer's folder."""
import re
import sys
from pathlib import Path

root = Path(sys.argv[1])
calls = {}
for cmake in ["compiler/CMakeLists.txt", "runtime/CMakeLists.txt", "tools/CMakeLists.txt"]:
    text = (root / cmake).read_text()
    for m in re.finditer(r"cgvk_layer\((\w+)(.*?)\)\s*$", text, re.S | re.M):
        name, args = m.group(1), m.group(2).split()
        fields, key = {"FOLDER": [], "DEPS": [], "PUBLIC": [], "SOURCES": [], "INCLUDES": [], "LINK": []}, None
        for a in args:
            if a in fields:
                key = a
            elif key:
                fields[key].append(a)
        folder = fields["FOLDER"][0].replace("${c}", "compiler").replace("${r}", "runtime").replace("${t}", "tools")
        calls[name] = (folder, sorted(fields["DEPS"]), sorted(fields["PUBLIC"]))

doc = (root / "docs/architecture.md").read_text()
table = doc[doc.index("| layer | depends on | public headers |"):]
rows = {}
for line in table.splitlines()[2:]:
    if not line.startswith("|"):
        break
    cells = [c.strip() for c in line.strip("|").split("|")]
    deps = sorted(d.strip() for d in cells[1].split(",") if d.strip())
    public = sorted(re.findall(r"`([^`]+)`", cells[2]))
    rows[cells[0]] = (deps, public)

problems = []
for name, (folder, deps, public) in calls.items():
    if name not in rows:
        problems.append(f"layer {name} ({folder}) has no row in docs/architecture.md")
    elif rows[name] != (deps, public):
        problems.append(f"layer {name}: the build says depends on {deps}, public {public}; the doc says {rows[name]}")
for name in rows:
    if name not in calls:
        problems.append(f"docs/architecture.md lists layer {name}, which the build does not define")
folders = {f for f, _, _ in calls.values()}
for top in ["compiler", "runtime", "tools"]:
    for d in sorted((root / top).iterdir()):
        rel = f"{top}/{d.name}"
        if d.is_dir() and d.name != "include" and rel not in folders:
            problems.append(f"{rel} is no layer's folder (cmake/Layers.cmake)")
for p in problems:
    print(p)
print(f"{len(calls)} layers, {len(rows)} rows: " + ("they differ" if problems else "they agree"))
sys.exit(1 if problems else 0)
