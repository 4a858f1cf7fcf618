#!/usr/bin/env python3
"""The back get-up's first attempts from `keepaway3d simspark getup --from back --trace` (one line a
cycle on stderr, kept with `2> TRACE`), sorted by how they went, as docs/motion.md reports them.

  scripts/getup-trace.py TRACE...            per trace and in all: the first attempts that stood,
                                             the ones whose torso sat up too far in the jackknife,
                                             and the failures by kind
  scripts/getup-trace.py --list TRACE...     also one line per attempt: every 0.1 s the monitor's
                                             torso height (m), its tilt and the balance's pitch
                                             estimate (deg, > 0 forward)

An attempt starts when the recovery starts running; a first attempt starts from the push's fall
(the torso tilted more than 95 deg back). It counts as up when the monitor's torso height stays
above 0.25 m from 3.3 to 4.0 s after the start (about 4 s from the fall). Sat up too far: the
pitch estimate passes --situp-deg (-10) between 0.3 and 0.8 s (the jackknife). Failures: sat up
and fell back flat (the torso never above 0.2 m), forward (its tilt ends above 50 deg), backwards
in the rise (the torso never above 0.34 m) or after standing."""
import argparse
import collections
import re
import sys

NUM = re.compile(r'(\w+) (-?[\d.]+)')


def attempts(path):
    """Each attempt: its start time and rows (s since the start, z, tilt, pitch estimate)."""
    out, cur, prev_rec, last = [], None, 0, None
    with open(path) as f:
        for line in f:
            if line.startswith('t '):
                d = dict(NUM.findall(re.sub(r'acc \S+ \S+ \S+ ', '', line)))
                last = {'t': float(d['t']), 'z': float(d['z']), 'pitch': float(d['pitch']), 'rec': int(d['rec'])}
                if last['rec'] == 1 and prev_rec == 0:
                    cur = {'t0': last['t'], 'rows': []}
                    out.append(cur)
                prev_rec = last['rec']
            elif line.startswith('  parts tilt') and last is not None and cur is not None:
                if last['rec'] == 1 or last['t'] - cur['t0'] < 5:
                    cur['rows'].append((last['t'] - cur['t0'], last['z'], float(line.split()[2]), last['pitch']))
    return [a for a in out if a['rows']]


def classify(a, situp_deg):
    rows = [r for r in a['rows'] if r[0] <= 4.0]
    end = [r[1] for r in rows if r[0] > 3.3]
    up = bool(end) and min(end) > 0.25
    situp = max([r[3] for r in rows if 0.3 <= r[0] <= 0.8] or [-999]) > situp_deg
    if up:
        return up, situp, 'stood'
    maxz = max(r[1] for r in rows)
    if maxz < 0.2:
        kind = 'fell back flat' if situp else 'never rose'
    elif rows[-1][2] > 50:
        kind = 'forward'
    elif maxz < 0.34:
        kind = 'backwards in the rise'
    else:
        kind = 'backwards after standing'
    return up, situp, kind


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('traces', nargs='+')
    ap.add_argument('--situp-deg', type=float, default=-10)
    ap.add_argument('--list', action='store_true')
    a = ap.parse_args()
    total = collections.Counter()
    for path in a.traces:
        c = collections.Counter()
        for att in attempts(path):
            first = att['rows'][0][2] < -95
            up, situp, kind = classify(att, a.situp_deg)
            if a.list:
                samples, nxt = [], 0.0
                for r in att['rows']:
                    if r[0] <= 4.0 and r[0] + 1e-6 >= nxt:
                        samples.append('%.1f:%.2f/%d/%d' % r)
                        nxt += 0.1
                print('%s t0 %.2f %s %s%s | %s' % (path, att['t0'], 'first' if first else 'again', kind,
                                                ' (sat up)' if situp else '', ' '.join(samples)))
            if not first:
                continue
            c['first attempts'] += 1
            c['stood'] += up
            c['sat up too far'] += situp
            c['sat up too far, stood'] += up and situp
            if not up:
                c['failed: ' + kind] += 1
        print(path, dict(c))
        total.update(c)
    print('all', dict(total))


if __name__ == '__main__':
    sys.exit(main())
