#!/usr/bin/python3
"""The table and the plot of tests/benchmarks/aircraftBenchmark.sh.

    aircraftBenchmarkReport.py ROOT OUT

ROOT (build/benchmarks/aircraftBenchmark) holds `settings` (key value lines)
and `runs` (tab separated: scale meshDir method np status log note), written
by the script; the logs are moveMeshTimed's (its last line "moveMeshTimed:
key value ...") and rbfQuaternion's lines in it.  Writes
OUT/aircraftBenchmark.md and OUT/aircraftBenchmark.png.
"""

import os
import re
import sys

ROOT, OUT = sys.argv[1:3]

LABEL = {
    'floor': 'floor (solidBody, whole mesh)',
    'laplacian': 'displacementLaplacian',
    'laplacianConverged': 'displacementLaplacian converged',
    'rbfDense': 'rbf dense',
    'rbfReduced': 'rbf reduced',
    'rbfSparse': 'rbf sparse',
    'rigidReduced': 'rigidMotionRbf reduced',
    'rigidReducedC0': 'rigidMotionRbf reduced, Wendland C0',
}


def read_settings():
    s = {}
    for line in open(os.path.join(ROOT, 'settings')):
        k, _, v = line.rstrip('\n').partition(' ')
        s[k] = v
    return s


def fatal(txt):
    """The first lines of a FOAM FATAL message, or the last line"""
    m = re.search(r'--> FOAM FATAL.*?\n(.*?)\n\s*\n', txt, re.S)
    if m:
        return ' '.join(m.group(1).split())[:160]
    lines = [l for l in txt.splitlines() if l.strip()]
    return lines[-1][:160] if lines else 'no output'


def parse(log):
    r = {}
    txt = open(log, errors='replace').read() if os.path.isfile(log) else ''
    m = re.search(r'^moveMeshTimed: (.*?) stepTimes \((.*)\)$', txt, re.M)
    if m:
        kv = m.group(1).split()
        for k, v in zip(kv[::2], kv[1::2]):
            try:
                r[k] = float(v)
            except ValueError:
                r[k] = v
        r['stepTimes'] = [float(t) for t in m.group(2).split()]
    else:
        r['error'] = fatal(txt)
    m = re.search(r'rbfQuaternion: set-up: (\d+) centres.*?'
                  r'(?:solver (.*?), condition estimate ([^,]*)|'
                  r'(data reduction))', txt)
    if m:
        if m.group(2):
            r['centres'] = '%s, %s, cond. %s' % (m.group(1), m.group(2),
                                                 m.group(3))
        else:
            sel = re.search(r'data reduction at time \S+: selected (\d+) of'
                            r' (\d+) centres', txt)
            r['centres'] = ('%s of %s' % sel.groups()) if sel \
                else '%s (reduced)' % m.group(1)
    if 'GAMG' in txt:
        its = [int(i) for i in re.findall(
            r'cellDisplacementx.*No Iterations (\d+)', txt)]
        if its:
            r['centres'] = 'GAMG, %d V-cycles/step' % max(its)
    return r


def g(x, d=3):
    if x is None:
        return '-'
    if x == 0:
        return '0'
    return '%.*g' % (d, x)


settings = read_settings()
runs = []
for line in open(os.path.join(ROOT, 'runs')):
    f = line.rstrip('\n').split('\t')
    if len(f) < 7:
        continue
    scale, mesh, method, np_, status, log, note = f[:7]
    run = dict(scale=scale, meshDir=mesh, method=method, np=np_,
               status=status, log=log, note=note)
    if status in ('ok', 'failed', 'timeout') and log != '-':
        run.update(parse(log))
    if (status == 'ok' and run.get('mesh') == 'invalid'
            and not method.startswith('critical_')):
        run['note'] = 'invalid mesh after the last step'
    runs.append(run)

meshes = {}
for r in runs:
    if r['meshDir'] not in ('-', '') and r['scale'] not in meshes:
        info = os.path.join(r['meshDir'], 'meshInfo')
        if os.path.isfile(info):
            c, p, a, o = map(int, open(info).read().split())
            meshes[r['scale']] = dict(cells=c, points=p, boundary=a + o,
                                      aircraft=a)

sizes = settings.get('sizes', '').split()
nps = settings.get('np', '').split()
methods = settings.get('methods', '').split()
steps = settings.get('steps', '?')


def find(scale, method, np_):
    for r in runs:
        if (r['scale'], r['method'], r['np']) == (scale, method, np_):
            return r
    return None


def med(scale, method, np_):
    r = find(scale, method, np_)
    return r.get('median') if r and r['status'] == 'ok' else None


def ratio(a, b):
    return a/b if a is not None and b else None


md = []
w = md.append
w('# Aircraft mesh-motion benchmark')
w('')
w('Cost of moving the aircraft tutorial\'s mesh (`tutorials/aircraft`: '
  'tetrahedra in a sphere of radius 40, the aircraft pitching nose up '
  '1 degree per time step about y) with rbfQuaternion, OpenFOAM\'s '
  '`displacementLaplacian` and the *floor*: a solid-body rotation of the '
  'whole mesh (`motionSolver solidBody`), i.e. what any motion costs '
  '(new points, mesh geometry update).  Made by '
  '`tests/benchmarks/aircraftBenchmark.sh`; every run of the table was '
  'made in the same invocation, side by side.')
w('')
w('| | |')
w('|---|---|')
for k, label in (('command', 'command'), ('date', 'date (start)'),
                 ('host', 'host'), ('cpu', 'CPU'), ('memory', 'memory'),
                 ('load', 'load average at start (1, 5, 15 min)'),
                 ('loadEnd', 'load average at the end'),
                 ('commit', 'project commit'),
                 ('library', 'librbfQuaternion.so built'),
                 ('openfoam', 'OpenFOAM'), ('gmsh', 'gmsh'),
                 ('mpirun', 'MPI')):
    if settings.get(k):
        w('| %s | %s |' % (label, settings[k].replace('|', '/')))
w('| steps per run | %s (1 degree each); per-step times are medians over '
  'steps 2 to %s |' % (steps, steps))
w('| processors | %s (np > 1: decomposePar hierarchical (np 1 1), '
  '`mpirun --bind-to none --mca mpi_yield_when_idle 1 -np N moveMeshTimed '
  '-parallel`: processes not pinned and yielding while they wait, on a '
  'shared machine) |' % ', '.join(nps))
w('')
w('## Methods')
w('')
w('| method | settings |')
w('|---|---|')
desc = {
    'floor': '`dynamicMotionSolverFvMesh`, `motionSolver solidBody`, the '
             'aircraft\'s `rotatingMotion` applied to the entire mesh',
    'laplacian': '`displacementLaplacian`, `diffusivity quadratic '
                 'inverseDistance (aircraft)` (the tutorial\'s '
                 '`constant/dynamicMeshDict.laplacian`), the tutorial\'s '
                 '`system/fvSolution`: GAMG, GaussSeidel, tolerance 1e-10, '
                 'relTol 0.  Its normalised residual falls below 1e-16 in '
                 'one V-cycle, so it does one cycle per step',
    'laplacianConverged': 'the same with `minIter 30` (30 V-cycles per '
                          'step).  On the coarse mesh after 5 steps the '
                          'points are within 4e-7 (relative to the largest '
                          'displacement) of those of 300 cycles per step; '
                          'with the default single cycle they are 2e-2 off',
    'rbfDense': '`method rbf; kernel WendlandC2; supportRadius 40; '
                'reduction off;`: every boundary point a centre, dense '
                'Cholesky; only on meshes of at most %s cells'
                % settings.get('denseMaxCells', '?'),
    'rbfReduced': '`method rbf; kernel WendlandC2; supportRadius 40; '
                  'reduction on;` (reductionTolerance 1e-3 and the other '
                  'defaults): the centres chosen at the first step',
    'rbfSparse': '`method rbf; kernel WendlandC2; supportRadius %s; '
                 'reduction off;`: every boundary point a centre, sparse '
                 'Cholesky' % settings.get('sparseRadius', '?'),
    'rigidReduced': '`method rigidMotionRbf; kernel WendlandC2; '
                    'supportRadius 40; reduction on;` (the tutorial\'s '
                    'settings, whose `reduction auto` is on from 2000 '
                    'boundary points, i.e. off on the coarse mesh: set on '
                    'here on every mesh)',
}
for m in methods:
    w('| %s | %s |' % (LABEL.get(m, m), desc.get(m, '')))
w('')
w('rbfQuaternion ran with `checkMotion none` (the others check nothing '
  'either); every run checks its mesh once after the last step '
  '(`polyMesh::checkMesh`, column *mesh*).  Timing: '
  '`tests/benchmarks/moveMeshTimed`, the wall clock of the slowest '
  'processor.  *set-up*: `dynamicFvMesh::New`, reading the (binary) mesh '
  'and constructing the motion solver; *set-up − floor*: minus the '
  'floor\'s, i.e. the motion solver\'s own set-up.  *first step*: the '
  'first `mesh.update()` (the reduction chooses its centres there; GAMG '
  'builds its agglomeration).  *per step*: median of the other steps '
  '[min–max]; *× floor*: over the floor\'s median.  *RSS*: peak resident '
  'memory (VmHWM), the largest processor\'s (sum over processors for np > '
  '1).  *speed-up*: the np-1 per-step median over this one.  *centres / '
  'solver*: rbfQuaternion\'s centres (chosen of all for the reduction) and '
  'linear solver, GAMG\'s V-cycles for the Laplacian.')
w('')

for scale in sizes:
    mi = meshes.get(scale)
    if mi:
        w('## meshScale %s: %d cells, %d points, %d boundary points (%d on '
          'the aircraft)' % (scale, mi['cells'], mi['points'], mi['boundary'],
                             mi['aircraft']))
    else:
        w('## meshScale %s' % scale)
    w('')
    w('| method | np | centres / solver | set-up (s) | set-up − floor (s) | '
      'first step (s) | per step (s) [min–max] | × floor | RSS (MiB) | '
      'RSS × floor | speed-up | mesh |')
    w('|---|---|---|---|---|---|---|---|---|---|---|---|')
    for np_ in nps:
        fl = find(scale, 'floor', np_)
        flok = fl if fl and fl['status'] == 'ok' else None
        for m in methods:
            r = find(scale, m, np_)
            name = LABEL.get(m, m)
            if r is None:
                why = 'the mesh failed' if find(scale, '-', '-') else \
                    'the invocation ended before'
                w('| %s | %s | not run (%s) | | | | | | | | | |'
                  % (name, np_, why))
                continue
            if r['status'] == 'skipped':
                w('| %s | %s | skipped: %s | | | | | | | | | |'
                  % (name, np_, r['note']))
                continue
            if r['status'] != 'ok':
                w('| %s | %s | %s: %s | | | | | | | | | |'
                  % (name, np_, r['status'],
                     r.get('error', r['note']).replace('|', '/')))
                continue
            rss = r['peakRSS'] if np_ == '1' else r['totalRSS']
            flrss = None
            if flok:
                flrss = flok['peakRSS'] if np_ == '1' else flok['totalRSS']
            sp = None
            if np_ != '1':
                sp = ratio(med(scale, m, '1'), r['median'])
            rssTxt = g(rss, 4) if np_ == '1' else '%s (max %s)' % (
                g(rss, 4), g(r['peakRSS'], 4))
            w('| %s | %s | %s | %s | %s | %s | %s [%s–%s] | %s | %s | %s | '
              '%s | %s |' % (
                  name, np_, r.get('centres', ''), g(r['setUp']),
                  g(r['setUp'] - flok['setUp']) if flok else '-',
                  g(r['firstStep']), g(r['median']), g(r['min']),
                  g(r['max']),
                  g(ratio(r['median'], flok['median'] if flok else None)),
                  rssTxt, g(ratio(rss, flrss)), g(sp), r.get('mesh', '')))
    w('')

# Summary: per-step time over the floor, and the Laplacian over rbf reduced
cols = [(s, n) for s in sizes for n in nps]


def head(s, n):
    mi = meshes.get(s)
    return '%s cells, np %s' % (('%.3g' % mi['cells']) if mi else
                                'meshScale ' + s, n)


w('## Summary: time per step over the floor\'s')
w('')
w('| method | ' + ' | '.join(head(s, n) for s, n in cols) + ' |')
w('|---|' + '---|'*len(cols))
for m in methods:
    if m == 'floor':
        w('| floor, s per step | ' + ' | '.join(
            g(med(s, 'floor', n)) for s, n in cols) + ' |')
        continue
    w('| %s | ' % LABEL.get(m, m) + ' | '.join(
        g(ratio(med(s, m, n), med(s, 'floor', n))) for s, n in cols) + ' |')
for a, b in (('laplacian', 'rbfReduced'), ('laplacianConverged',
                                            'rbfReduced'),
             ('laplacian', 'rigidReduced'), ('rbfDense', 'rbfReduced')):
    if a in methods and b in methods:
        w('| %s / %s | ' % (LABEL[a], LABEL[b]) + ' | '.join(
            g(ratio(med(s, a, n), med(s, b, n))) for s, n in cols) + ' |')
w('')
if len(nps) > 1:
    w('Speed-up of the per-step time, np 1 over np %s:' % nps[-1])
    w('')
    w('| method | ' + ' | '.join(
        ('%.3g cells' % meshes[s]['cells']) if s in meshes else s
        for s in sizes) + ' |')
    w('|---|' + '---|'*len(sizes))
    for m in methods:
        w('| %s | ' % LABEL.get(m, m) + ' | '.join(
            g(ratio(med(s, m, '1'), med(s, m, nps[-1]))) for s in sizes)
          + ' |')
    w('')

crit = [r for r in runs if r['method'].startswith('critical_')]
if crit:
    cap = settings.get('criticalCap', '?')
    w('## Critical pitch (meshScale %s)' % crit[0]['scale'])
    w('')
    w('Each method set up as above, pitched on 1 degree per step to at most '
      '%s degrees by `moveMeshTimed -stopAtInvalid`: after every step '
      'checkMesh\'s validity criterion (no non-positive cell volume, no '
      'wrongly oriented face pyramid), the same check for every solver. '
      'Critical pitch: the last valid step. *rigidMotionRbf reduced, '
      'Wendland C0*: rigidMotionRbf reduced with `kernel WendlandC0` '
      '(supportRadius 40).' % cap)
    w('')
    w('| method | critical pitch [°] | first invalid mesh | median step [s] |')
    w('|---|---|---|---|')
    for r in crit:
        m = r['method'][len('critical_'):]
        first = r.get('firstInvalid', r['note'])
        first = '%g' % first if isinstance(first, float) else first
        if r['status'] != 'ok':
            pitch, where = r['status'], '—'
        elif first in ('', 'none'):
            pitch, where = '> %s (cap)' % cap, 'none up to %s°' % cap
        else:
            pitch, where = '%d' % (int(float(first)) - 1), '%s°' % first
        w('| %s | %s | %s | %s |' % (LABEL.get(m, m), pitch, where,
                                      g(r.get('median'))))
    w('')

w('![time per step](aircraftBenchmark.png)')
w('')
with open(os.path.join(OUT, 'aircraftBenchmark.md'), 'w') as f:
    f.write('\n'.join(md))

# The plot
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt

fig, ax = plt.subplots(figsize=(10, 5.5))
colours = plt.rcParams['axes.prop_cycle'].by_key()['color']
for i, m in enumerate(methods):
    for j, n in enumerate(nps):
        pts = [(meshes[s]['cells'], med(s, m, n)) for s in sizes
               if s in meshes and med(s, m, n)]
        if not pts:
            continue
        pts.sort()
        ax.loglog([p[0] for p in pts], [p[1] for p in pts],
                  linestyle='-' if j == 0 else '--',
                  marker='o' if j == 0 else 's',
                  color=colours[i % len(colours)],
                  label='%s, np %s' % (LABEL.get(m, m), n))
ax.set_xlabel('cells')
ax.set_ylabel('time per step (s, median)')
ax.set_title('Aircraft pitching 1 degree per step: mesh motion per step\n'
             '(%s, load %s at start)' % (settings.get('date', ''),
                                         settings.get('load', '')),
             fontsize=10)
ax.grid(True, which='both', alpha=0.3)
ax.legend(fontsize=8, loc='upper left', bbox_to_anchor=(1.02, 1),
          borderaxespad=0)
fig.tight_layout()
fig.savefig(os.path.join(OUT, 'aircraftBenchmark.png'), dpi=110)
