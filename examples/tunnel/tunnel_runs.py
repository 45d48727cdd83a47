"""What the tunnel's scripts read from a run of in.tunnel: the scene's geometry, the series,
the breaks in the last frame of the cracks dump, the liner's first damage, the breaks along
the band's edge, and an exact sign-flip test for paired runs over several packings."""
import itertools
import json
import os
import subprocess
import sys

import numpy as np

LINER = [3, 4]  # bond types of the liner and of its junctions with rock and faults


def geometry(extra=()):
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "tunnel_geometry.py")
    out = subprocess.run([sys.executable, script, "--emit", "json"] + list(extra), check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


def series(tag):
    d = np.loadtxt(f"series.{tag}.dat", comments="#")
    return {"step": d[:, 0], "t": d[:, 1], "intact": d[:, 2], "tensile": d[:, 3], "shear": d[:, 4],
            "inflow": d[:, 5], "pmean": d[:, 6], "balance": d[:, 7], "monitors": d[:, 8:14],
            "domains": d[:, 14], "rebuilds": d[:, 15], "capped": d[:, 16]}


def run_end(tag):
    """(fluid time, step, tunnel inflow) at the end of the run, from the last progress line of
    log.TAG (in.tunnel prints one at each picture time), or None without a log. The series is
    written every 100 steps, so its last line can be up to 99 steps (one fluid update) short."""
    try:
        with open(f"log.{tag}") as f:
            lines = [l for l in f if l.startswith("progress: fluid time")]
    except FileNotFoundError:
        return None
    if not lines:
        return None
    w = lines[-1].replace(",", "").split()
    return float(w[3]), int(w[w.index("step") + 1]), float(w[w.index("inflow") + 1])


def cracks_at_end(tag, s):
    """The last frame of the run's cracks dump, and how many of the run's breaks (the series'
    count at its end) it misses: in.tunnel appends a frame at the end of the run; before it
    did, the dump had frames every 20000 steps only, and breaks after the last of them were
    not in it."""
    frame = last_frame(f"cracks.{tag}.dump")
    return frame, int(s["tensile"][-1] + s["shear"][-1]) - len(frame)


def last_frame(path):
    with open(path) as f:
        lines = f.read().splitlines()
    starts = [i for i, l in enumerate(lines) if l.startswith("ITEM: NUMBER OF ENTRIES")]
    i = starts[-1]
    n = int(lines[i + 1])
    rows = np.array([list(map(float, l.split())) for l in lines[i + 7:i + 7 + n]]).reshape(-1, 5)
    # type, status, break_step, break_x, break_y; status 1 tensile, 2 shear. The bonds a deck
    # turned off (boundary wall: the band's bonds to the rock) are listed with status 0.
    return rows[rows[:, 1] > 0]


def break_times(cracks, s):
    """the fluid time of each break: the series' fluid time at its step"""
    return np.interp(cracks[:, 2], s["step"], s["t"]) if len(cracks) else np.array([])


def band_edge(cracks, g, reach=0.15):
    """breaks within reach (two of the largest radii) of the held band's inner edge, where the
    moving rock meets the fixed boundary: masks for all of them and by edge"""
    x, y = cracks[:, 3], cracks[:, 4]
    lo, hi = g["band"], g["size"] - g["band"]
    edge = np.minimum.reduce([x - lo, hi - x, y - lo, hi - y]) < reach
    where = {"top": edge & (y > hi - reach), "bottom": edge & (y < lo + reach)}
    where["sides"] = edge & ~where["top"] & ~where["bottom"]
    return edge, where


def liner_near(cracks, t_break, point, radius=0.6):
    """the first fluid time of a liner break within radius of point, and their number"""
    near = np.isin(cracks[:, 0], LINER) & (np.hypot(cracks[:, 3] - point[0], cracks[:, 4] - point[1]) < radius)
    return (t_break[near].min() if near.any() else float("nan")), int(near.sum())


def sign_flip_p(d, exact_up_to=16, draws=200000):
    """two-sided p of the mean of d under random signs: exact (every sign pattern) for up to
    exact_up_to values, else from that many random patterns (a fixed seed: the same p on every
    run; its standard error is below 0.0012)"""
    obs = abs(sum(d))
    if len(d) <= exact_up_to:
        hits = sum(1 for signs in itertools.product((1, -1), repeat=len(d))
                   if abs(sum(x * g for x, g in zip(d, signs))) >= obs - 1e-12)
        return hits / 2 ** len(d)
    signs = np.random.default_rng(1).choice((1.0, -1.0), size=(draws, len(d)))
    return float(np.mean(np.abs(signs @ np.asarray(d)) >= obs - 1e-12))
