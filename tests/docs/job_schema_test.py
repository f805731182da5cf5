#!/usr/bin/env python3
"""docs/job.schema.json against every job of the repository, and against cgvk-run.

  job_schema_test.py --source-dir DIR [--cgvk-run PATH --work DIR]

1. The schema is a valid draft 2020-12 schema.
2. Every job the repository holds conforms: the *.job.json files under
   samples/ and tests/, the `// JOB:` lines of the conformance tests (a
   vertex job for %exec and the peer runners, a rendering job for %render)
   and of the docs' code blocks, and docs/jobs.md's ```json examples, each
   tagged `<!-- job: vertex -->`, `<!-- job: render -->` or
   `<!-- job: invalid -->` on the line before it.
3. docs/jobs.md's table of keys names the schema's keys: those of a vertex
   run (`both`) are #/$defs/vertexJob's, all of them #/$defs/renderJob's.
4. Every job of invalid_jobs.json, and every invalid example of
   docs/jobs.md (as a vertex job), is rejected by the schema; with
   --cgvk-run each of invalid_jobs.json is rejected by cgvk-run too (status
   2, its message naming what the entry says), so the schema and the reader
   agree on what is not a job. The programs are job_probe.cg's; a job is
   read before any device work, so no device is needed.
5. With --cgvk-run, cgvk-run runs probe_vertex.job.json and draws
   probe_render.job.json with those programs (on the device): jobs that
   use every key of the schema, so that the reader takes each.
"""
import argparse
import glob
import json
import os
import re
import subprocess
import sys

import jsonschema

HERE = os.path.dirname(os.path.abspath(__file__))

# Where jobs live and which kind each is: (glob under the source folder, kind).
# A *.job.json anywhere under tests/ is at least a job of some kind.
JOB_FILES = [
    ('samples/**/*.job.json', 'vertexJob'),
    ('tests/fuzz/seeds/*.job.json', 'vertexJob'),
    ('tests/render/**/*.job.json', 'renderJob'),
    ('tests/docs/probe_vertex.job.json', 'vertexJob'),
    ('tests/docs/probe_render.job.json', 'renderJob'),
    ('tests/**/*.job.json', None),
]

# `// JOB:` lines as tests/conformance/run_exec.py and run_render.py read them.
JOB_LINE = re.compile(r'^\s*//\s*JOB:\s?(.*)$')
RUN_LINE = re.compile(r'^\s*//\s*RUN:(.*)$')
DOC_TAG = re.compile(r'^<!-- job: (vertex|render|invalid) -->$')


def kind_of(run_text):
    return 'renderJob' if '%render' in run_text else 'vertexJob'


def comment_jobs(lines):
    """The job of a test's or a code block's comment lines (JOB lines concatenated), and
    its kind from the RUN lines; None when there are no JOB lines."""
    job_text, run_text = [], ''
    for line in lines:
        m = JOB_LINE.match(line)
        if m:
            job_text.append(m.group(1).rstrip())
        m = RUN_LINE.match(line)
        if m:
            run_text += m.group(1)
    if not job_text:
        return None
    return json.loads(' '.join(job_text)), kind_of(run_text)


def code_blocks(path):
    """(first line number, info string, lines, line before the fence) of each fenced block."""
    with open(path, encoding='utf-8') as f:
        lines = f.read().split('\n')
    i = 0
    while i < len(lines):
        m = re.match(r'^```(\S*)', lines[i])
        if m:
            start, info = i, m.group(1)
            i += 1
            body = []
            while i < len(lines) and not lines[i].startswith('```'):
                body.append(lines[i])
                i += 1
            yield start + 1, info, body, lines[start - 1] if start else ''
        i += 1


def examples(src):
    """(where, kind, job) of every valid job; (where, entry) of every invalid one."""
    valid, invalid, seen = [], [], set()
    for pattern, kind in JOB_FILES:
        for path in sorted(glob.glob(os.path.join(src, pattern), recursive=True)):
            rel = os.path.relpath(path, src)
            if rel in seen:
                continue
            seen.add(rel)
            with open(path, encoding='utf-8') as f:
                valid.append((rel, kind, json.load(f)))
    for path in sorted(glob.glob(os.path.join(src, 'tests/conformance/**/*.cg'), recursive=True)):
        with open(path, encoding='utf-8') as f:
            found = comment_jobs(f)
        if found:
            valid.append((os.path.relpath(path, src), found[1], found[0]))
    docs = sorted(glob.glob(os.path.join(src, 'docs/*.md'))) + [os.path.join(src, 'README.md')]
    for path in docs:
        rel = os.path.relpath(path, src)
        for line, info, body, before in code_blocks(path):
            where = '%s:%d' % (rel, line)
            found = comment_jobs(body)
            if found:
                valid.append((where, found[1], found[0]))
            if rel != os.path.join('docs', 'jobs.md') or info != 'json':
                continue
            tag = DOC_TAG.match(before)
            if not tag:
                raise SystemExit('%s: a ```json block of docs/jobs.md needs <!-- job: vertex|render|invalid --> '
                                 'on the line before it' % where)
            job = json.loads('\n'.join(body))
            if tag.group(1) == 'invalid':
                invalid.append((where, {'kind': 'vertexJob', 'job': job, 'schema-only': True}))
            else:
                valid.append((where, tag.group(1) + 'Job', job))
    with open(os.path.join(HERE, 'invalid_jobs.json'), encoding='utf-8') as f:
        for i, entry in enumerate(json.load(f)):
            invalid.append(('invalid_jobs.json[%d] (%s)' % (i, entry['why']), entry))
    return valid, invalid


def documented_keys(src):
    """{key: runs} of the table of keys in docs/jobs.md (rows `| `key` | both|rendering | ...`)."""
    keys = {}
    with open(os.path.join(src, 'docs', 'jobs.md'), encoding='utf-8') as f:
        for line in f:
            m = re.match(r'^\| `(\w+)` \| (both|rendering) \|', line)
            if m:
                keys[m.group(1)] = m.group(2)
    return keys


def validator(schema, kind):
    """The root schema, or one of its $defs, with the root's $defs in reach."""
    if kind is None:
        return jsonschema.Draft202012Validator(schema)
    sub = dict(schema['$defs'][kind])
    sub['$defs'] = schema['$defs']
    return jsonschema.Draft202012Validator(sub)


def probe_command(cgvk_run, work, kind, job_path):
    """cgvk-run with job_probe.cg's programs on `job_path`: a vertex run or a draw."""
    probe = os.path.join(HERE, 'job_probe.cg')
    cmd = [cgvk_run, probe, '-entry', 'probeV', '--job', job_path]
    if kind == 'renderJob':
        cmd += ['--fragment', probe, '-fentry', 'probeF', '--png', os.path.join(work, 'out.png'), '--size', '4x4']
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120)


def run_cgvk(cgvk_run, work, where, entry):
    """cgvk-run's verdict on an invalid job: None when it rejects it as the entry says."""
    job_path = os.path.join(work, 'job.json')
    with open(job_path, 'w', encoding='utf-8') as f:
        json.dump(entry['job'], f)
    proc = probe_command(cgvk_run, work, entry['kind'], job_path)
    message = entry.get('cgvk-run')
    if proc.returncode != 2:
        return 'cgvk-run exits %d, not 2:\n%s%s' % (proc.returncode, proc.stdout, proc.stderr)
    if message and message not in proc.stderr:
        return 'cgvk-run rejects it for another reason (expected "%s"):\n%s' % (message, proc.stderr)
    return None


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('--source-dir', required=True)
    parser.add_argument('--cgvk-run')
    parser.add_argument('--work')
    args = parser.parse_args()
    src = os.path.abspath(args.source_dir)
    with open(os.path.join(src, 'docs', 'job.schema.json'), encoding='utf-8') as f:
        schema = json.load(f)
    jsonschema.Draft202012Validator.check_schema(schema)

    valid, invalid = examples(src)
    failures = []
    counts = {}
    for where, kind, job in valid:
        for k in {None, kind}:
            errors = sorted(validator(schema, k).iter_errors(job), key=lambda e: list(e.path))
            if errors:
                e = errors[0]
                failures.append('%s is not a %s: %s at %s' % (where, k or 'job', e.message,
                                                              '/'.join(map(str, e.path)) or 'the top'))
        counts[kind or 'job'] = counts.get(kind or 'job', 0) + 1

    keys = documented_keys(src)
    for kind, runs in (('vertexJob', {'both'}), ('renderJob', {'both', 'rendering'})):
        table = sorted(k for k, r in keys.items() if r in runs)
        defined = sorted(schema['$defs'][kind]['properties'])
        if table != defined:
            failures.append('docs/jobs.md lists %s for a %s, the schema %s' % (table, kind, defined))

    if args.cgvk_run:
        os.makedirs(args.work, exist_ok=True)
    for where, entry in invalid:
        if validator(schema, entry['kind']).is_valid(entry['job']):
            failures.append('%s: the schema accepts it as a %s' % (where, entry['kind']))
        if args.cgvk_run and not entry.get('schema-only'):
            problem = run_cgvk(args.cgvk_run, args.work, where, entry)
            if problem:
                failures.append('%s: %s' % (where, problem))

    if args.cgvk_run:
        used = set()
        for kind, name in (('vertexJob', 'probe_vertex.job.json'), ('renderJob', 'probe_render.job.json')):
            path = os.path.join(HERE, name)
            with open(path, encoding='utf-8') as f:
                used |= set(json.load(f))
            proc = probe_command(args.cgvk_run, args.work, kind, path)
            if proc.returncode != 0:
                failures.append('cgvk-run refuses %s (%d):\n%s' % (name, proc.returncode, proc.stderr))
        unused = sorted(set(schema['$defs']['renderJob']['properties']) - used)
        if unused:
            failures.append('the probe jobs leave out the keys %s, so cgvk-run is not seen to take them' % unused)

    for f in failures:
        print('FAIL ' + f)
    print('%s valid jobs (%s), %d invalid ones%s: %s' %
          (len(valid), ', '.join('%d %s' % (n, k) for k, n in sorted(counts.items())), len(invalid),
           ' (with cgvk-run)' if args.cgvk_run else '', '%d failures' % len(failures) if failures else 'ok'))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
