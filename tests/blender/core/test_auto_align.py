# SPDX-License-Identifier: GPL-3.0-or-later
"""core.auto_align: Align First's Auto places an armature clearly off the meshes on their bounding box, turns one
that faces across them, and leaves one placed on them."""

import numpy as np
import pytest

from addon_source import module

auto_align = module("core.auto_align")

BOX = np.array([[x, y, z] for x in (0, 1) for y in (0, 0.4) for z in (0, 2)], dtype=np.float64)  # a mesh's corners
MIDDLE = BOX.mean(axis=0)


def placed(scale, shift=(0, 0, 0)):
    return MIDDLE + scale * (BOX - MIDDLE) + np.asarray(shift)


@pytest.mark.parametrize("joints, moved", [
    (placed(0.8), False),                                # on the character, a little smaller, as a rig is
    (placed(0.62), False), (placed(1.55), False),        # within the size range
    (placed(0.5), True), (placed(2.0), True),            # half or twice the size
    (placed(0.3, (-0.3, 0, -0.7)), True),                # as a metarig is added: at the origin, small
    (placed(0.8, (0, 0, 0.6)), True),                    # lifted by more than a quarter of the diagonal
])
def test_auto_places_on_the_box_only_an_armature_clearly_off(joints, moved):
    placement = auto_align.first_placement("AUTO", joints, BOX)
    assert not placement.align and (placement.note is not None) == moved == placement.moves()
    ends = np.array([placement.placed(point) for point in joints])
    if moved:
        assert placement.note.startswith("Align First (Auto): the armature was ")
        np.testing.assert_allclose(ends.min(axis=0), BOX.min(axis=0), atol=1e-12)  # the box exactly
        np.testing.assert_allclose(ends.max(axis=0), BOX.max(axis=0), atol=1e-12)
    else:
        assert np.array_equal(ends, joints)  # bit for bit


def test_auto_aligns_an_armature_that_faces_across_once_placed():
    asked = []

    def across(placement):
        asked.append(placement.scale)
        return True

    placement = auto_align.first_placement("AUTO", placed(0.8), BOX, across)
    assert placement.align and placement.note.startswith("Align First (Auto): the armature faced across the meshes")
    placement = auto_align.first_placement("AUTO", placed(0.25), BOX, across)
    assert placement.align and asked == [1.0, pytest.approx(4.0)]  # asked of the placed armature
    assert auto_align.first_placement("ON", placed(0.8), BOX, across).align and len(asked) == 2


def test_on_and_off_are_kept_and_anything_else_is_refused():
    on, off = auto_align.first_placement("ON", placed(0.8), BOX), auto_align.first_placement("OFF", placed(0.1), BOX)
    assert (on.align, on.scale, on.note) == (True, 1.0, None) and (off.align, off.scale, off.note) == (False, 1.0, None)
    with pytest.raises(ValueError, match="Align First must be one of AUTO, ON, OFF, not 'YES'"):
        auto_align.first_placement("YES", placed(1), BOX)


def test_a_rig_that_stands_on_its_legs_is_scaled_to_the_height_and_stood_on_the_floor():
    """Given the rig's own up, Auto scales an armature clearly off to the meshes' height along it (not to their
    diagonal: a metarig's lowered arms make its box narrower than a T-posed character's) and stands its lowest
    joint on their floor, the middles across on one another; placed on the character, it is left as it is."""
    rig = np.array([[-0.2, 0, 0], [0.2, 0, 0], [0, 0.1, 1.0], [-0.3, 0, 0.8], [0.3, 0, 0.8]]) * 0.3 + (2, 1, -1)
    placement = auto_align.first_placement("AUTO", rig, BOX, up=(0, 0, 1))
    assert placement.note.endswith("it was scaled to their height and stood on their floor first")
    ends = np.array([placement.placed(point) for point in rig])
    assert np.ptp(ends[:, 2]) == pytest.approx(2.0) and ends[:, 2].min() == pytest.approx(0.0)
    np.testing.assert_allclose((ends.min(axis=0) + ends.max(axis=0))[:2] / 2, MIDDLE[:2], atol=1e-12)
    assert placement.scale == pytest.approx(2.0 / 0.3)  # the box's diagonal would have given another
    # turned: its up along x, the meshes lying along it
    turned = auto_align.first_placement("AUTO", rig[:, [2, 1, 0]], BOX[:, [2, 1, 0]], up=(1, 0, 0))
    np.testing.assert_allclose([turned.placed(point) for point in rig[:, [2, 1, 0]]], ends[:, [2, 1, 0]], atol=1e-12)
    assert not auto_align.first_placement("AUTO", placed(0.8), BOX, up=(0, 0, 1)).moves()
    flat = auto_align.first_placement("AUTO", rig * (1, 1, 0), BOX, up=(0, 0, 1))  # no height: on the box
    assert flat.note.endswith("placed on their bounding box first")
