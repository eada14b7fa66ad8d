#!/usr/bin/env python3
"""Pictures of docs/accuracy.md ("Pictures"): the self case of tools/accuracy_self_cases.py (the artist's rig,
scaled 0.85 and every joint moved by 2% of the bbox diagonal D, seeded by the name) fitted back by the centring fit
with Keep Pose 1, Align First, Mirror and Cell Reach 0.03 (helper bones left out), for a human, a quadruped and a
bird (fits_good.png) and for three characters that still go wrong (fits_bad.png). Per character a front (x, z) and a side (y, z) view: the mesh's vertices coloured by
the fitted segmentation, the artist's weight-carrying bones in black, the start in blue, the fit in red. The titles
(and the output) give J (the weight-carrying bones' heads' mean distance to the artist's, in % of D) before and after
and S (share of the vertices whose fitted bone is the artist's heaviest).

    /usr/bin/python3 tools/accuracy_pictures.py [--out docs] [--data DIR]

Needs build/python."""
import argparse
import pathlib
import sys
import zlib

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "build" / "python"))
sys.path.insert(0, str(REPO / "tools"))
import graphcvt  # noqa: E402
import matplotlib  # noqa: E402
from accuracy_self_cases import artist_bones, heaviest_bone, perturbed, vertex_share  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PICTURES = {"fits_good.png": ("Animated_Men_Characters_-_Feb_2019__Male_Casual",
                              "Farm_Animals_Animated__-_Jun_2018__Horse", "Animals_Pack_-_Oct_2016__Chick"),
            "fits_bad.png": ("Animals_Pack_-_Oct_2016__Fish", "Fish_Pack_Animated_-_Apr_2018__Fish2",
                             "Animal_Pack_Vol.2_-_Jul_2017__Piranha")}
RIGS = (("artist's", "black", 1.6), ("start", "tab:blue", 0.8), ("fitted", "tab:red", 1.6))


def draw_character(axes, data, name):
    """The self case of `name` fitted, drawn into two axes (front, side); returns (short name, J start, J fit, S)."""
    V, T = graphcvt.read_mesh(str(data / f"{name}.obj"))
    truth, carries_weight = artist_bones(data / f"{name}.json")
    start = [dict(b) for b in truth]
    perturbed(start, V, np.random.default_rng(zlib.crc32(name.encode())))
    r = graphcvt.fit_bones(V, T, start, model="centring", pose_weight=1.0, align=True, cell_reach=0.03, threads=1)
    weighted = [b["name"] for b, w in zip(truth, carries_weight) if w]  # scored as accuracy_self_cases.py does
    rigs = [{b["name"]: (b["head"], b["tail"]) for b in bones} for bones in (truth, start)] + [r["bones"]]
    diagonal = np.linalg.norm(V.max(0) - V.min(0))

    def error(ends):
        return np.mean([np.linalg.norm(np.subtract(ends[n][0], rigs[0][n][0])) for n in weighted]) / diagonal

    short, before, after = name.split("__")[-1], error(rigs[1]), error(rigs[2])
    share = vertex_share(r, heaviest_bone(data / f"{name}.json"))
    colours = plt.get_cmap("tab20")(np.asarray(r["vertex_labels"]) % 20)
    for ax, (u, view) in zip(axes, ((0, "front, x-z"), (1, "side, y-z"))):
        ax.scatter(V[:, u], V[:, 2], s=4, c=colours, alpha=0.5, linewidths=0)
        for ends, (label, colour, width) in zip(rigs, RIGS):
            for n in weighted:
                head, tail = np.asarray(ends[n][0]), np.asarray(ends[n][1])
                ax.plot([head[u], tail[u]], [head[2], tail[2]], color=colour, lw=width)
                ax.plot(head[u], head[2], "o", color=colour, ms=2)
            ax.plot([], [], color=colour, lw=width, label=label)
        ax.set_title(f"{short} ({view}): J start {100 * before:.2f}% -> fitted {100 * after:.2f}%, "
                     f"S {100 * share:.1f}%", fontsize=9)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
    return short, before, after, share


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", type=pathlib.Path, default=REPO / "docs")
    parser.add_argument("--data", type=pathlib.Path, default=REPO.parent / "shared" / "data" / "quaternius")
    args = parser.parse_args()
    for file, names in PICTURES.items():
        figure, axes = plt.subplots(len(names), 2, figsize=(10, 14))
        for row, name in zip(axes, names):
            short, before, after, share = draw_character(row, args.data, name)
            print(f"{file}: {short:12s} J {100 * before:.2f}% -> {100 * after:.2f}%  S {100 * share:.1f}%")
        axes[0, 0].legend(fontsize=8, loc="upper left")
        figure.tight_layout()
        figure.savefig(args.out / file, dpi=100)
        print(f"wrote {args.out / file}")


if __name__ == "__main__":
    main()
