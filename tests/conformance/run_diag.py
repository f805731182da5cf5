#!/usr/bin/env python3
"""run_diag.py: checks a diagnostics test of the conformance suite.

    run_diag.py --cgc PATH TEST.cg [cgc options: -entry NAME -profile spirvf ...]

Compiles TEST.cg with `cgc -fdiagnostics-format=json` and compares the
diagnostics with the expectations written in the test, under the offending
line. Two spellings:

    float y = x + 1;
    //        ^ error C1008: undefined variable 'x'

  a caret line: the `^` stands under the column the diagnostic must point at,
  on the nearest line above that is not itself a caret line; then the
  severity (error, warning), the code, and optionally `:` and text the
  message must contain;

    // expected-error@-1 C1008 {{undefined variable 'x'}}
    // expected-warning@+2:7 C7011
    // expected-error@inc.h:3 C1008

  clang-verify style: a line offset from the comment (or FILE:LINE for a
  diagnostic in another file), an optional :COLUMN, the code, and optionally
  the message text in {{ }}.

A test without expectations must say `// expected-no-diagnostics`. Every
diagnostic cgc gives must be expected (notes aside) and every expectation
met; with an error expected cgc must exit non-zero and write no program,
without one it must exit 0 and write one.
"""
import json
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from runner_args import tool_and_test  # noqa: E402

CARET = re.compile(r'^(\s*//\s*)(\^)\s*(error|warning)\s+([A-Z]+[0-9]+)\s*(?::\s*(.*?))?\s*$')
VERIFY = re.compile(r'//\s*expected-(error|warning)@(?:([-+]\d+)|([^:\s]+):(\d+))(?::(\d+))?\s+([A-Z]+[0-9]+)'
                    r'(?:\s+\{\{(.*)\}\})?\s*$')
NONE = re.compile(r'//\s*expected-no-diagnostics')


def expectations(path):
    base = os.path.basename(path)
    expects, none = [], False
    with open(path, encoding='utf-8') as f:
        lines = f.read().split('\n')
    last_code_line = None
    for i, text in enumerate(lines, 1):
        if NONE.search(text):
            none = True
        m = CARET.match(text)
        if m:
            if last_code_line is None:
                raise SystemExit('%s:%d: a caret line with no line above it' % (path, i))
            expects.append({'file': base, 'line': last_code_line, 'column': len(m.group(1)) + 1,
                            'severity': m.group(3), 'code': m.group(4), 'text': m.group(5) or '', 'at': i})
            continue
        m = VERIFY.search(text)
        if m:
            if m.group(2) is not None:
                file, line = base, i + int(m.group(2))
            else:
                file, line = m.group(3), int(m.group(4))
            expects.append({'file': file, 'line': line, 'column': int(m.group(5)) if m.group(5) else None,
                            'severity': m.group(1), 'code': m.group(6), 'text': m.group(7) or '', 'at': i})
            continue
        last_code_line = i
    return expects, none


def main(argv):
    args = tool_and_test(argv, '--cgc', 'CGVK_CGC', 'run_diag.py --cgc PATH TEST.cg [cgc options]')
    if not args:
        return 2
    cgc, test, extra = args
    expects, none = expectations(test)
    if not expects and not none:
        sys.stderr.write('%s: no expectations; say // expected-no-diagnostics if none are wanted\n' % test)
        return 1
    if expects and none:
        sys.stderr.write('%s: expected-no-diagnostics with expectations\n' % test)
        return 1
    out_dir = tempfile.mkdtemp()
    out = os.path.join(out_dir, 'out.spv')
    proc = subprocess.run([cgc, '-fdiagnostics-format=json', '-o', out] + extra + [test],
                          capture_output=True, text=True)
    wrote = os.path.exists(out) and os.path.getsize(out) > 0
    if wrote:
        os.unlink(out)
    os.rmdir(out_dir)
    try:
        diags = json.loads(proc.stderr) if proc.stderr.strip() else []
    except json.JSONDecodeError as e:
        sys.stderr.write('%s: cgc wrote no JSON diagnostics (%s); stderr:\n%s\n' % (test, e, proc.stderr))
        return 1
    status = 0
    unmatched = list(diags)
    for x in expects:
        found = None
        for d in unmatched:
            if (os.path.basename(d.get('file', '')) == os.path.basename(x['file']) and d.get('line') == x['line']
                    and d.get('code') == x['code'] and d.get('severity') == x['severity']
                    and (x['column'] is None or d.get('column') == x['column'])
                    and x['text'] in d.get('message', '')):
                found = d
                break
        if found is None:
            status = 1
            sys.stderr.write('%s:%d: expected %s %s at %s:%d%s%s was not given\n' % (
                test, x['at'], x['severity'], x['code'], x['file'], x['line'],
                ':%d' % x['column'] if x['column'] else '', ' containing %r' % x['text'] if x['text'] else ''))
        else:
            unmatched.remove(found)
    for d in unmatched:
        status = 1
        sys.stderr.write('%s: unexpected %s %s at %s:%s:%s: %s\n' % (
            test, d.get('severity'), d.get('code'), d.get('file'), d.get('line'), d.get('column'), d.get('message')))
    want_error = any(x['severity'] == 'error' for x in expects)
    if want_error and (proc.returncode == 0 or wrote):
        status = 1
        sys.stderr.write('%s: an error was expected but cgc exited %d%s\n' % (
            test, proc.returncode, ' and wrote a program' if wrote else ''))
    if not want_error and (proc.returncode != 0 or not wrote):
        status = 1
        sys.stderr.write('%s: no error was expected but cgc exited %d%s\n' % (
            test, proc.returncode, '' if wrote else ' and wrote no program'))
    if status:
        sys.stderr.write('cgc said:\n%s\n' % json.dumps(diags, indent=1))
    return status


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
