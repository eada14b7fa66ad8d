"""Issue 2's self cases on real characters: each one's own rig, scaled by 0.85 about its bbox centre and every bone
end moved by 2% of the bbox diagonal (tools/accuracy_self_cases.py, seeded per character), is fitted back closer to
the artist's joints than it started by the centring fit. The paper's energy does not do this (docs/accuracy.md)."""
import os
import pathlib
import sys
import zlib

import numpy as np
import pytest

import graphcvt

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools"))
import accuracy_self_cases as cases  # noqa: E402

DATA = pathlib.Path(os.environ.get("GRAPHCVT_DATA_DIR", REPO.parent / "shared" / "data" / "quaternius"))
# A human, a quadruped, a bird, a biped dinosaur, a monster and a fish: the kinds of docs/accuracy.md.
CHARACTERS = ["Animated_Men_Characters_-_Feb_2019__Male_Casual", "Farm_Animals_Animated__-_Jun_2018__Horse",
              "Animals_Pack_-_Oct_2016__Chick", "Dinosaur_Animated_Pack_-_Dec_2018__Trex",
              "Goblin_Animated__Patreon_Exclusive___Goblin", "Fish_Pack_Animated_-_Apr_2018__Shark"]


@pytest.mark.parametrize("name", CHARACTERS)
def test_own_rig_scaled_and_jittered_is_fitted_back_closer(name):
    if not (DATA / f"{name}.obj").exists():
        pytest.skip("shared character data not found")
    V, T = graphcvt.read_mesh(str(DATA / f"{name}.obj"))
    truth, weighted = cases.artist_bones(DATA / f"{name}.json")
    start = [dict(b) for b in truth]
    cases.hang_floating_bones(start)
    cases.perturbed(start, V, np.random.default_rng(zlib.crc32(name.encode())))
    diagonal = np.linalg.norm(V.max(0) - V.min(0))

    def error(heads):
        return np.mean([np.linalg.norm(np.subtract(heads[t["name"]], t["head"])) for t, w in zip(truth, weighted) if w])

    before = error({b["name"]: b["head"] for b in start})
    fit = graphcvt.fit_bones(V, T, start, model="centring", pose_weight=1.0, threads=1)  # it stands as the mesh does
    after = error({n: head for n, (head, tail) in fit["bones"].items()})
    print(f"{name}: J {100 * before / diagonal:.2f}% -> {100 * after / diagonal:.2f}% of the diagonal")
    assert after < before
    assert not fit["cancelled"] and fit["iterations"] > 0
