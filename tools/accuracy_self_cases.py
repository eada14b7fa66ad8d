#!/usr/bin/env python3
"""Self cases of docs/accuracy.md: each character's own rig, scaled 0.85 about its bbox centre and every bone end
moved by 2% of the bbox diagonal D (seeded by the character's name), fitted back; J = mean distance of the weight-carrying bones' heads
to the artist's, in % of D, before and after.

    /usr/bin/python3 tools/accuracy_self_cases.py [--gamma G] [--keep-shape] [--data DIR] [NAME ...]

Bones whose skin weights sum to zero are not fitted (they follow their fitted ancestor); a fitted bone with no
fitted ancestor is hung from the nearest end of an already placed fitted bone. Needs build/python."""
import argparse
import json
import pathlib
import sys
import zlib

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "build" / "python"))
import graphcvt  # noqa: E402


def artist_bones(path):
    d = json.loads(path.read_text())
    joints = d["joints"]
    weight = np.zeros(len(joints))
    for vertex in d["skin"]["weights"]:
        for j, w in vertex:
            weight[j] += w
    bones = [dict(name=j["name"], parent=None if j["parent"] is None else joints[j["parent"]]["name"],
                  head=j["head"], tail=j["tail"], connected=j["use_connect"], deform=j["use_deform"], fit=bool(w > 0))
             for j, w in zip(joints, weight)]
    return bones, weight > 0


def hang_floating_bones(bones):
    by_name = {b["name"]: b for b in bones}

    def fitted_ancestor(b):
        p = b["parent"]
        while p is not None and not by_name[p]["fit"]:
            p = by_name[p]["parent"]
        return p

    placed = []
    for b in bones:
        if b["fit"] and fitted_ancestor(b) is None and placed:
            _, nearest = min((np.linalg.norm(np.subtract(b["head"], o[k])), o["name"]) for o in placed for k in ("head", "tail"))
            b["parent"], b["connected"] = nearest, False
        if b["fit"]:
            placed.append(b)


def perturbed(bones, V, rng):
    lo, hi = V.min(0), V.max(0)
    centre, diagonal = (lo + hi) / 2, np.linalg.norm(hi - lo)
    moved = {}
    for b in bones:
        for end in ("head", "tail"):
            jitter = rng.normal(size=3)
            b[end] = list(centre + 0.85 * (np.array(b[end]) - centre) + 0.02 * diagonal * jitter / np.linalg.norm(jitter))
        if b["connected"] and b["parent"] in moved:
            b["head"] = moved[b["parent"]]["tail"]
        moved[b["name"]] = b


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--gamma", type=float, default=0.02)
    parser.add_argument("--keep-shape", action="store_true")
    parser.add_argument("--model", default="paper", choices=["paper", "centring"])
    parser.add_argument("--shape-weight", type=float, default=30.0)
    parser.add_argument("--axial-weight", type=float, default=0.2)
    parser.add_argument("--pose-weight", type=float, default=1.0)
    parser.add_argument("--max-iterations", type=int, default=200)
    parser.add_argument("--data", type=pathlib.Path, default=REPO.parent / "shared" / "data" / "quaternius")
    parser.add_argument("names", nargs="*")
    args = parser.parse_args()
    names = args.names or sorted(p.stem for p in args.data.glob("*.obj"))
    starts, ends = [], []
    for name in names:
        V, T = graphcvt.read_mesh(str(args.data / f"{name}.obj"))
        truth, weighted = artist_bones(args.data / f"{name}.json")
        start = [dict(b) for b in truth]
        hang_floating_bones(start)
        perturbed(start, V, np.random.default_rng(zlib.crc32(name.encode())))  # seeded per character
        diagonal = np.linalg.norm(V.max(0) - V.min(0))
        heads = lambda placed: np.mean([np.linalg.norm(np.subtract(placed[t["name"]], t["head"])) / diagonal
                                        for t, w in zip(truth, weighted) if w])
        before = heads({b["name"]: b["head"] for b in start})
        r = graphcvt.fit_bones(V, T, start, gamma=args.gamma, keep_rest_shape=args.keep_shape, threads=1,
                               model=args.model, shape_weight=args.shape_weight, axial_weight=args.axial_weight, pose_weight=args.pose_weight,
                               max_iterations=args.max_iterations)
        after = heads({n: head for n, (head, tail) in r["bones"].items()})
        starts.append(before)
        ends.append(after)
        print(f"{name[-60:]:60s} {100 * before:6.2f} -> {100 * after:6.2f}  {r['seconds']:.1f}s", flush=True)
    better = sum(e < s for s, e in zip(starts, ends))
    print(f"closer than the start: {better} of {len(ends)}; mean J {100 * np.mean(starts):.2f}% -> "
          f"{100 * np.mean(ends):.2f}%, median end {100 * np.median(ends):.2f}%")


if __name__ == "__main__":
    main()
