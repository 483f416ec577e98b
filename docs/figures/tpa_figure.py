#!/usr/bin/env python3
"""Draws docs/figures/tpa_trial.svg from docs/figures/tpa_trial.csv (standard library only).

The CSV is real output of the engine: the TPA of every target over one simulated
trial, written by the motion test on request. Regenerate both from the
repository root (BUILD = your build directory):

    INTENTSCOPE_TPA_CSV=docs/figures/tpa_trial.csv \\
        BUILD/tests/engine/motion/motion_test --gtest_filter=TpaStudyTest.WritesOneTrialsTpaAsCsvOnRequest
    python3 docs/figures/tpa_figure.py

Pickables are solid lines, placeables dashed, the other hand dotted grey, in the
scene's colours; vertical lines mark the trigger press (end of the pick segment)
and the release (end of the place segment).
"""
import csv
import json
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CSV = os.path.join(HERE, "tpa_trial.csv")
SVG = os.path.join(HERE, "tpa_trial.svg")
SCENE = os.path.join(ROOT, "resources", "scenes", "pick-place-12.json")

W, H = 760, 360
L, R, T, B = 60, 130, 40, 50  # margins


def main():
    with open(CSV) as f:
        header = f.readline()
        rows = list(csv.reader(f))
    m = re.match(r"# trial (\S+), hand (\S+), pick (\S+) until (\S+) s, place (\S+) until (\S+) s", header)
    if not m:
        sys.exit("unexpected first line in " + CSV)
    trial, hand, pick, t_press, place, t_release = m.groups()
    t_press, t_release = float(t_press), float(t_release)
    names = rows[0][1:]
    data = [[float(x) for x in r] for r in rows[1:]]
    times = [r[0] for r in data]
    with open(SCENE) as f:
        scene = {o["id"]: o for o in json.load(f)["objects"]}

    t0, t1 = times[0], times[-1]
    sx = lambda t: L + (W - L - R) * (t - t0) / (t1 - t0)
    sy = lambda v: T + (H - T - B) * (1.0 - v)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" '
           f'font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{L}" y="22" font-size="14">TPA over one simulated trial ({trial}, {hand} hand: '
           f'pick {pick}, place {place})</text>']
    for v in (0.0, 0.25, 0.5, 0.75, 1.0):
        out.append(f'<line x1="{L}" x2="{W - R}" y1="{sy(v):.1f}" y2="{sy(v):.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{L - 8}" y="{sy(v) + 4:.1f}" text-anchor="end">{v:g}</text>')
    t = 0.0
    while t <= t1 + 1e-9:
        if t >= t0:
            out.append(f'<text x="{sx(t):.1f}" y="{H - B + 18}" text-anchor="middle">{t:g}</text>')
        t += 0.5
    out.append(f'<text x="{(L + W - R) / 2}" y="{H - 12}" text-anchor="middle">time since cue off (s)</text>')
    out.append(f'<text x="16" y="{(T + H - B) / 2}" transform="rotate(-90 16 {(T + H - B) / 2})" '
               f'text-anchor="middle">TPA</text>')
    for t, label in ((t_press, "press"), (t_release, "release")):
        out.append(f'<line x1="{sx(t):.1f}" x2="{sx(t):.1f}" y1="{T}" y2="{H - B}" stroke="#444" '
                   f'stroke-dasharray="2,3"/>')
        out.append(f'<text x="{sx(t) + 3:.1f}" y="{T + 12}">{label}</text>')
    for i, name in enumerate(names):
        obj = scene.get(name, {})
        kind = obj.get("kind", "hand")
        color = obj.get("color", "#888") if kind != "hand" else "#888"
        dash = {"pickable": "", "placeable": ' stroke-dasharray="6,3"'}.get(kind, ' stroke-dasharray="1,3"')
        width = 2.4 if name in (pick, place) else 1.2
        pts = " ".join(f"{sx(r[0]):.1f},{sy(r[i + 1]):.1f}" for r in data)
        out.append(f'<polyline fill="none" stroke="{color}" stroke-width="{width}"{dash} points="{pts}"/>')
        ly = T + 14 * i + 6
        out.append(f'<line x1="{W - R + 12}" x2="{W - R + 36}" y1="{ly}" y2="{ly}" stroke="{color}" '
                   f'stroke-width="{width}"{dash}/>')
        out.append(f'<text x="{W - R + 42}" y="{ly + 4}">{name}</text>')
    out.append("</svg>")
    with open(SVG, "w") as f:
        f.write("\n".join(out) + "\n")
    print("wrote", SVG)


if __name__ == "__main__":
    main()
