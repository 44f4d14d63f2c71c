#!/usr/bin/env python3
"""Chooses what scripts/check-style.sh hands to clang-tidy's naming check.

A clang-tidy run costs seconds per translation unit (parsing Eigen, OpenCV and GoogleTest, and
the check's walk over all their declarations), so the check parses only what it needs:

* every header once, through one generated unit per group of headers that share the compile
  flags of their nearest source, which includes all the headers of the group;
* each source that defines a type (its members need the parser) or declares something at
  namespace scope that the text scan below does not clear: a function whose name is not
  camelBack, a constexpr variable without the k prefix, a namespace that is not lower_case;
  such sources go to clang-tidy grouped as the unity build batches them (UNITY_DIR).

The sources left out declare only camelBack functions and define what their headers declare,
which the header units check.

With VFD_STYLE_ONLY naming a file that lists paths (relative to ROOT, one per line), only the
listed sources that need the parser and the header groups holding a listed header are chosen:
the integrator's landing checks what a change touched, CI checks everything.

usage: style_units.py ROOT BUILD_DIR UNITS_DIR [UNITY_DIR]   (writes UNITS_DIR/compile_commands.json)
"""
import json
import os
import re
import subprocess
import sys

LITERAL_OR_COMMENT = re.compile(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'', re.S)
RECORD = re.compile(r'\b(?:struct|class|union|enum)\b(?:\s+(?:class|struct))?(?:\s+alignas\([^)]*\))?'
                    r'(?:\s+\w+)?(?:\s+final)?\s*(?::[^;{()]*)?\{')
CONSTEXPR = re.compile(r'\bconstexpr\s+(?:(?:static|inline|const)\s+)*[\w:<>,\s]+?[\s*&](\w+)\s*(?:=|\{|\[)')
NAMESPACE = re.compile(r'\bnamespace\s+(\w+)')
# A declaration at column 0 (clang-format does not indent namespaces): the name before the
# first parenthesis of a line that is not a statement.
FUNCTION = re.compile(r'^(?!(?:return|else|case|using|typedef|namespace|template|static_assert|if|for|'
                      r'while|switch|do|delete|new)\b)([A-Za-z_~][^;{}()=]*?)(~?[A-Za-z_]\w*)\s*\(', re.M)
CAMEL_BACK = re.compile(r'^[a-z][a-zA-Z0-9]*$|^BM_[A-Za-z0-9_]+$')  # BM_: Google Benchmark's


def blank(match):
    """A comment or literal replaced by spaces, keeping its line breaks."""
    return re.sub(r'[^\n]', ' ', match.group(0))


def reasons(text):
    """Why a source needs the parser (empty when the text scan clears it)."""
    t = LITERAL_OR_COMMENT.sub(blank, text)
    found = []
    if RECORD.search(t):
        found.append('defines a type')
    for m in CONSTEXPR.finditer(t):
        if not re.match(r'^k[A-Z][A-Za-z0-9]*$', m.group(1)):
            found.append('constexpr ' + m.group(1))
    for m in NAMESPACE.finditer(t):
        if not re.match(r'^[a-z][a-z0-9_]*$', m.group(1)):
            found.append('namespace ' + m.group(1))
    for m in FUNCTION.finditer(t):
        before, name = m.group(1), m.group(2)
        if name in ('operator', 'main') or re.match(r'^[A-Z0-9_]+$', name):  # macros: TEST(...)
            continue
        owner = re.search(r'(\w+)(?:<[^<>]*>)?::~?$', before)
        if owner and owner.group(1) == name.lstrip('~'):  # constructor or destructor
            continue
        if not CAMEL_BACK.match(name):
            found.append('function ' + name)
    return found


def split_flags(args):
    """A compile command's include folders (as (flag, folder) pairs), its definitions
    ({name: '=value' or ''}) and the rest of its arguments, in order."""
    paths, defines, rest = [], {}, []
    i = 0
    while i < len(args):
        a = args[i]
        if a in ('-I', '-isystem', '-iquote') and i + 1 < len(args):
            paths.append((a, args[i + 1]))
            i += 2
            continue
        if a.startswith('-I'):
            paths.append(('-I', a[2:]))
        elif a.startswith('-D'):
            name, eq, value = a[2:].partition('=')
            defines[name] = eq + value
        else:
            rest.append(a)
        i += 1
    return paths, defines, rest


def main(root, build, units, unity=None):
    db = json.load(open(os.path.join(build, 'compile_commands.json')))
    project = [e for e in db if e['file'].startswith(root + '/')]
    headers = subprocess.run(['git', 'ls-files', '*.hpp', '*.h'], capture_output=True, text=True,
                             cwd=root, check=True).stdout.split()
    only = None
    if os.environ.get('VFD_STYLE_ONLY'):
        only = {line.strip() for line in open(os.environ['VFD_STYLE_ONLY']) if line.strip()}
    chosen = [e for e in project if (only is None or os.path.relpath(e['file'], root) in only)
              and reasons(open(e['file'], errors='replace').read())]

    def nearest(header):
        h = os.path.join(root, header)
        return max(project, key=lambda e: (len(os.path.commonpath([h, e['file']])), e['file']))

    def arguments(e):
        return e.get('arguments') or e['command'].split()

    def flags(e):  # the compile command without its source and output
        return ' '.join(a for a in arguments(e) if a != e['file'] and not a.endswith('.o'))

    # The sources that need the parser, grouped as the unity build batches them (UNITY_DIR: a
    # tree configured with VFD_UNITY=ON; its Unity/unity_*_cxx.cxx files list each batch): those
    # sources compile together in CI's build, and a group parses the third-party headers once
    # instead of once per source (they are most of a unit's seconds). Without UNITY_DIR, one
    # unit per source.
    unity_batch = {}
    if unity:
        for dirpath, _, names in os.walk(unity):
            for name in names:
                if re.match(r'unity_\d+_cxx\.cxx$', name) and os.path.basename(dirpath) == 'Unity':
                    batch = os.path.join(dirpath, name)
                    for member in re.findall(r'#include "([^"]+)"', open(batch).read()):
                        unity_batch[os.path.normpath(member)] = batch
    sources = len(chosen)
    batches = {}
    for e in chosen:
        batches.setdefault(unity_batch.get(os.path.normpath(e['file']), e['file']), []).append(e)
    # Only the modules' and the app's code merges (below): test, fuzz, script and benchmark
    # programs may reuse a name another one has.
    def mergeable(members):
        return not any(h.startswith(('tests/', 'fuzz/', 'scripts/', 'bench/')) for h in members)

    chosen = []
    members_of = {}  # a batch unit's sources
    for key, members in sorted(batches.items()):
        for j in range(0, len(members), 16):  # CMakeLists.txt's CMAKE_UNITY_BUILD_BATCH_SIZE
            part = members[j:j + 16]
            if len(part) == 1:
                chosen.append(part[0])
                continue
            e = part[0]
            unit = os.path.join(os.path.abspath(units), 'sources_%03d.cpp' % len(chosen))
            with open(unit, 'w') as f:
                f.write(''.join('#include "%s"\n' % m['file'] for m in part))
            chosen.append({'directory': e['directory'], 'file': unit,
                           'command': ' '.join(unit if a == e['file'] else a for a in arguments(e))})
            members_of[unit] = [m['file'] for m in part]

    # The program's own batches (every module, plugin and the app) merged into one unit: they are
    # one program in one namespace, and each batch parses the same third-party headers (measured,
    # clang-tidy 14: 44 sources in 20 units 88 CPU-s, as one unit 14 s). Test, benchmark and fuzz
    # programs keep their units: each reuses names another has (main, fixtures, test names). Two
    # targets' private names may still clash (the unity build only keeps a target's own sources
    # apart); then the merged unit does not compile and check-style.sh checks the batches it was
    # made of one by one (UNITS_DIR/fallback.json lists them).
    program = [u for u in chosen
               if mergeable([os.path.relpath(f, root) for f in members_of.get(u['file'], [u['file']])])]
    fallback = {}
    if len(program) > 1:
        e = program[0]
        paths, defines, rest = split_flags(arguments(e))
        kept = [e]
        for u in program[1:]:
            p, d, _ = split_flags(arguments(u))
            if any(defines.get(name, value) != value for name, value in d.items()):
                continue  # a macro defined differently: that batch keeps its unit
            paths += [x for x in p if x not in paths]
            defines.update(d)
            kept.append(u)
        if len(kept) > 1:
            unit = os.path.join(os.path.abspath(units), 'program_sources.cpp')
            with open(unit, 'w') as f:
                f.write(''.join('#include "%s"\n' % m
                                for u in kept for m in members_of.get(u['file'], [u['file']])))
            union = [a for pair in paths for a in pair] + \
                    ['-D' + n + v for n, v in sorted(defines.items())]
            rest = [unit if a == e['file'] else a for a in rest]
            chosen = [{'directory': e['directory'], 'file': unit,
                       'command': ' '.join(rest[:1] + union + rest[1:])}] + \
                     [u for u in chosen if not any(u is k for k in kept)]
            fallback[unit] = kept
    json.dump(fallback, open(os.path.join(units, 'fallback.json'), 'w'), indent=1)

    groups, first = {}, {}
    for header in headers:
        e = nearest(header)
        first.setdefault(flags(e), e)
        groups.setdefault(flags(e), []).append(header)
    if only is not None:
        groups = {k: m for k, m in groups.items() if any(h in only for h in m)}
    # The groups merged into as few units as their flags allow: a unit with the union of its
    # groups' include folders and definitions parses the third-party headers once instead of once
    # per group. Only the modules' and the app's headers merge: they share one namespace in one
    # program, while each test program (and the fuzz and sanitizer helpers) may reuse a name
    # another one has. A group that defines a macro differently from every unit so far starts a
    # unit of its own.
    merged = []
    for key, members in sorted(groups.items()):
        e = first[key]
        paths, defines, rest = split_flags(arguments(e))
        for unit in merged if mergeable(members) else []:
            if unit['mergeable'] and \
                    all(unit['defines'].get(name, value) == value for name, value in defines.items()):
                unit['paths'] += [p for p in paths if p not in unit['paths']]
                unit['defines'].update(defines)
                unit['headers'] += members
                break
        else:
            merged.append({'entry': e, 'rest': rest, 'paths': list(paths), 'defines': dict(defines),
                           'headers': list(members), 'mergeable': mergeable(members)})
    for i, unit in enumerate(merged):
        e = unit['entry']
        path = os.path.join(os.path.abspath(units), 'headers_%02d.cpp' % i)
        with open(path, 'w') as f:
            f.write(''.join('#include "%s"\n' % os.path.join(root, h) for h in sorted(unit['headers'])))
        flags = [a for pair in unit['paths'] for a in pair] + \
                ['-D' + n + v for n, v in sorted(unit['defines'].items())]
        rest = [path if a == e['file'] else a for a in unit['rest']]
        chosen.append({'directory': e['directory'], 'file': path,
                       'command': ' '.join(rest[:1] + flags + rest[1:])})
    json.dump(chosen, open(os.path.join(units, 'compile_commands.json'), 'w'), indent=1)
    print(sources, len(merged), len(project))


if __name__ == '__main__':
    main(*sys.argv[1:])
