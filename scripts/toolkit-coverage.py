#!/usr/bin/env python3
"""Measures how many of the Cg programs of NVIDIA's Cg Toolkit examples compile with cgc.

Usage: scripts/toolkit-coverage.py EXAMPLES_DIR [CGC] [--out DIR] [--json FILE]

EXAMPLES_DIR is the examples folder of a Cg Toolkit checkout (FrozenStormInteractive/Cg-Toolkit);
CGC defaults to build/bin/cgc. The programs are found the way the examples' C and C++ sources
load them: every cgCreateProgramFromFile and cgCreateProgram call, with its file (or source
string), entry and profile resolved from the source (string variables, arrays of names indexed
in loops, tables of structs passed to a helper, #if 0/1 branches, #defines). The stage comes
from the profile (cgGLGetLatestProfile(CG_GL_VERTEX), cgD3D10GetLatestPixelProfile(), ...).
Literal compiler arguments are passed on where they are cgc options (-I, -D, -U); NVIDIA's
profile options (-po) are left out. Identical (file, entry, stage) triples count once.
Programs given as strings are written to files (with the context's cgSetCompilerIncludeString
files beside them) and named SOURCE.c#LLINE. Effects (.cgfx) are counted, not compiled: their
programs are scripts/toolkit-effects-coverage.py's measure.

Each program is compiled with `CGC -quiet -profile P -entry ENTRY -I<its folder> FILE -o OUT.spv`,
P spirvv, spirvf, spirvg, spirvtc or spirvte by stage, and succeeds when cgc exits 0 and
`spirv-val --target-env vulkan1.0` accepts the module ($SPIRV_VAL, default spirv-val). Prints
the programs found per stage, the figure per stage, every failure with its first error line,
and the failures grouped by cause. --json FILE writes one object per program (file, entry,
stage, profile, ok, error, ...); --out DIR keeps the modules and each program's messages.
Compiles one program at a time. Not part of CI (the Toolkit cannot be committed).
"""
import argparse
import collections
import hashlib
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

STAGES = ["vertex", "fragment", "geometry", "tessellation control", "tessellation evaluation"]
PROFILES = {"vertex": "spirvv", "fragment": "spirvf", "geometry": "spirvg",
            "tessellation control": "spirvtc", "tessellation evaluation": "spirvte"}
LOADERS = ("cgCreateProgramFromFile", "cgCreateProgram")
KEYWORDS = {"if", "for", "while", "switch", "return", "sizeof", "do", "else"}
STRING = r'"(?:[^"\\\n]|\\.)*"'


# ---------------------------------------------------------------- reading C sources

def strip_comments(text):
    """Blanks comments, keeping newlines (so line numbers stay) and string literals."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def preprocess(text):
    """Blanks the lines of #if 0 / #else-of-#if-1 branches (other conditions keep both
    branches) and collects #define NAME "string". Returns (text, macros)."""
    lines, macros = text.split("\n"), {}
    stack = []  # [conditions known, this branch active, a branch taken] per open #if

    def active():
        return all(s[1] for s in stack)

    for k, line in enumerate(lines):
        d = re.match(r"\s*#\s*(\w+)\s*(.*)", line)
        if d:
            word, rest = d.group(1), d.group(2).strip()
            if word in ("if", "ifdef", "ifndef"):
                known = word == "if" and re.fullmatch(r"\d+", rest) is not None
                on = (int(rest) != 0) if known else True
                stack.append([known, on, on])
            elif word == "elif" and stack:
                known = stack[-1][0] and re.fullmatch(r"\d+", rest) is not None
                on = (not stack[-1][2] and int(rest) != 0) if known else True
                stack[-1] = [known, on, stack[-1][2] or on]
            elif word == "else" and stack:
                if stack[-1][0]:
                    stack[-1][1] = not stack[-1][2]
            elif word == "endif" and stack:
                stack.pop()
            elif word == "define" and active():
                m = re.fullmatch(r"(\w+)\s+((?:%s\s*)+)" % STRING, rest)
                if m:
                    macros[m.group(1)] = m.group(2)
            lines[k] = ""
        elif not active():
            lines[k] = ""
    return "\n".join(lines), macros


def skip_string(text, i):
    """Index just past the string or character literal starting at text[i]."""
    q, j = text[i], i + 1
    while j < len(text) and text[j] != q:
        j += 2 if text[j] == "\\" else 1
    return j + 1


def split_args(text, i):
    """text[i] is '(' (or '{'): returns (the top-level comma-separated items, index past the
    matching close)."""
    depth, start, items, j = 0, i + 1, [], i
    while j < len(text):
        c = text[j]
        if c in "\"'":
            j = skip_string(text, j)
            continue
        if c in "({[":
            depth += 1
        elif c in ")}]":
            depth -= 1
            if depth == 0:
                items.append(text[start:j].strip())
                if items == [""]:
                    items = []
                elif items[-1] == "" and text[i] == "{":
                    items.pop()  # a trailing comma
                return items, j + 1
        elif c == "," and depth == 1:
            items.append(text[start:j].strip())
            start = j + 1
        j += 1
    return items, len(text)


def expression_end(text, i):
    """End of the expression starting at text[i]: the first top-level ',' or ';'."""
    depth, j = 0, i
    while j < len(text):
        c = text[j]
        if c in "\"'":
            j = skip_string(text, j)
            continue
        if c in "({[":
            depth += 1
        elif c in ")}]":
            if depth == 0:
                return j
            depth -= 1
        elif c in ",;" and depth == 0:
            return j
        j += 1
    return j


def c_string(expr):
    """The value of one or more adjacent C string literals, or None."""
    if not re.fullmatch(r"\s*(?:%s\s*)+" % STRING, expr):
        return None
    escapes = {"n": "\n", "t": "\t", "r": "\r", "0": "\0", "\\": "\\", '"': '"', "'": "'"}
    out = []
    for lit in re.findall(STRING, expr):
        body, k = lit[1:-1], 0
        while k < len(body):
            if body[k] == "\\" and k + 1 < len(body):
                out.append(escapes.get(body[k + 1], body[k + 1]))
                k += 2
            else:
                out.append(body[k])
                k += 1
    return "".join(out)


class Opaque:
    """A value the source computes at run time (a function's result, a parameter)."""
    def __init__(self, text):
        self.text = text

    def __repr__(self):
        return "Opaque(%r)" % self.text


class Source:
    """One C or C++ source, read for the values of its Cg calls' arguments."""

    def __init__(self, path, rel):
        self.path, self.rel = path, rel
        self.text, self.macros = preprocess(strip_comments(path.read_text(errors="replace")))
        self.functions = self._functions()

    def line(self, pos):
        return self.text.count("\n", 0, pos) + 1

    def _functions(self):
        """(name, params, header_pos, body_start, body_end) of every function definition."""
        funcs, depth, j, last = [], 0, 0, 0
        text = self.text
        while j < len(text):
            c = text[j]
            if c in "\"'":
                j = skip_string(text, j)
                continue
            if c == "{":
                if depth == 0:
                    head = text[last:j]
                    m = re.search(r"(\w+)\s*\(([^;{}]*)\)\s*(?:const\s*)?$", head)
                    if m and m.group(1) not in KEYWORDS and not head.rstrip().endswith("="):
                        params = [p.strip() for p in m.group(2).split(",") if p.strip()]
                        funcs.append([m.group(1), params, last + m.start(), j, None])
                    else:
                        funcs.append(None)
                depth += 1
            elif c == "}":
                depth -= 1
                if depth == 0:
                    if funcs and funcs[-1] is not None and funcs[-1][4] is None:
                        funcs[-1][4] = j
                    last = j + 1
            elif c == ";" and depth == 0:
                last = j + 1
            j += 1
        return [f for f in funcs if f is not None and f[4] is not None]

    def enclosing(self, pos):
        for f in self.functions:
            if f[3] < pos < f[4]:
                return f
        return None

    def calls(self, names, definitions=None):
        """(name, position, args) of every call of the named functions (not definitions,
        which go to the list `definitions`, nor member calls such as table.cgCreateProgram())."""
        pattern = re.compile(r"(?<![\w.>])(%s)\s*\(" % "|".join(names))
        for m in pattern.finditer(self.text):
            args, end = split_args(self.text, m.end() - 1)
            if re.match(r"\s*\{", self.text[end:]):
                if definitions is not None:
                    definitions.append("%s:%d" % (self.rel, self.line(m.start())))
                continue
            yield m.group(1), m.start(), args

    def assignments(self, name):
        """(position, is_array, rhs) of every `name = ...` and `name[...] = ...`."""
        pattern = re.compile(r"(?<![\w.>])%s\s*(\[[^\]]*\])?\s*=(?!=)\s*" % re.escape(name))
        for m in pattern.finditer(self.text):
            rhs = self.text[m.end():expression_end(self.text, m.end())].strip()
            yield m.start(), m.group(1) is not None, rhs

    # -- evaluation: every alternative value an expression may have at a position, as
    # -- (bindings, value): bindings map a loop index variable to the element chosen.

    def values(self, expr, pos, depth=0):
        expr = expr.strip()
        while expr.startswith("(") and expr.endswith(")") and \
                split_args(expr, 0)[1] == len(expr):
            expr = expr[1:-1].strip()
        expr = re.sub(r"^\((?:const\s+)?char\s*\*\s*\)\s*", "", expr)  # a (char *) cast
        if depth > 8:
            return [({}, Opaque(expr))]
        s = c_string(expr)
        if s is not None:
            return [({}, s)]
        if expr in ("NULL", "0", "nullptr"):
            return [({}, None)]
        if expr.startswith("{"):
            items, _ = split_args(expr, 0)
            return [({}, [self.values(i, pos, depth + 1) for i in items])]
        if re.fullmatch(r"[A-Za-z_]\w*", expr):
            return self._identifier(expr, pos, depth)
        m = re.fullmatch(r"&?\s*([A-Za-z_]\w*)\s*\[\s*(\w+)\s*\]", expr)
        if m:
            return self._element(m.group(1), m.group(2), pos, depth)
        m = re.fullmatch(r"(.+?)\s*(?:->|\.)\s*([A-Za-z_]\w*)", expr)
        if m:
            out = []
            for bind, base in self.values(m.group(1), pos, depth + 1):
                if isinstance(base, dict) and m.group(2) in base:
                    field, at = base[m.group(2)]
                    out += [(merge(bind, b), v) for b, v in self.values(field, at, depth + 1)
                            if merge(bind, b) is not None]
                else:
                    out.append((bind, Opaque(expr)))
            return out
        return [({}, Opaque(expr))]

    def _identifier(self, name, pos, depth):
        if name in self.macros:
            return [({}, c_string(self.macros[name]))]
        found = list(self.assignments(name))
        func = self.enclosing(pos)
        if func:
            local = [a for a in found if func[3] < a[0] < pos]
            if local:
                return self._assigned(local[-1], pos, depth)
            for n, p in enumerate(func[1]):
                if re.search(r"(?<!\w)%s\s*(\[\s*\])?$" % re.escape(name), p):
                    return self._parameter(func, n, depth)
        before = [a for a in found if a[0] < pos]
        if before:
            return self._assigned(before[-1], pos, depth)
        if found:
            return self._assigned(found[0], pos, depth)
        return [({}, Opaque(name))]

    def _assigned(self, assignment, pos, depth):
        at, is_array, rhs = assignment
        return self.values(rhs, at, depth + 1)

    def _parameter(self, func, n, depth):
        """The values a function's n-th parameter takes at the function's call sites."""
        out = []
        for _, at, args in self.calls([func[0]]):
            if at != func[2] and n < len(args):
                out += self.values(args[n], at, depth + 1)
        return out or [({}, Opaque(func[1][n]))]

    def _element(self, name, index, pos, depth):
        """name[index]: the elements of an array initializer (each bound to the index
        variable when the index is not a constant), structs as {field: (expr, pos)}."""
        init = [(at, rhs) for at, is_array, rhs in self.assignments(name)
                if is_array and rhs.startswith("{")]
        if not init:
            return [({}, Opaque("%s[%s]" % (name, index)))]
        at, rhs = init[0]
        items, _ = split_args(rhs, 0)
        fields = self._struct_fields(name, at)
        elements = []
        for k, item in enumerate(items):
            if fields and item.startswith("{"):
                parts, _ = split_args(item, 0)
                elements.append((k, [({}, {f: (p, at) for f, p in zip(fields, parts)})]))
            else:
                elements.append((k, self.values(item, at, depth + 1)))
        if re.fullmatch(r"\d+", index):
            k = int(index)
            return elements[k][1] if k < len(elements) else [({}, Opaque(name))]
        return [(merge({index: k}, b), v) for k, alts in elements for b, v in alts
                if merge({index: k}, b) is not None]

    def _struct_fields(self, name, at):
        """Field names, in order, of the struct type an array is declared with."""
        start = self.text.rfind("\n", 0, at) + 1
        m = re.search(r"(\w+)\s+\**\s*%s\s*\[" % re.escape(name), self.text[start:at + len(name) + 2])
        if not m:
            return None
        tname = m.group(1)
        s = re.search(r"typedef\s+struct\s*\w*\s*\{([^{}]*)\}\s*%s\s*;|struct\s+%s\s*\{([^{}]*)\}"
                      % (tname, tname), self.text)
        if not s:
            return None
        body = s.group(1) or s.group(2)
        fields = []
        for decl in body.split(";"):
            for part in decl.split(","):
                w = re.findall(r"[A-Za-z_]\w*", re.sub(r"\[.*?\]", "", part))
                if w:
                    fields.append(w[-1])
        return fields


def merge(a, b):
    """Two bindings together, or None where they choose different elements of one loop."""
    out = dict(a)
    for k, v in b.items():
        if out.get(k, v) != v:
            return None
        out[k] = v
    return out


def stage_of(text):
    t = text.upper().replace(" ", "")
    for stage, pattern in (
            ("tessellation control", r"TESS(ELLATION)?_?CONTROL|HULL|GP5TCP|\bHS_\d"),
            ("tessellation evaluation", r"TESS(ELLATION)?_?EVAL|DOMAIN|GP5TEP|\bDS_\d"),
            ("geometry", r"GEOMETRY|GLSLG|HLSLG|GP4GP|GP5GP|\bGS_\d"),
            ("fragment", r"FRAGMENT|PIXEL|GLSLF|HLSLF|ARBFP|GP4FP|GP5FP|FP[234]0|\bPS_\d"),
            ("vertex", r"VERTEX|GLSLV|HLSLV|ARBVP|GP4VP|GP5VP|VP[234]0|\bVS_\d")):
        if re.search(pattern, t):
            return stage
    return None


def profile_stage(src, expr, pos):
    """The stage of a profile argument: from what the variable was last assigned
    (cgGLGetLatestProfile(CG_GL_VERTEX), CG_PROFILE_GLSLF, ...), else from its name."""
    expr, seen = expr.strip(), set()
    while re.fullmatch(r"[A-Za-z_]\w*", expr) and expr not in seen:
        seen.add(expr)
        found = [a for a in src.assignments(expr) if a[0] < pos] or list(src.assignments(expr))
        if not found:
            break
        rhs = found[-1][2]
        stage = stage_of(rhs)
        if stage:
            return stage
        expr, pos = rhs, found[-1][0]
    return stage_of(expr)


# ---------------------------------------------------------------- finding the programs

def find_programs(root):
    sources = sorted(p for p in root.rglob("*") if p.suffix in (".c", ".cpp") and p.is_file())
    programs = collections.OrderedDict()  # (file, entry, stage) -> program
    unresolved, effect_loaders, definitions, calls = [], [], [], 0
    for path in sources:
        rel = path.relative_to(root).as_posix()
        src = Source(path, rel)
        if re.search(r"\bcgCreateEffect(FromFile)?\s*\(", src.text):
            for _, at, args in src.calls(["cgCreateEffectFromFile"]):
                effect_loaders.append(rel)
                break
        includes = {}
        for _, at, args in src.calls(["cgSetCompilerIncludeString"]):
            if len(args) == 3:
                name, text = src.values(args[1], at), src.values(args[2], at)
                if len(name) == 1 and len(text) == 1 and isinstance(name[0][1], str) and \
                        isinstance(text[0][1], str):
                    includes[name[0][1]] = text[0][1]
        for func, at, args in src.calls(LOADERS, definitions):
            calls += 1
            where = "%s:%d" % (rel, src.line(at))
            if len(args) != 6:
                unresolved.append((where, "%d arguments" % len(args)))
                continue
            kind = args[1].strip()
            if kind != "CG_SOURCE":
                unresolved.append((where, "program type %s, file %s, profile %s, entry %s: "
                                   "chosen at run time" % tuple(a.strip() for a in args[1:5])))
                continue
            stage = profile_stage(src, args[3], at)
            if stage is None:
                unresolved.append((where, "profile %s" % args[3]))
                continue
            found = 0
            for fb, fval in src.values(args[2], at):
                for eb, eval_ in src.values(args[4], at):
                    bind = merge(fb, eb)
                    if bind is None:
                        continue
                    if not isinstance(fval, str) or not isinstance(eval_, str):
                        what = fval if not isinstance(fval, str) else eval_
                        unresolved.append((where, "%s %s" % (
                            "file" if func.endswith("File") else "source",
                            what.text if isinstance(what, Opaque) else what)))
                        continue
                    for ab, aval in src.values(args[5], at):
                        if merge(bind, ab) is None:
                            continue
                        passed, dropped = compiler_args(aval)
                        if func == "cgCreateProgramFromFile":
                            file = (path.parent / fval).resolve()
                            name = file.relative_to(root.resolve()).as_posix() \
                                if root.resolve() in file.parents else str(file)
                            text = None
                        else:
                            name, file, text = "%s#L%d" % (rel, src.line(at)), None, fval
                        key = (name, eval_, stage)
                        found += 1
                        if key in programs:
                            if where not in programs[key]["loaded_by"]:
                                programs[key]["loaded_by"].append(where)
                            continue
                        programs[key] = {
                            "file": name, "entry": eval_, "stage": stage,
                            "profile": PROFILES[stage], "args": passed, "dropped_args": dropped,
                            "loaded_by": [where], "path": file, "source": text,
                            "includes": includes if text is not None else {}}
            if not found and not any(u[0] == where for u in unresolved):
                unresolved.append((where, "no value for its file or entry"))
    return programs, unresolved, effect_loaders, definitions, calls, len(sources)


def compiler_args(value):
    """The literal compiler arguments that are cgc options (-I, -D, -U), and the others.
    A relative -I is taken from the folder the example runs in."""
    if value is None:
        return [], []
    if isinstance(value, Opaque):
        return [], ["(run time: %s)" % value.text]
    if not isinstance(value, list):
        return [], [str(value)]
    words = []
    for alts in value:
        vals = [v for _, v in alts]
        if len(vals) == 1 and isinstance(vals[0], str):
            words.append(vals[0])
        elif vals != [None]:
            words.append("?")
    passed, dropped, k = [], [], 0
    while k < len(words):
        w = words[k]
        if w in ("-I", "-D", "-U") and k + 1 < len(words):
            value = words[k + 1]
            if w == "-I" and not os.path.isabs(value):
                value = "@/" + value  # relative to the example's folder, filled in later
            passed.append(w + value)
            k += 2
        elif re.match(r"-[IDU].", w):
            passed.append(w if not w.startswith("-I") or os.path.isabs(w[2:]) else "-I@/" + w[2:])
            k += 1
        elif w in ("-po", "-profileopts") and k + 1 < len(words):
            dropped += [w, words[k + 1]]
            k += 2
        else:
            dropped.append(w)
            k += 1
    return passed, dropped


def unloaded_cg_files(root, programs):
    loaded = {p["file"] for p in programs.values()}
    included = collections.defaultdict(list)
    for fx in root.rglob("*.cgfx"):
        for inc in re.findall(r'#\s*include\s+"([^"]+)"', fx.read_text(errors="replace")):
            target = (fx.parent / inc).resolve()
            included[target].append(fx.relative_to(root).as_posix())
    out = []
    for cg in sorted(root.rglob("*.cg")):
        rel = cg.relative_to(root).as_posix()
        if rel not in loaded:
            out.append((rel, included.get(cg.resolve(), [])))
    return out


# ---------------------------------------------------------------- compiling

def first_error(text):
    lines = [l.strip() for l in text.splitlines() if l.strip()]
    for l in lines:
        if re.search(r"\berror\b", l, re.I):
            return l
    return lines[0] if lines else ""


def compile_program(prog, root, cgc, spirv_val, work):
    stem = re.sub(r"[^\w.-]", "_", prog["file"]) + "__" + prog["entry"]
    folder = work / prog["profile"]
    folder.mkdir(parents=True, exist_ok=True)
    out, err = folder / (stem + ".spv"), folder / (stem + ".err")
    renames = [(str(root.resolve()) + "/", ""), (str(root) + "/", "")]
    if prog["source"] is not None:
        vroot = work / "strings" / re.sub(r"[^\w.-]", "_", prog["file"])
        vroot.mkdir(parents=True, exist_ok=True)
        for name, text in prog["includes"].items():
            (vroot / name).parent.mkdir(parents=True, exist_ok=True)
            (vroot / name).write_text(text)
        file = vroot / "program.cg"
        file.write_text(prog["source"])
        base = vroot
        renames = [(str(file), prog["file"]), (str(vroot) + "/", prog["file"] + "/")] + renames
    else:
        file, base = prog["path"], prog["path"].parent
    args = [a.replace("@/", str(base) + "/") for a in prog["args"]]
    if out.exists():
        out.unlink()
    cmd = [cgc, "-quiet", "-profile", prog["profile"], "-entry", prog["entry"],
           "-I" + str(file.parent)] + args + [str(file), "-o", str(out)]
    try:
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=120)
        messages, rc = r.stdout.decode(errors="replace"), r.returncode
    except subprocess.TimeoutExpired:
        messages, rc = "cgc: timed out after 120 s\n", None
    line = ""
    m = re.match(r"(.+?)\((\d+)\) : error", first_error(messages))
    if m and os.path.isfile(m.group(1)):
        lines = pathlib.Path(m.group(1)).read_text(errors="replace").splitlines()
        line = lines[int(m.group(2)) - 1].strip() if int(m.group(2)) <= len(lines) else ""
    for old, new in renames:
        messages = messages.replace(old, new)
    err.write_text(messages)
    prog["error_line"] = line
    if rc is None:
        return False, "cgc timed out after 120 s"
    if rc < 0:
        return False, "cgc killed by signal %d" % -rc
    if rc != 0:
        return False, first_error(messages) or "cgc exit status %d, no message" % rc
    if not out.exists():
        return False, "cgc exit status 0 but no module written"
    v = subprocess.run([spirv_val, "--target-env", "vulkan1.0", str(out)],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    if v.returncode != 0:
        text = v.stdout.decode(errors="replace")
        with err.open("a") as f:
            f.write(text)
        return False, "spirv-val: " + (first_error(text) or "exit status %d" % v.returncode)
    return True, ""


# ---------------------------------------------------------------- causes

FEATURES = [  # (pattern in the first error's source line, what the program uses)
    (r"\b(POINT|LINE|LINE_ADJ|TRIANGLE|TRIANGLE_ADJ)(\s+\w+_OUT)?\s+void\b|\bAttribArray\b|\bemitVertex\b",
     "geometry-program syntax (TRIANGLE, AttribArray<T>)"),
    (r"\bgp5t[ce]p\b|\bPATCH_\d+\b|\bCONTROLPOINT_ID\b", "tessellation-program syntax (gp5tcp PATCH_16)"),
    (r"\bprecise\b", "the precise qualifier"),
    (r"\bsampler[12]DARRAY\b|\btex[12]DARRAY\b", "texture-array samplers (sampler2DARRAY)"),
    (r":\s*BUFFER\s*\[", "BUFFER[n] semantics (constant buffers)"),
    (r"^\s*uniform\s+\w+\s*\{", "named uniform buffer blocks (uniform Name { } : BUFFER)"),
]


def feature(line):
    for pattern, what in FEATURES:
        if re.search(pattern, line or ""):
            return what
    return ""


def cause(error, line=""):
    """A failure's cause, from the diagnostic code and the words of its first error, with
    the language feature its source line uses where it is one of FEATURES."""
    base = code_cause(error)
    what = feature(line)
    return "%s [%s]" % (base, what) if what else base


def code_cause(error):
    q = re.findall(r"'([^']*)'", error)
    first = q[0] if q else ""
    m = re.search(r"unknown profile '([^']*)'", error)
    if m:
        return "unknown profile (%s)" % m.group(1)
    if error.startswith("spirv-val"):
        return "spirv-val rejects the module: " + re.sub(r"\s+", " ", error[10:])[:70]
    if "timed out" in error or "signal" in error:
        return "cgc " + ("timed out" if "timed out" in error else "crashed")
    if "profile" in error and "hardware" in error:
        return "hardware profile"
    code = re.search(r"\b(C[0-9V]\d{3})\b\s*:?\s*(.*)", error)
    if not code:
        return "other: " + error[:70]
    c, msg = code.group(1), code.group(2)
    if c == "C0000":
        t = re.search(r"at token (\"[^\"]*\"|'[^']*'|\S+)", msg)
        return "C0000 syntax error at %s" % (t.group(1) if t else msg[:50])
    named = {"C1008": "undefined variable", "C1010": "undefined type",
             "C1011": "undefined function", "C1012": "no member", "C1115":
             "no compatible overload of", "C3002": "unknown semantic", "C0102": "include not found",
             "C3001": "entry not found", "C1009": "redefinition of"}
    if c in named and first:
        return "%s %s '%s'" % (c, named[c], first)
    if c == "C3007":
        return "C3007 unsupported: " + re.sub(r"'[^']*'", "'...'", msg)[:80]
    if c == "CV900":
        return "CV900 internal compiler error: " + msg[:60]
    return "%s %s" % (c, re.sub(r"\s+", " ", msg)[:80])


# ---------------------------------------------------------------- main

def main():
    ap = argparse.ArgumentParser(usage="%(prog)s EXAMPLES_DIR [CGC] [--out DIR] [--json FILE]",
                                 description=__doc__.split("\n")[0])
    ap.add_argument("examples")
    ap.add_argument("cgc", nargs="?", default="build/bin/cgc")
    ap.add_argument("--out", help="keep the modules and each program's messages here")
    ap.add_argument("--json", help="write the results as JSON here")
    opt = ap.parse_args()
    root = pathlib.Path(opt.examples)
    if not root.is_dir():
        sys.exit("%s: not a folder" % root)
    cgc = os.path.abspath(opt.cgc) if os.sep in opt.cgc else (shutil.which(opt.cgc) or opt.cgc)
    spirv_val = os.environ.get("SPIRV_VAL", "spirv-val")

    programs, unresolved, effect_loaders, definitions, calls, nsources = find_programs(root)
    effects = sorted(p.relative_to(root).as_posix() for p in root.rglob("*.cgfx"))
    unloaded = unloaded_cg_files(root, programs)
    per_stage = collections.Counter(p["stage"] for p in programs.values())
    distinct = {(hashlib.sha1(p["path"].read_bytes()).hexdigest() if p["path"] and p["path"].is_file()
                 else p["source"] or p["file"], p["entry"], p["stage"]) for p in programs.values()}

    print("Cg Toolkit examples: %d C/C++ sources, %d program-loading calls, %d programs "
          "(distinct (file, entry, stage)); %d distinct by file contents"
          % (nsources, calls, len(programs), len(distinct)))
    print("found: " + ", ".join("%s %d" % (s, per_stage[s]) for s in STAGES))
    print("effects: %d .cgfx files (%d C sources call cgCreateEffectFromFile); not compiled, "
          "outside this measure" % (len(effects), len(effect_loaders)))
    if definitions:
        print("not calls: %d definitions of the loaders (%s)" % (
            len(definitions), ", ".join(sorted({d.rsplit(":", 1)[0] for d in definitions}))))
    for where, why in unresolved:
        print("unresolved call %s: %s" % (where, why))
    print("%d .cg files no C source loads:" % len(unloaded))
    for rel, by in unloaded:
        print("  %s%s" % (rel, " (#included by %s)" % ", ".join(by) if by else ""))
    runtime = [p for p in programs.values() if any(a.startswith("(run time") for a in p["dropped_args"])]
    if runtime:
        print("%d programs take compiler options chosen at run time (cgD3D*GetOptimalOptions); "
              "none passed" % len(runtime))
    for p in programs.values():
        if p["args"]:
            print("arguments passed: %s:%s (%s): %s" % (p["file"], p["entry"], p["stage"],
                                                        " ".join(p["args"]).replace("@/", "")))
        literal = [a for a in p["dropped_args"] if not a.startswith("(run time")]
        if literal:
            print("arguments not passed: %s:%s (%s): %s" % (p["file"], p["entry"], p["stage"],
                                                            " ".join(literal)))

    tmp = None
    if opt.out:
        work = pathlib.Path(opt.out)
        work.mkdir(parents=True, exist_ok=True)
    else:
        tmp = tempfile.TemporaryDirectory(prefix="toolkit-coverage.")
        work = pathlib.Path(tmp.name)
    results = []
    for p in programs.values():
        ok, error = compile_program(p, root, cgc, spirv_val, work)
        results.append({"file": p["file"], "entry": p["entry"], "stage": p["stage"],
                        "profile": p["profile"], "ok": ok, "error": error,
                        "args": [a.replace("@/", "") for a in p["args"]],
                        "dropped_args": p["dropped_args"], "loaded_by": p["loaded_by"],
                        "error_line": p.get("error_line", "")})
    if tmp:
        tmp.cleanup()

    print()
    done = collections.Counter(r["stage"] for r in results if r["ok"])
    for s in STAGES:
        print("%s: %d of %d" % (s, done[s], per_stage[s]))
    vf = per_stage["vertex"] + per_stage["fragment"]
    vf_ok = done["vertex"] + done["fragment"]
    print("vertex+fragment: %d of %d (%.1f%%)" % (vf_ok, vf, 100.0 * vf_ok / vf if vf else 0))
    gt = sum(per_stage[s] for s in STAGES[2:])
    print("geometry+tessellation: %d of %d" % (sum(done[s] for s in STAGES[2:]), gt))
    print("all stages: %d of %d" % (sum(done.values()), len(results)))

    failures = sorted(r for r in (("%s:%s (%s): %s" % (r["file"], r["entry"], r["stage"], r["error"]))
                                  for r in results if not r["ok"]))
    print("\nfailures (%d):" % len(failures))
    for f in failures:
        print(f)

    for r in results:
        line = r.pop("error_line")
        r["cause"] = cause(r["error"], line) if not r["ok"] else ""
        r["feature"] = (feature(line) or code_cause(r["error"])) if not r["ok"] else ""
    for title, key in (("causes", "cause"), ("by feature", "feature")):
        groups = collections.defaultdict(list)
        for r in results:
            if not r["ok"]:
                groups[r[key]].append(r)
        print("\n%s:" % title)
        for c, rs in sorted(groups.items(), key=lambda kv: (-len(kv[1]), kv[0])):
            vfn = sum(1 for r in rs if r["stage"] in ("vertex", "fragment"))
            print("%s: %d%s" % (c, len(rs), "" if vfn == len(rs) else " (%d vertex/fragment)" % vfn))

    if opt.json:
        pathlib.Path(opt.json).write_text(json.dumps(results, indent=1) + "\n")


if __name__ == "__main__":
    main()
