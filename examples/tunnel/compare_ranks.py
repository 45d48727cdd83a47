#!/usr/bin/python3
"""Broken bonds and inflow of the 20 MPa tunnel on 1 and 2 ranks, per seed, at the picture
times, from ranks/series.s<seed>.np<ranks>.dat (run_ranks.sh writes them).

    compare_ranks.py 1 2 3      (from examples/tunnel/ranks)

With several seeds it also tests whether the rank count shifts the results: the paired
differences of log(value) (2 ranks against 1, per seed) against an exact sign-flip
permutation test (no distribution assumed), and it sets the rank-to-rank difference beside
the seed-to-seed scatter of each rank count."""
import math
import statistics
import sys

from tunnel_runs import series, sign_flip_p

TIMES = [100, 1000, 10000, 30000, 100000]  # s of fluid time (the deck's picture times)


def rows_of(tag):
    """(fluid time, broken bonds, inflow) per line of the run's series"""
    s = series(tag)
    return [(float(t), float(b), float(q)) for t, b, q in zip(s["t"], s["tensile"] + s["shear"], s["inflow"])]


def at(rows, t):
    """the last row at or before fluid time t"""
    best = rows[0]
    for r in rows:
        if r[0] <= t * (1 + 1e-9):
            best = r
    return best


def first_break(rows):
    for r in rows:
        if r[1] > 0:
            return r[0]
    return float("nan")


seeds = sys.argv[1:] or ["1", "2", "3"]
print("broken bonds (tensile + shear) and inflow into the tunnel (m^2/s) at fluid time t, 20 MPa")
print(f"{'seed':>4} {'ranks':>5} {'first break (s)':>16} " +
      " ".join(f"{'t=' + format(t, 'g'):>14}" for t in TIMES))
runs_of = {s: {n: rows_of(f"s{s}.np{n}") for n in (1, 2)} for s in seeds}
ratio = {t: [] for t in TIMES}
for s in seeds:
    runs = runs_of[s]
    for n, rows in runs.items():
        cells = " ".join(f"{at(rows, t)[1]:6.0f} {at(rows, t)[2]:7.2e}" for t in TIMES)
        print(f"{s:>4} {n:>5} {first_break(rows):16.4g} {cells}")
    for t in TIMES:
        b1, b2 = at(runs[1], t)[1], at(runs[2], t)[1]
        if b1 > 0:
            ratio[t].append(b2 / b1)
print("\nbroken bonds, 2 ranks over 1 rank, per seed (median):")
for t in TIMES:
    v = ratio[t]
    if v:
        print(f"  t={t:g} s: " + ", ".join(f"{x:.2f}" for x in v) + f"  (median {statistics.median(v):.2f})")


def log_stats(name, pick):
    """paired log-differences of one quantity over the seeds, at each picture time"""
    print(f"\n{name}: log(2 ranks / 1 rank) per seed, and the seeds' own scatter")
    print(f"{'t (s)':>8} {'median ratio':>13} {'p (sign flip)':>14} "
          f"{'sd of log, seeds, 1 rank':>25} {'2 ranks':>8} {'rank pairs':>11}")
    for t in TIMES:
        v1, v2 = [], []
        for s in seeds:
            a, b = pick(at(runs_of[s][1], t)), pick(at(runs_of[s][2], t))
            if a > 0 and b > 0:
                v1.append(math.log(a))
                v2.append(math.log(b))
        if len(v1) < 3:
            continue
        d = [b - a for a, b in zip(v1, v2)]
        print(f"{t:8g} {math.exp(statistics.median(d)):13.2f} {sign_flip_p(d):14.2f} "
              f"{statistics.stdev(v1):25.2f} {statistics.stdev(v2):8.2f} "
              f"{statistics.stdev(d) / math.sqrt(2):11.2f}")


if len(seeds) >= 3:
    log_stats("broken bonds", lambda r: r[1])
    log_stats("inflow", lambda r: r[2])
    print("(p: the chance of a mean shift at least this large if the rank count changed nothing;"
          "\n rank pairs: the spread of one run's log value that the pairs' differences imply)")
