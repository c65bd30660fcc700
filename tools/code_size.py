#!/usr/bin/env python3
"""Source files over a line limit and functions over a length limit, in the C++ of core/,
render/ and app/ (the house style: ~700 lines a file, 120 a function; docs/design.md).
  tools/code_size.py [--files N] [--functions N] [PATH...]
Prints one line per offender and exits 1 if there is any. A function is found from its
header line (a line ending in `{` whose text before it has a parameter list and is not a
control statement) to its matching brace; strings, characters and comments are skipped."""
import argparse, os, re, sys

CONTROL = re.compile(r'^\s*(if|for|while|switch|do|else|try|catch|namespace|struct|class|enum|union|extern)\b')

def code_only(line, state):
    """The line without comments and literals; state carries /* */ across lines."""
    out, i, n = [], 0, len(line)
    while i < n:
        if state['block']:
            j = line.find('*/', i)
            if j < 0: return ''.join(out)
            state['block'] = False; i = j + 2; continue
        c = line[i]
        if line.startswith('//', i): break
        if line.startswith('/*', i): state['block'] = True; i += 2; continue
        if c in '"\'':
            q = c; i += 1
            while i < n and line[i] != q:
                i += 2 if line[i] == '\\' else 1
            i += 1; out.append(q + q); continue
        out.append(c); i += 1
    return ''.join(out)

def functions(path):
    lines = open(path, encoding='utf-8').read().split('\n')
    state = {'block': False}
    code = [code_only(l, state) for l in lines]
    found = []
    for i, c in enumerate(code):
        s = c.rstrip()
        if not s.endswith('{') or CONTROL.match(s) or '=' in s.split('(')[0]: continue
        # the header: this line and the lines before it back to a blank, ';', '}' or '{'
        header, k = s, i
        while '(' not in header and k > 0 and code[k - 1].strip() and code[k - 1].rstrip()[-1:] not in ';{}':
            k -= 1; header = code[k] + header
        if '(' not in header or re.search(r'\[[^\]]*\]\s*\(', header): continue  # lambdas
        depth, j = 0, i
        while j < len(code):
            depth += code[j].count('{') - code[j].count('}')
            if depth <= 0: break
            j += 1
        name = re.findall(r'([~\w:]+)\s*\(', header)
        found.append((j - k + 1, k + 1, name[0] if name else '?'))
    return found

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--files', type=int, default=700)
    ap.add_argument('--functions', type=int, default=120)
    ap.add_argument('paths', nargs='*', default=['core', 'render', 'app'])
    a = ap.parse_args()
    bad = 0
    for root in a.paths:
        for d, _, fs in sorted(os.walk(root)):
            for f in sorted(fs):
                if not f.endswith(('.cpp', '.h')): continue
                p = os.path.join(d, f)
                n = sum(1 for _ in open(p, encoding='utf-8'))
                if n > a.files: print(f'{p}: {n} lines (limit {a.files})'); bad += 1
                for length, line, name in functions(p):
                    if length > a.functions:
                        print(f'{p}:{line}: {name} is {length} lines (limit {a.functions})'); bad += 1
    sys.exit(1 if bad else 0)

main()
