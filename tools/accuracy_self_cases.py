#!/usr/bin/env python3
"""Self and cross cases of docs/accuracy.md. Self: each character's own rig, scaled 0.85 about its bbox centre and
every joint (where bone ends meet) moved by 2% of the bbox diagonal D (seeded by the character's name), fitted
back. Cross (--cross): the rig of the next character (in name order) that shares the skeleton, mapped by the
per-axis affine map between the two meshes' bounding boxes. J = mean distance of the weight-carrying bones' heads to
the artist's, in % of D, before and after; J5 = share of them within 5% of D; S = share of vertices whose bone is the
artist's heaviest, for the fitted skeleton, the starting one and the artist's own (the segmentation as the fit
returns it, unmoved).

    /usr/bin/python3 tools/accuracy_self_cases.py [--cross] [--model paper|centring] [--pose-weight W]
                                                  [--align] [--no-mirror] [--cell-reach R] [--fit-weight W]
                                                  [--h-fraction H] [--max-rounds N] [--gamma G] [--keep-shape]
                                                  [--turn DEGREES]
                                                  [--data DIR] [NAME ...]

Bones whose skin weights sum to less than one vertex's worth (--fit-weight) are not fitted (they follow their fitted
ancestor; a fitted bone with no fitted ancestor is joined to the rest by the fit's own link, docs/math.md). Needs
build/python."""
import argparse
import json
import pathlib
import sys
import zlib

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "build" / "python"))
import graphcvt  # noqa: E402


# A bone takes part in the fit when its skin weights add up to at least one vertex's worth. Less is a helper the
# artist left weighted by a trace: the Stegosaurus's floor root (0.48 over 1,145 vertices) stands between the legs,
# outside the body, and fitting it drew the whole rig up into the belly (J 3.63% -> 9.00%; 1.80% without it).
FIT_WEIGHT = 1.0


def artist_bones(path, fit_weight=FIT_WEIGHT):
    """The artist's bones as fit_bones takes them (fit: the skin weights add up to fit_weight or more, and to more
    than 0), and which carry weight (more than 0: the bones J is scored on)."""
    d = json.loads(path.read_text())
    joints = d["joints"]
    weight = np.zeros(len(joints))
    for vertex in d["skin"]["weights"]:
        for j, w in vertex:
            weight[j] += w
    bones = [dict(name=j["name"], parent=None if j["parent"] is None else joints[j["parent"]]["name"],
                  head=j["head"], tail=j["tail"], connected=j["use_connect"], deform=j["use_deform"],
                  fit=bool(w > 0 and w >= fit_weight))
             for j, w in zip(joints, weight)]
    return bones, weight > 0


def perturbed(bones, V, rng):
    """Scaled 0.85 about the bbox centre and every joint moved by 2% of D. A joint is a position where bone ends meet
    (within 1e-6 of D, as the fit's graph joins them): a child's head at its parent's tail moves with it, glued or
    not, so the start has the artist's joints and no gaps the artist did not draw."""
    lo, hi = V.min(0), V.max(0)
    centre, diagonal = (lo + hi) / 2, np.linalg.norm(hi - lo)
    joints = []  # (the artist's position, where it moves), in the order the bone ends first reach them
    for b in bones:
        for end in ("head", "tail"):
            at = np.array(b[end], dtype=float)
            moved = next((to for p, to in joints if np.linalg.norm(p - at) <= 1e-6 * diagonal), None)
            if moved is None:
                jitter = rng.normal(size=3)
                moved = centre + 0.85 * (at - centre) + 0.02 * diagonal * jitter / np.linalg.norm(jitter)
                joints.append((at, moved))
            b[end] = list(moved)


def skeleton_signature(path):
    """The bone names and parents: characters with the same signature share a skeleton (cross cases)."""
    joints = json.loads(path.read_text())["joints"]
    return tuple((j["name"], None if j["parent"] is None else joints[j["parent"]]["name"]) for j in joints)


def bbox_mapped(bones, source_V, target_V):
    """The per-axis affine map between the two meshes' bounding boxes, applied to every bone end."""
    lo, hi, to_lo, to_hi = source_V.min(0), source_V.max(0), target_V.min(0), target_V.max(0)
    scale = (to_hi - to_lo) / np.where(hi > lo, hi - lo, 1)
    for b in bones:
        for end in ("head", "tail"):
            b[end] = list(to_lo + (np.array(b[end]) - lo) * scale)


def turned(bones, degrees):
    """Every bone end turned about the vertical (z) through the fitted bones' bbox centre (--turn)."""
    ends = np.array([b[end] for b in bones if b["fit"] for end in ("head", "tail")])
    centre = (ends.min(0) + ends.max(0)) / 2
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    turn = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    for b in bones:
        for end in ("head", "tail"):
            b[end] = list(centre + turn @ (np.array(b[end]) - centre))


def heaviest_bone(path):
    """Per vertex, the name of the bone with the largest skin weight (None for a vertex with no weight)."""
    d = json.loads(path.read_text())
    names = [j["name"] for j in d["joints"]]
    return [names[max(w, key=lambda jw: jw[1])[0]] if w else None for w in d["skin"]["weights"]]


def segmentation_share(V, T, bones, artist):
    """S of the segmentation fit_bones returns for these bones where they are (no joint moves)."""
    r = graphcvt.fit_bones(V, T, bones, model="paper", move_joints=False, mirror=False, threads=1)
    return vertex_share(r, artist)


def vertex_share(result, artist):
    """Share of the vertices with an artist's weight whose bone in `result` is the artist's heaviest."""
    labels = [result["bone_names"][k] for k in result["vertex_labels"]]
    return np.mean([ours == theirs for ours, theirs in zip(labels, artist) if theirs is not None])


def cases(args, names):
    """(target, starting bones) per case: self cases, or cross cases from the next character sharing the skeleton."""
    if not args.cross:
        for name in names:
            V, _ = graphcvt.read_mesh(str(args.data / f"{name}.obj"))
            start = [dict(b) for b in artist_bones(args.data / f"{name}.json", args.fit_weight)[0]]
            perturbed(start, V, np.random.default_rng(zlib.crc32(name.encode())))  # seeded per character
            if args.turn:
                turned(start, args.turn)
            yield name, name, start
        return
    groups = {}
    for name in names:
        groups.setdefault(skeleton_signature(args.data / f"{name}.json"), []).append(name)
    for group in groups.values():
        for k, name in enumerate(group):
            if len(group) < 2:
                continue
            source = group[(k + 1) % len(group)]
            start = [dict(b) for b in artist_bones(args.data / f"{source}.json", args.fit_weight)[0]]  # the source's
            bbox_mapped(start, graphcvt.read_mesh(str(args.data / f"{source}.obj"))[0],
                        graphcvt.read_mesh(str(args.data / f"{name}.obj"))[0])
            if args.turn:
                turned(start, args.turn)
            yield name, source, start


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cross", action="store_true",
                        help="cross cases: the next character sharing the skeleton, mapped by the bboxes")
    parser.add_argument("--gamma", type=float, default=0.02)
    parser.add_argument("--keep-shape", action="store_true")
    parser.add_argument("--model", default="paper", choices=["paper", "centring"])
    parser.add_argument("--shape-weight", type=float, default=30.0)
    parser.add_argument("--axial-weight", type=float, default=0.2)
    parser.add_argument("--pose-weight", type=float, default=1.0)
    parser.add_argument("--align", action="store_true", help="move the rig as a whole first (FitOptions::align)")
    parser.add_argument("--cell-reach", type=float, help="centring: cut cells to this far across their bone (fraction "
                        "of D; 0: whole cells; default: the module's)")
    parser.add_argument("--no-mirror", action="store_true", help="leave the fit as it is where the mesh is symmetric")
    parser.add_argument("--fit-weight", type=float, default=FIT_WEIGHT,
                        help="fit the bones whose skin weights add up to this or more (0: every weighted bone)")
    parser.add_argument("--max-iterations", type=int, default=200)
    parser.add_argument("--h-fraction", type=float, default=0.02, help="sampling interval, a fraction of the diagonal")
    parser.add_argument("--max-rounds", type=int, default=8, help="re-sampling rounds (section 4.1)")
    parser.add_argument("--turn", type=float, default=0,
                        help="turn each start this many degrees about the vertical first (Align First's facing)")
    parser.add_argument("--data", type=pathlib.Path, default=REPO.parent / "shared" / "data" / "quaternius")
    parser.add_argument("names", nargs="*")
    args = parser.parse_args()
    names = args.names or sorted(p.stem for p in args.data.glob("*.obj"))
    starts, ends, within, shares, failures = [], [], [], [], 0
    start_shares, artist_shares = [], []
    for name, source, start in cases(args, names):
        V, T = graphcvt.read_mesh(str(args.data / f"{name}.obj"))
        truth, weighted = artist_bones(args.data / f"{name}.json")
        diagonal = np.linalg.norm(V.max(0) - V.min(0))

        def distances(placed):
            return np.array([np.linalg.norm(np.subtract(placed[t["name"]], t["head"])) / diagonal
                             for t, w in zip(truth, weighted) if w])

        before = distances({b["name"]: b["head"] for b in start})
        try:
            r = graphcvt.fit_bones(V, T, start, gamma=args.gamma, keep_rest_shape=args.keep_shape, threads=1,
                                   model=args.model, shape_weight=args.shape_weight, axial_weight=args.axial_weight,
                                   pose_weight=args.pose_weight, max_iterations=args.max_iterations,
                                   h_fraction=args.h_fraction, max_rounds=args.max_rounds,
                                   align=args.align, mirror=not args.no_mirror,
                                   **({} if args.cell_reach is None else dict(cell_reach=args.cell_reach)))
        except (ValueError, RuntimeError) as error:
            failures += 1
            print(f"{name[-60:]:60s} failed: {error}", flush=True)
            continue
        after = distances({n: head for n, (head, tail) in r["bones"].items()})
        artist = heaviest_bone(args.data / f"{name}.json")
        share = vertex_share(r, artist)
        start_shares.append(segmentation_share(V, T, start, artist))
        own = [dict(b) for b in truth]
        artist_shares.append(segmentation_share(V, T, own, artist))
        starts.append(before.mean())
        ends.append(after.mean())
        within.append(np.mean(after <= 0.05))
        shares.append(share)
        print(f"{name[-60:]:60s} {100 * before.mean():6.2f} -> {100 * after.mean():6.2f}  {r['seconds']:.1f}s"
              f"  J5 {100 * within[-1]:5.1f}%  S {100 * share:5.1f}% (start {100 * start_shares[-1]:5.1f}%, artist's"
              f" {100 * artist_shares[-1]:5.1f}%)" + (f"  from {source}" if source != name else ""),
              flush=True)
    better = sum(e < s for s, e in zip(starts, ends))
    print(f"closer than the start: {better} of {len(ends)}; mean J {100 * np.mean(starts):.2f}% -> "
          f"{100 * np.mean(ends):.2f}%, median end {100 * np.median(ends):.2f}%; mean J5 {100 * np.mean(within):.1f}%, "
          f"mean S {100 * np.mean(shares):.1f}% (start {100 * np.mean(start_shares):.1f}%, artist's skeleton "
          f"{100 * np.mean(artist_shares):.1f}%; more than 5 points below the artist's on "
          f"{sum(s < a - 0.05 for s, a in zip(shares, artist_shares))}); failures {failures}")
    far = [(s, e) for s, e in zip(starts, ends) if s >= 0.03]
    if far:
        print(f"starting at 3% or more: {len(far)} cases, mean J {100 * np.mean([s for s, _ in far]):.2f}% -> "
              f"{100 * np.mean([e for _, e in far]):.2f}% (x{np.mean([e for _, e in far]) / np.mean([s for s, _ in far]):.2f}); "
              f"ending more than 0.5 points of D worse than the start: {sum(e > s + 0.005 for s, e in zip(starts, ends))}")


if __name__ == "__main__":
    main()
