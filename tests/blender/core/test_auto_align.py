# SPDX-License-Identifier: GPL-3.0-or-later
"""core.auto_align: Align First's Auto moves an armature clearly off the meshes, and leaves one placed on them."""

import numpy as np
import pytest

from addon_source import module

auto_align = module("core.auto_align")

BOX = np.array([[x, y, z] for x in (0, 1) for y in (0, 0.4) for z in (0, 2)], dtype=np.float64)  # a mesh's corners
MIDDLE = BOX.mean(axis=0)


def placed(scale, shift=(0, 0, 0)):
    return MIDDLE + scale * (BOX - MIDDLE) + np.asarray(shift)


@pytest.mark.parametrize("joints, aligned", [
    (placed(0.8), False),                                # on the character, a little smaller, as a rig is
    (placed(0.62), False), (placed(1.55), False),        # within the size range
    (placed(0.5), True), (placed(2.0), True),            # half or twice the size
    (placed(0.3, (-0.3, 0, -0.7)), True),                # as a metarig is added: at the origin, small
    (placed(0.8, (0, 0, 0.6)), True),                    # lifted by more than a quarter of the diagonal
])
def test_auto_aligns_only_an_armature_clearly_off(joints, aligned):
    align, note = auto_align.align_first("AUTO", joints, BOX)
    assert align == aligned and (note is not None) == aligned
    if aligned:
        assert note.startswith("Align First (Auto): the armature was ")


def test_auto_turns_an_armature_that_faces_across_and_asks_only_where_size_and_place_say_nothing():
    asked = []

    def across():
        asked.append(True)
        return True

    align, note = auto_align.align_first("AUTO", placed(0.8), BOX, across)
    assert align and note.startswith("Align First (Auto): the armature faced across the meshes")
    assert auto_align.align_first("AUTO", placed(0.3), BOX, across)[0] and len(asked) == 1
    assert auto_align.align_first("ON", placed(0.8), BOX, across) == (True, None) and len(asked) == 1


def test_on_and_off_are_kept_and_anything_else_is_refused():
    assert auto_align.align_first("ON", placed(0.8), BOX) == (True, None)
    assert auto_align.align_first("OFF", placed(0.1), BOX) == (False, None)
    with pytest.raises(ValueError, match="Align First must be one of AUTO, ON, OFF, not 'YES'"):
        auto_align.align_first("YES", placed(1), BOX)
