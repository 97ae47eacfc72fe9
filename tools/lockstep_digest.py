#!/usr/bin/python3
"""Digests of a folder of run outputs, without what lockstep does not fix (tools/lockstep_outputs.sh).

Measured, so left out: timing.csv, resources.csv, plots/tracker_ms.png, logs; frames.csv's
tracker_ms column; summary.json's provenance and every key with a time measured in ms; the
report.md lines that quote measured times or the command line.
"""
import csv, hashlib, io, json, os, re, sys

MEASURED_FILES = {'timing.csv', 'resources.csv', 'tracker_ms.png'}


def strip_measured(obj):
    if isinstance(obj, dict):
        return {k: strip_measured(v) for k, v in obj.items()
                if k != 'provenance' and '_ms' not in k and k != 'wall_s'}
    if isinstance(obj, list):
        return [strip_measured(v) for v in obj]
    return obj


def normalised(path):
    name = os.path.basename(path)
    data = open(path, 'rb').read()
    if name == 'summary.json':
        return json.dumps(strip_measured(json.loads(data)), sort_keys=True).encode()
    if name == 'frames.csv':
        rows = list(csv.reader(io.StringIO(data.decode())))
        keep = [i for i, h in enumerate(rows[0]) if '_ms' not in h] if rows else []
        return '\n'.join(','.join(r[i] for i in keep) for r in rows).encode()
    if name.endswith('.md'):
        lines = [l for l in data.decode().splitlines() if not re.search(r'\bms\b|command|host|cpu|wall', l)]
        return '\n'.join(lines).encode()
    return data


def main(root):
    for d, _, files in sorted(os.walk(root)):
        for f in sorted(files):
            if f in MEASURED_FILES or f.endswith('.log'):
                continue
            p = os.path.join(d, f)
            print(hashlib.sha256(normalised(p)).hexdigest()[:16], os.path.relpath(p, root))


if __name__ == '__main__':
    main(sys.argv[1])
