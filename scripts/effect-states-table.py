#!/usr/bin/env python3
"""The state table of docs/effects.md, from grammar/effect_states.def.

Prints, for every pass and sampler state, what cgVK does with it (the
table's Vulkan column): the pipeline or sampler field a mapped state sets,
and why a state is ignored or refused. With --check DOC it instead fails
(exit 1) when DOC does not hold the printed text verbatim, so the manual
follows the table.
"""
import argparse
import collections
import pathlib
import re
import sys

ROW = re.compile(r'^(STATE|SAMPLER_STATE)\("([^"]+)", (\w+), \d+, \d+, (?:true|false), \w+, (\w+), "([^"]*)", "([^"]*)"\)$')


def rows(def_path):
    for line in pathlib.Path(def_path).read_text().splitlines():
        m = ROW.match(line)
        if m:
            yield m.groups()


def table(def_path):
    out = []
    by = collections.defaultdict(list)
    for macro, name, kind, vulkan, how, accepted in rows(def_path):
        by[(macro, vulkan)].append((name, how, accepted))
    out.append('| pass state | Vulkan pipeline field it sets |')
    out.append('|---|---|')
    for name, how, _ in by[('STATE', 'Mapped')]:
        out.append(f'| `{name}` | {how} |')
    out.append('')
    for vulkan, head in (('Binding', 'says which texture a unit holds'), ('Ignored', 'changes nothing in the picture'),
                         ('Refused', 'Vulkan cannot express it: cgValidateTechnique fails')):
        groups = collections.OrderedDict()
        for name, how, accepted in by[('STATE', vulkan)]:
            groups.setdefault(how, []).append((name, accepted))
        out.append(f'| pass states {vulkan.lower()} ({head}) | why |')
        out.append('|---|---|')
        for how, names in groups.items():
            listed = ', '.join(f'`{n}`' + (f' (except `{a}`)' if a else '') for n, a in names)
            out.append(f'| {listed} | {how} |')
        out.append('')
    out.append('| sampler state | Vulkan sampler |')
    out.append('|---|---|')
    for vulkan in ('Sampler', 'Binding', 'Ignored'):
        for name, how, _ in by[('SAMPLER_STATE', vulkan)]:
            out.append(f'| `{name}` ({vulkan.lower()}) | {how} |')
    return '\n'.join(out) + '\n'


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--def', dest='def_path', default=str(pathlib.Path(__file__).parent.parent / 'grammar/effect_states.def'))
    parser.add_argument('--check', metavar='DOC')
    args = parser.parse_args()
    text = table(args.def_path)
    if args.check:
        if text not in pathlib.Path(args.check).read_text():
            print(f'{args.check} does not hold the state table of {args.def_path}; regenerate it with {sys.argv[0]}',
                  file=sys.stderr)
            return 1
        return 0
    sys.stdout.write(text)
    return 0


if __name__ == '__main__':
    sys.exit(main())
