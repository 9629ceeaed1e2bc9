#!/usr/bin/env python3
"""Names that two sources of one target both keep to themselves, in a unity build.

A unity build (CMAKE_UNITY_BUILD, as make run and make test configure) compiles
a target's sources together in batches, so two files' file-local helpers (in
`namespace {`, or `static`) meet in one translation unit. The same name twice is
a compile error at best, and at worst a silent overload that calls the other
file's helper. Namespace aliases count too, in any namespace but a test's
own: `namespace fs = boost::filesystem;` beside another file's
`namespace fs = std::filesystem;` is an error once a new source puts the two
in one batch. This check reads the batches CMake wrote and names every such
pair, for the whole target (a batch's members shift as files are added).

Usage: unity_clashes.py BUILD_DIR   (exit 1 and a list when there is a clash)

It reads declarations at column 0 (the project's style: namespaces are not
indented). Tests keep their names in `namespace GIG_TEST_LOCAL {`, which CMake
makes unique per file, so they are not file-local in this sense.
"""
import collections
import glob
import os
import re
import sys

DECLARATIONS = [
    # functions: [[attribute]] [static|inline|constexpr] type name(
    re.compile(r'^(?:template\s*<.*>\s*)?(?:\[\[\w+\]\]\s*)?(?:(?:static|inline|constexpr|const)\s+)*'
               r'[\w:<>,\*&]+(?:\s+[\w:<>,\*&]+)*?[\s\*&]+(\w+)\s*\((?!\s*\*)'),
    # constants and variables: [static] constexpr|const type name = | { | [
    re.compile(r'^(?:(?:static|inline)\s+)?(?:constexpr|const)\s+[\w:<>,\*\s]+?\b(\w+)\s*(?:=|\{|\[)'),
    re.compile(r'^(?:struct|class|enum class|enum|union)\s+(\w+)\b(?!\s*;)'),
    re.compile(r'^using\s+(\w+)\s*='),
    re.compile(r'^using\s+[\w:]+::(\w+)\s*;'),
]
NOT_NAMES = {'TEST', 'TEST_F', 'TEST_P', 'INSTANTIATE_TEST_SUITE_P', 'TYPED_TEST', 'main',
             'operator', 'if', 'for', 'while', 'return', 'switch'}


def file_local_names(path):
    """(name, how) for each file-local declaration; `how` is the using line for
    using-declarations and the alias for namespace aliases (the same one twice
    is legal), else the file."""
    found = set()
    try:
        lines = open(path, encoding='utf-8').read().split('\n')
    except OSError:
        return found
    anonymous = 0
    test_local = False
    for line in lines:
        if re.match(r'^namespace\s+GIG_TEST_LOCAL\s*\{', line):
            test_local = True
        elif re.match(r'^\}\s*//\s*namespace\s+GIG_TEST_LOCAL\b', line):
            test_local = False
        # A namespace alias in a source is meant for that file, in whatever
        # namespace but a test's own: the same alias twice is legal, two
        # targets are a clash.
        alias = re.match(r'^namespace\s+(\w+)\s*=\s*([\w:]+)\s*;', line)
        if alias and not test_local:
            found.add((alias.group(1), 'namespace %s = %s' % (alias.group(1), alias.group(2))))
            continue
        if alias:
            continue
        if re.match(r'^namespace\s*\{', line):
            anonymous += 1
            continue
        if anonymous and re.match(r'^\}\s*//\s*namespace\s*$', line):
            anonymous -= 1
            continue
        if not line[:1].strip() or line.startswith(('//', '#', '}')):
            continue
        if not (anonymous or line.startswith(('static ', 'using '))):
            continue
        for pattern in DECLARATIONS:
            m = pattern.match(line)
            if m and m.group(1) not in NOT_NAMES:
                found.add((m.group(1), line.strip() if line.startswith('using ') else path))
                break
    return found


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().split('\n\n')[2], file=sys.stderr)
        return 2
    build = sys.argv[1]
    sources_of = collections.defaultdict(list)
    for batch in sorted(glob.glob(os.path.join(build, '**/Unity/unity_*.cxx'), recursive=True)):
        target = os.path.dirname(os.path.dirname(batch))
        with open(batch, encoding='utf-8') as f:
            sources_of[target] += re.findall(r'#include "([^"]+)"', f.read())
    source_root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    clashes = []
    for target, sources in sorted(sources_of.items()):
        where = collections.defaultdict(list)
        for source in sources:
            for name, how in file_local_names(source):
                where[name].append((os.path.relpath(source, source_root), how))
        for name, entries in sorted(where.items()):
            if len(entries) > 1 and len({how for _, how in entries}) > 1:
                target_name = os.path.basename(target).removesuffix('.dir')
                clashes.append(f'  {target_name}: {name} in ' + ', '.join(f for f, _ in entries))
    if clashes:
        print('unity build: sources of one target keep the same file-local name (rename one, or '
              'share it from a header; tests: use namespace GIG_TEST_LOCAL):', file=sys.stderr)
        print('\n'.join(clashes), file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
