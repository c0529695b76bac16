"""Writes reference/spheric_test2_kleefsman2005_subset.csv from the shared SPHERIC test 2 file: the
columns P1, P3 and H1-H4 (labels as in that file) for 0 <= t <= 6.1 s, every row, rounded to
0.1 ms, 1 Pa and 0.1 mm. Run from this folder: python3 subset.py"""

import csv

SOURCE = "../../../shared/data/spheric_test2_kleefsman2005.csv"
COLUMNS = ["t_s", "P1_Pa", "P3_Pa", "H1_m", "H2_m", "H3_m", "H4_m"]

rows = [r for r in csv.reader(open(SOURCE)) if r and not r[0].startswith("#")]
index = [rows[0].index(c) for c in COLUMNS]
with open("reference/spheric_test2_kleefsman2005_subset.csv", "w") as out:
    out.write(
        "# SPHERIC Test 2 (Kleefsman et al. 2005) experiment, the columns P1, P3, H1-H4 of "
        "../../../shared/data/spheric_test2_kleefsman2005.csv\n"
        "# (labels as in that file: its H1 and H3 are swapped, see README.md) for 0 <= t <= "
        "6.1 s, every row, rounded to\n"
        "# 0.1 ms, 1 Pa and 0.1 mm. Made by the command in README.md.\n"
    )
    out.write(",".join(COLUMNS) + "\n")
    for r in rows[1:]:
        t, p1, p3, *h = (float(r[i]) for i in index)
        if t > 6.1:
            break
        out.write(f"{t:.4f},{p1:.0f},{p3:.0f}," + ",".join(f"{v:.4f}" for v in h) + "\n")
