#!/usr/bin/env python3
"""Writes docs/diagnostics.md from grammar/diagnostics.def (the one table of codes)."""
import pathlib
import re

root = pathlib.Path(__file__).resolve().parent.parent
head = """# Diagnostics

Every diagnostic cgvk gives has a stable code. Codes `C0000`-`C9999` follow NVIDIA's cgc where cgc had one
(C0000 syntax error, C1008 undefined variable, C1102-C1104 call arguments, C1110, C1115, C5041, C7011);
codes in the `CV` range are cgvk's own. This page is generated from `grammar/diagnostics.def`, the single
source of the codes, by `scripts/gen-diagnostics-doc.py`; `tests/unit/diagnostics_test.cpp` has one case per
code showing its message and line, and fails when a code is missing here.

Formats: cgc's `FILE(LINE) : error CNNNN: message` (default), clang's `file:line:col: error: message [CNNNN]`
with the source line and a caret (`cgc -fdiagnostics-format=clang`), and JSON (`-fdiagnostics-format=json`).
Internal compiler errors (CV900) are bugs of cgvk, not of the program, and say so.

| code | severity | meaning |
|---|---|---|
"""
lines = (root / "grammar/diagnostics.def").read_text().splitlines()
strict = {m.group(1) for m in (re.match(r"STRICT\((\w+)\)", l.strip()) for l in lines) if m}
rows = []
for line in lines:
    m = re.match(r'DIAG\((\w+),\s*"(\w+)",\s*(\w+),\s*"([^"]*)"\)', line.strip())
    if m:
        severity = m.group(3).lower() + (" (error with -strict)" if m.group(1) in strict else "")
        rows.append(f"| {m.group(2)} | {severity} | {m.group(4)} |")
(root / "docs/diagnostics.md").write_text(head + "\n".join(rows) + "\n")
