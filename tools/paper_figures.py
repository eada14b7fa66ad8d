#!/usr/bin/env python3
"""The paper's Figs. 5, 6, 9, 10 and 11 from our own runs (docs/accuracy.md, "The paper's figures").

    /usr/bin/python3 tools/paper_figures.py [--out docs] [--only fig5|fig6|fig9|fig10|fig11]

Fig. 5: the 5-joint chain in a thin slab (the 3D stand-in for the paper's 2D example), fitted with the paper's energy
without regularisation (it zig-zags, lowering G~) and with gamma = 0.15 (straight), with each sample's clipped cell
shown by its centroid. Fig. 6: the same chain for gamma from 0 to 0.15. Fig. 9: the bundled human's own rig moved as a
whole (shifted by 8% of the diagonal D along x and along a diagonal in x/z, scaled 0.7 and 1.3, and an extreme start:
scaled 0.4 and lifted 40% of D) and fitted back with both models, start and fitted skeletons over the mesh, and J (the
weight-carrying bones' heads' mean distance to the artist's, in % of D) printed as markdown. Fig. 10's table: the
bundled human's own rig (its weight-carrying bones) fitted with h = 0.03 ... 0.01 of the diagonal, both models: final
samples, iterations, seconds (single thread), printed as markdown. Fig. 11/14: the same rig fitted into the clean human
and into a copy with its 20 smallest triangles removed (small holes) and every other triangle split through its longest
edge at a random point (skinny triangles, T-junctions): the fitted joints over the mesh, and their largest distance.
--only makes one figure (default: all). Needs build/python."""
import argparse
import pathlib
import sys

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "build" / "python"))
import graphcvt  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def box(lo, hi):
    """Axis-aligned box [lo, hi] as (V, T), outward faces."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    V = np.array([[hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1], hi[2] if i & 4 else lo[2]] for i in range(8)])
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    return V, np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))], dtype=np.int32)


SLAB = box([0, 0, 0], [4, 2, 0.2])
CHAIN = np.array([[0.5, 1.0, 0.1], [1.25, 1.1, 0.1], [2.0, 0.9, 0.1], [2.75, 1.1, 0.1], [3.5, 1.0, 0.1]])
EDGES = np.array([[0, 1], [1, 2], [2, 3], [3, 4]])


def draw(ax, fit, title):
    ax.add_patch(plt.Rectangle((0, 0), 4, 2, fill=False, color="0.6"))
    ax.scatter(fit.sample_centroid[:, 0], fit.sample_centroid[:, 1], s=6, c="0.5", label="cell centroids")
    ax.plot(fit.joints[:, 0], fit.joints[:, 1], "-o", color="tab:red", ms=4)
    ax.set_title(title, fontsize=9)
    ax.set_aspect("equal")
    ax.set_xlim(-0.1, 4.1)
    ax.set_ylim(-0.1, 2.1)
    ax.set_xticks([])
    ax.set_yticks([])


def chain_figure(out):
    """Fig. 5: the chain as given, fitted without regularisation and with gamma = 0.15."""
    V, T = SLAB
    figure, axes = plt.subplots(1, 3, figsize=(12, 2.6))
    axes[0].add_patch(plt.Rectangle((0, 0), 4, 2, fill=False, color="0.6"))
    axes[0].plot(CHAIN[:, 0], CHAIN[:, 1], "-o", color="tab:blue", ms=4)
    axes[0].set_title("(a) input", fontsize=9)
    axes[0].set_aspect("equal")
    axes[0].set_xticks([])
    axes[0].set_yticks([])
    for ax, gamma, label in ((axes[1], 0.0, "(b) no regularisation"), (axes[2], 0.15, "(c) gamma = 0.15")):
        fit = graphcvt.fit(V, T, CHAIN, EDGES, gamma=gamma, threads=1)
        draw(ax, fit, f"{label}: F = {fit.energy_history[-1]:.4g}")
    figure.tight_layout()
    figure.savefig(out / "fig5_chain.png", dpi=110)
    print(f"wrote {out / 'fig5_chain.png'}")


def gamma_sweep(out):
    """Fig. 6: the chain fitted for gamma from 0 to 0.15."""
    V, T = SLAB
    gammas = [0.0, 0.01, 0.02, 0.05, 0.1, 0.15]
    figure, axes = plt.subplots(2, 3, figsize=(12, 5))
    for ax, gamma in zip(axes.ravel(), gammas):
        draw(ax, graphcvt.fit(V, T, CHAIN, EDGES, gamma=gamma, threads=1), f"gamma = {gamma}")
    figure.tight_layout()
    figure.savefig(out / "fig6_gamma.png", dpi=110)
    print(f"wrote {out / 'fig6_gamma.png'}")


def main():
    figures = {"fig5": chain_figure, "fig6": gamma_sweep, "fig9": initialisation_figure,
               "fig10": lambda out: sampling_table(), "fig11": degenerate_meshes}
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", type=pathlib.Path, default=REPO / "docs")
    parser.add_argument("--only", choices=list(figures), help="make this figure only (default: all)")
    args = parser.parse_args()
    for name, make in figures.items():
        if args.only in (None, name):
            make(args.out)


def damaged(V, T, rng):
    """Small holes (the 20 smallest triangles removed), the others split at a random point of their longest edge
    (which leaves T-junctions against the neighbours and skinny halves)."""
    area = np.linalg.norm(np.cross(V[T[:, 1]] - V[T[:, 0]], V[T[:, 2]] - V[T[:, 0]]), axis=1)
    smallest = set(np.argsort(area)[:20].tolist())
    kept = [t for k, t in enumerate(T) if k not in smallest]
    V = list(V)
    out = []
    for a, b, c in kept:
        corners = [a, b, c]
        longest = max(range(3), key=lambda e: np.linalg.norm(V[corners[e]] - V[corners[(e + 1) % 3]]))
        p, q, r = corners[longest], corners[(longest + 1) % 3], corners[(longest + 2) % 3]
        V.append(V[p] + rng.uniform(0.05, 0.95) * (V[q] - V[p]))
        m = len(V) - 1
        out += [(p, m, r), (m, q, r)]
    return np.array(V), np.array(out, dtype=np.int32)


def bundled_human():
    """tests/data/Male_Casual: its mesh (V, T) and its artist's rig as fit_bones' bone dicts."""
    sys.path.insert(0, str(REPO / "tools"))
    from accuracy_self_cases import artist_bones

    V, T = graphcvt.read_mesh(str(REPO / "tests" / "data" / "Male_Casual.obj"))
    bones, _ = artist_bones(REPO / "tests" / "data" / "Male_Casual.json")
    return V, T, bones


def degenerate_meshes(out):
    """Figs. 11 and 14: holes, T-junctions and skinny triangles give the same fit as the clean mesh."""
    V, T, bones = bundled_human()
    W, U = damaged(V, T, np.random.default_rng(11))
    figure, axes = plt.subplots(1, 2, figsize=(10, 5))
    diagonal = np.linalg.norm(V.max(0) - V.min(0))
    for ax, model in zip(axes, ("paper", "centring")):
        clean = graphcvt.fit_bones(V, T, bones, model=model, threads=1)
        holed = graphcvt.fit_bones(W, U, bones, model=model, threads=1)
        gap = np.abs(np.array(clean["joints"]) - np.array(holed["joints"])).max() / diagonal
        ax.triplot(W[:, 0], W[:, 2], U, color="0.85", lw=0.3)
        for fit, colour, label in ((clean, "tab:blue", "clean mesh"), (holed, "tab:red", "holes + skinny")):
            X = np.array(fit["joints"])
            for i, j in fit["segments"]:
                ax.plot(X[[i, j], 0], X[[i, j], 2], color=colour, lw=1.5 if colour == "tab:blue" else 0.8)
            ax.plot([], [], color=colour, label=label)
        ax.set_title(f"{model}: {len(U)} triangles against {len(T)}; joints differ by {100 * gap:.2f}% of D",
                     fontsize=9)
        ax.set_aspect("equal")
        ax.legend(fontsize=8)
        print(f"{model}: largest joint difference {100 * gap:.3f}% of the diagonal")
    figure.tight_layout()
    figure.savefig(out / "fig11_degenerate.png", dpi=110)


def sampling_table():
    """Fig. 10's table on the bundled human (tests/data/Male_Casual)."""
    V, T, bones = bundled_human()
    print("| h | paper: samples | iterations | s | centring: samples | iterations | s |")
    print("|---|---|---|---|---|---|---|")
    for h in (0.03, 0.025, 0.02, 0.015, 0.01):
        row = [f"{h}"]
        for model in ("paper", "centring"):
            fit = min((graphcvt.fit_bones(V, T, bones, h_fraction=h, model=model, threads=1) for _ in range(3)),
                      key=lambda r: r["seconds"])
            row += [str(len(fit["samples"])), str(fit["iterations"]), f"{fit['seconds']:.3f}"]
        print("| " + " | ".join(row) + " |")


# Fig. 9's starts: (label, scale about the weight-carrying bones' bbox centre, then shift in units of the diagonal D).
STARTS = (("A: shifted 8% of D along x", 1.0, (0.08, 0.0, 0.0)),
          ("B: shifted 8% of D along (-1, 0, -1)", 1.0, 0.08 * np.array([-1.0, 0.0, -1.0]) / np.sqrt(2)),
          ("C: scaled 0.7", 0.7, (0.0, 0.0, 0.0)),
          ("D: scaled 1.3", 1.3, (0.0, 0.0, 0.0)),
          ("E: scaled 0.4, lifted 40% of D", 0.4, (0.0, 0.0, 0.4)))


def moved_rig(bones, scale, shift):
    """A copy of the rig, every bone end scaled about the weight-carrying bones' bbox centre, then shifted."""
    ends = np.array([b[end] for b in bones if b["fit"] for end in ("head", "tail")])
    centre = (ends.min(0) + ends.max(0)) / 2
    return [dict(b, **{end: list(centre + scale * (np.asarray(b[end]) - centre) + shift) for end in ("head", "tail")})
            for b in bones]


def head_error(heads, bones, diagonal):
    """J: the mean distance of the weight-carrying bones' heads ({name: head}) to the rig's, over the diagonal."""
    return np.mean([np.linalg.norm(np.subtract(heads[b["name"]], b["head"])) for b in bones if b["fit"]]) / diagonal


def draw_rig(ax, ends, names, **style):
    """Front view (x, z) of the named bones, ends = {name: (head, tail)}."""
    for name in names:
        head, tail = np.asarray(ends[name][0]), np.asarray(ends[name][1])
        ax.plot([head[0], tail[0]], [head[2], tail[2]], **style)


def initialisation_figure(out):
    """Fig. 9: the bundled human's rig moved as a whole (STARTS) and fitted back by both models, the centring fit also
    with align (the rig first moved as a whole by its cells); J in the titles."""
    V, T, bones = bundled_human()
    diagonal = np.linalg.norm(V.max(0) - V.min(0))
    weighted = [b["name"] for b in bones if b["fit"]]
    models = (("paper", {}), ("centring", {"pose_weight": 1.0}), ("centring, align", {"pose_weight": 1.0, "align": True}))
    figure, axes = plt.subplots(len(models), len(STARTS), figsize=(14, 12), sharex=True, sharey=True)
    print("| start | start J | paper: fitted J | centring: fitted J | centring, align: fitted J |")
    print("|---|---|---|---|---|")
    for column, (label, scale, shift) in enumerate(STARTS):
        start = moved_rig(bones, scale, diagonal * np.asarray(shift))
        start_error = head_error({b["name"]: b["head"] for b in start}, bones, diagonal)
        row = [label, f"{100 * start_error:.1f}%"]
        for ax, (model, options) in zip(axes[:, column], models):
            fit = graphcvt.fit_bones(V, T, start, model=model.split(",")[0], threads=1, **options)
            error = head_error({name: head for name, (head, _) in fit["bones"].items()}, bones, diagonal)
            ax.triplot(V[:, 0], V[:, 2], T, color="0.85", lw=0.3)
            draw_rig(ax, {b["name"]: (b["head"], b["tail"]) for b in start}, weighted, color="tab:blue", lw=0.8)
            draw_rig(ax, fit["bones"], weighted, color="tab:red", lw=1.5)
            ax.set_title(f"{model}, {label}\nstart J {100 * start_error:.1f}% -> fitted J {100 * error:.1f}%",
                         fontsize=9)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            row.append(f"{100 * error:.1f}%")
        print("| " + " | ".join(row) + " |")
    for colour, label in (("tab:blue", "start"), ("tab:red", "fitted")):
        axes[0, 0].plot([], [], color=colour, label=label)
    axes[0, 0].legend(fontsize=8, loc="lower left")
    figure.tight_layout()
    figure.savefig(out / "fig9_initialisation.png", dpi=110)
    print(f"wrote {out / 'fig9_initialisation.png'}")


if __name__ == "__main__":
    main()
