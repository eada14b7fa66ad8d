# SPDX-License-Identifier: GPL-3.0-or-later
"""A metarig's wrists moved to where the character's arms narrow before the hands: core.wrists, on box characters."""
import numpy as np
import pytest

from addon_source import module
from test_arm_tops import ARMS, LEGS, UP, character, metarig_bones, soup

arm_tops = module("core.arm_tops")
wrists = module("core.wrists")

FOREARM, WRIST, HAND = (0.4, 1.1), (1.1, 1.25), (1.25, 1.6)  # out from the middle, on either side


def pieces(lo, hi, thickness, depth, step=0.05):
    """One side's part of an arm at z = 1.85 from `lo` to `hi` out, as boxes `step` long."""
    edges = np.linspace(lo, hi, int(round((hi - lo) / step)) + 1)
    return [((a, -depth / 2, 1.85 - thickness / 2), (b, depth / 2, 1.85 + thickness / 2))
            for a, b in zip(edges, edges[1:])]


def character_with_hands():
    """character()'s legs, torso and head, and arms held out: a forearm 0.2 thick and deep, a wrist 0.1, a hand 0.3."""
    parts = [((-0.3, -0.1, 0), (-0.1, 0.1, 1)), ((0.1, -0.1, 0), (0.3, 0.1, 1)), ((-0.4, -0.2, 1), (0.4, 0.2, 2)),
             ((-0.5, -0.3, 2), (0.5, 0.3, 3.2))]
    arm = pieces(*FOREARM, 0.2, 0.2) + pieces(*WRIST, 0.1, 0.1, 0.15) + pieces(*HAND, 0.3, 0.3, 0.035)
    mirrored = [((-hi[0], lo[1], lo[2]), (-lo[0], hi[1], hi[2])) for lo, hi in arm]
    return soup(*parts, *arm, *mirrored)


def test_the_wrist_is_the_last_thin_section_before_the_hand():
    V, T = character_with_hands()
    axes = arm_tops.frame(UP, (1, 0, 0))
    diagonal = np.linalg.norm(V.max(0) - V.min(0))
    for side in (1, -1):
        arm = arm_tops.find_arm(V, T, axes, side, diagonal)
        assert arm.torso == pytest.approx(0.4) and arm.reach == pytest.approx(1.6)
        step = (arm.reach - arm.torso) * 0.01  # the sections' spacing
        assert WRIST[1] - step <= wrists.wrist_out(arm, diagonal) < WRIST[1]
        assert wrists.section_width(arm, 0.975, diagonal) == pytest.approx(0.4)  # the forearm: height plus depth
        assert wrists.section_width(arm, 1.43, diagonal) == pytest.approx(0.6)
        assert np.isnan(wrists.section_width(arm, 1.0, diagonal))  # between two boxes: no triangle crosses


def test_an_arm_as_thick_as_its_hand_has_no_wrist():
    V, T = character()  # arms of one thickness to their ends
    axes = arm_tops.frame(UP, (1, 0, 0))
    arm = arm_tops.find_arm(V, T, axes, 1, np.linalg.norm(V.max(0) - V.min(0)))
    assert wrists.wrist_out(arm, np.linalg.norm(V.max(0) - V.min(0))) is None
    bones = metarig_bones(shoulder_height=1.85)
    assert wrists.wrists_to_narrowing(bones, ARMS, LEGS, V, T) == (bones, None)


def test_a_metarigs_forearm_is_lengthened_along_itself_to_the_wrist_and_its_hand_reaches_the_fingertips():
    V, T = character_with_hands()
    bones = metarig_bones(shoulder_height=1.85)
    moved, distance = wrists.wrists_to_narrowing(bones, ARMS, LEGS, V, T)
    assert distance > 0
    before, after = ({b["name"]: b for b in rig} for rig in (bones, moved))
    axes = arm_tops.frame(UP, (1, 0, 0))
    arm = arm_tops.find_arm(V, T, axes, 1, np.linalg.norm(V.max(0) - V.min(0)))
    wrist = wrists.wrist_out(arm, np.linalg.norm(V.max(0) - V.min(0)))
    for side in "LR":
        upper, forearm, hand = (f"{name}.{side}" for name in ("upper_arm", "forearm", "hand"))
        assert after[upper] == before[upper]  # the upper arm and the elbow stay
        elbow, old_wrist = (np.array(before[forearm][end]) for end in ("head", "tail"))
        new_wrist = np.array(after[forearm]["tail"])
        # along the forearm, to the length that puts the wrist there once the arm is straightened from the torso
        upper_length = np.linalg.norm(np.subtract(before[upper]["tail"], before[upper]["head"]))
        np.testing.assert_allclose(new_wrist - elbow, (wrist - 0.4 - upper_length) *
                                   (old_wrist - elbow) / np.linalg.norm(old_wrist - elbow), atol=1e-12)
        assert after[hand]["head"] == after[forearm]["tail"]
        hand_vector = np.subtract(after[hand]["tail"], after[hand]["head"])
        assert np.linalg.norm(hand_vector) == pytest.approx(1.6 - wrist)  # to the fingertips
        old_hand = np.subtract(before[hand]["tail"], before[hand]["head"])
        np.testing.assert_allclose(hand_vector / np.linalg.norm(hand_vector), old_hand / np.linalg.norm(old_hand))
    for name in ("spine", "thigh.L", "shoulder.R"):
        assert after[name] == before[name]


def test_a_hands_fingers_move_with_its_tail():
    """The full metarig's fingers hang from its hand: they move with the hand's tail, their shape kept (the fit then
    draws them back into the hand: the bundled human's finger tips all inside, 84% when they were scaled with the
    hand instead, docs/accuracy.md)."""
    V, T = character_with_hands()
    bones = metarig_bones(shoulder_height=1.85)
    for side, s in (("L", 1), ("R", -1)):
        hand = next(b for b in bones if b["name"] == f"hand.{side}")
        bones.append({"name": f"finger.{side}", "parent": f"hand.{side}", "connected": False,
                      "head": list(np.add(hand["tail"], (s * 0.01, 0, 0))),
                      "tail": list(np.add(hand["tail"], (s * 0.11, 0, -0.02)))})
    moved, _ = wrists.wrists_to_narrowing(bones, ARMS, LEGS, V, T)
    before, after = ({b["name"]: b for b in rig} for rig in (bones, moved))
    for side in "LR":
        shift = np.subtract(after[f"hand.{side}"]["tail"], before[f"hand.{side}"]["tail"])
        assert np.linalg.norm(shift) > 0.05
        for end in ("head", "tail"):
            np.testing.assert_allclose(after[f"finger.{side}"][end], np.add(before[f"finger.{side}"][end], shift),
                                       atol=1e-12)
