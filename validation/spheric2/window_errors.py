"""Prints the mean height errors of a spheric2 run over shorter windows, as `seawall validate
spheric2` computes them over its end time: the run's gauge curve (a dry reading is zero depth)
interpolated linearly at each experiment row with t <= t_max, the mean |difference| over 0.55 m.
The gauges are named by position, so seawall's H1 is compared with the file's "H3" and its H3
with the file's "H1" (see README.md). Run from this folder:
python3 window_errors.py OUT_DIR T_MAX [T_MAX ...]"""

import bisect
import csv
import sys

COLUMN_HEIGHT = 0.55
REFERENCE = "reference/spheric_test2_kleefsman2005_subset.csv"
FILE_COLUMN = {"H1": "H3_m", "H2": "H2_m", "H3": "H1_m", "H4": "H4_m"}

ref = list(csv.DictReader(line for line in open(REFERENCE) if not line.startswith("#")))


def record(out, gauge):
    rows = list(csv.reader(open(f"{out}/gauges/{gauge}.csv")))[1:]
    return [(float(t), float(v) if v else 0.0) for t, v in rows]


def mean_error(sim, column, t_max):
    ts = [t for t, _ in sim]
    errors = []
    for row in ref:
        t = float(row["t_s"])
        if t > t_max or not row[column]:
            continue
        i = bisect.bisect_right(ts, t)
        if i == 0 or (i == len(ts) and ts[-1] != t):
            continue
        if ts[i - 1] == t:
            value = sim[i - 1][1]
        else:
            (t0, v0), (t1, v1) = sim[i - 1], sim[i]
            value = v0 + (v1 - v0) * (t - t0) / (t1 - t0)
        errors.append(abs(value - float(row[column])))
    return sum(errors) / len(errors) / COLUMN_HEIGHT


out = sys.argv[1]
for t_max in map(float, sys.argv[2:]):
    parts = [
        f"{g} {100 * mean_error(record(out, g), c, t_max):.1f} %" for g, c in FILE_COLUMN.items()
    ]
    print(f"t <= {t_max} s: " + ", ".join(parts))
