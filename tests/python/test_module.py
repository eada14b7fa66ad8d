"""The Python module against known answers: volumes, finite differences, fits, callbacks."""
import json

import numpy as np
import pytest

import graphcvt
from conftest import box


def test_cells_of_points_on_the_axis_are_slabs(slab):
    V, T = slab
    x = np.array([-0.7, -0.2, 0.1, 0.8])
    P = np.stack([x, np.zeros(4), np.zeros(4)], axis=1)
    for method in ("fast", "reference"):
        cells = graphcvt.cells(V, T, P, method=method)
        bounds = np.concatenate([[-1.0], (x[1:] + x[:-1]) / 2, [1.0]])
        np.testing.assert_allclose(cells["mass"], np.diff(bounds) * 0.36, rtol=1e-12)
        np.testing.assert_allclose(cells["centroid"][:, 0], (bounds[1:] + bounds[:-1]) / 2, atol=1e-12)


def test_fast_equals_reference_on_random_points(slab):
    V, T = slab
    P = np.random.default_rng(3).uniform([-1, -0.3, -0.3], [1, 0.3, 0.3], size=(30, 3))
    fast, reference = graphcvt.cells(V, T, P), graphcvt.cells(V, T, P, method="reference")
    for key in ("mass", "centroid", "energy"):
        np.testing.assert_allclose(fast[key], reference[key], rtol=1e-9, atol=1e-12)
    assert fast["mass"].sum() == pytest.approx(2 * 0.6 * 0.6, rel=1e-9)


def test_read_mesh_gives_the_bundled_characters_counts(character):
    V, T = graphcvt.read_mesh(str(character[0]))
    stats = __import__("json").loads(character[1].read_text())["stats"]
    assert V.shape == (stats["vertices"], 3) and T.shape == (stats["triangles"], 3)
    assert T.min() >= 0 and T.max() < V.shape[0]
    with pytest.raises(RuntimeError, match="does not exist"):
        graphcvt.read_mesh(str(character[0]) + ".missing.obj")


def test_all_clipping_methods_agree_on_the_bundled_character(character):
    V, T = graphcvt.read_mesh(str(character[0]))
    P = np.random.default_rng(5).uniform(V.min(0), V.max(0), size=(40, 3))
    reference = graphcvt.cells(V, T, P, method="reference")
    for method in ("fast", "pipeline"):
        cells = graphcvt.cells(V, T, P, method=method)
        np.testing.assert_allclose(cells["mass"], reference["mass"], rtol=0, atol=1e-9 * reference["mass"].sum())
        np.testing.assert_allclose(cells["energy"], reference["energy"], rtol=0, atol=1e-9 * reference["energy"].sum())
    edge, lam = graphcvt.sample(P[:3], np.array([[0, 1], [1, 2]]), 0.2)
    F_local, g_local = graphcvt.energy(V, T, P[:3], np.array([[0, 1], [1, 2]]), edge, lam, method="pipeline")
    F_ref, g_ref = graphcvt.energy(V, T, P[:3], np.array([[0, 1], [1, 2]]), edge, lam, method="reference")
    assert F_local == pytest.approx(F_ref, rel=1e-9)
    np.testing.assert_allclose(g_local, g_ref, rtol=0, atol=1e-9 * np.abs(g_ref).max())


def test_energy_gradient_matches_finite_differences(slab, chain):
    V, T = slab
    X, E = chain
    edge, lam = graphcvt.sample(X, E, 0.1)
    F, grad = graphcvt.energy(V, T, X, E, edge, lam, gamma=0.1)
    numeric = np.zeros_like(X)
    step = 1e-6
    for i in range(X.shape[0]):
        for k in range(3):
            plus, minus = X.copy(), X.copy()
            plus[i, k] += step
            minus[i, k] -= step
            numeric[i, k] = (graphcvt.energy(V, T, plus, E, edge, lam, gamma=0.1)[0]
                             - graphcvt.energy(V, T, minus, E, edge, lam, gamma=0.1)[0]) / (2 * step)
    assert np.linalg.norm(numeric - grad) <= 1e-5 * np.linalg.norm(grad)


def test_energy_is_in_the_callers_units(slab, chain):
    V, T = slab
    X, E = chain
    edge, lam = graphcvt.sample(X, E, 0.1)
    F1, g1 = graphcvt.energy(V, T, X, E, edge, lam)
    F2, g2 = graphcvt.energy(10 * V, T, 10 * X, E, edge, lam)
    assert F2 == pytest.approx(1e5 * F1, rel=1e-9)  # F scales as length^5
    np.testing.assert_allclose(g2, 1e4 * g1, rtol=1e-9, atol=1e-12)


def test_fit_puts_a_chain_on_the_axis_and_reports_its_work(slab, chain):
    V, T = slab
    X, E = chain
    r = graphcvt.fit(V, T, X, E)
    assert np.abs(r.joints[:, 1:]).max() < 0.02
    assert r.iterations == len(r.energy_history) == len(r.gradient_norm_history) > 0
    assert r.energy_history[-1] < r.energy_history[0]
    assert r.samples.shape == (len(r.sample_edge), 3)
    assert r.sample_mass.sum() == pytest.approx(0.72, rel=1e-9)
    assert r.vertex_labels.shape == (V.shape[0],)
    assert r.seconds > 0


def test_fixed_joints_stay(slab, chain):
    V, T = slab
    X, E = chain
    r = graphcvt.fit(V, T, X, E, fixed=[0])
    np.testing.assert_array_equal(r.joints[0], X[0])


def test_a_joint_no_segment_uses_stays_in_either_model(slab, chain):
    """Outside the mesh, it had been moved inside by the centring fit's last step, as a bone's end is."""
    V, T = slab
    X, E = chain
    X = np.vstack([X, [1.5, 0.5, 0.5]])
    for model in ("paper", "centring"):
        np.testing.assert_array_equal(graphcvt.fit(V, T, X, E, model=model).joints[3], X[3], err_msg=model)


def test_progress_can_cancel_and_its_errors_propagate(slab, chain):
    V, T = slab
    X, E = chain
    calls = []
    r = graphcvt.fit(V, T, X, E, progress=lambda rnd, it, f: calls.append(it) or len(calls) < 2)
    assert r.cancelled and len(calls) == 2
    np.testing.assert_array_equal(r.joints, X)

    watched = []  # a callback that returns nothing only watches: the fit runs to its end
    r = graphcvt.fit(V, T, X, E, progress=lambda rnd, it, f: watched.append(it))
    assert not r.cancelled and len(watched) == r.iterations == graphcvt.fit(V, T, X, E).iterations > 2

    def broken(rnd, it, f):
        raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        graphcvt.fit(V, T, X, E, progress=broken)


def test_progress_answers_are_read_as_python_conditions_by_either_model(slab):
    """None or any true answer goes on, any false one cancels, alike in both models: 'no' and [1] stopped the paper
    model after 3 iterations uncancelled, and the centring model raised "Unable to cast Python instance"."""
    V, T = slab
    bones = two_bone_arm()[:2]
    for model in ("paper", "centring"):
        full = graphcvt.fit_bones(V, T, bones, model=model, threads=1)
        for answer in (None, True, 1, 0.5, "no", [1]):
            r = graphcvt.fit_bones(V, T, bones, model=model, threads=1, progress=lambda rnd, it, f: answer)
            assert not r["cancelled"] and r["iterations"] == full["iterations"] > 3, (model, answer)
        for answer in (False, 0, 0.0, "", []):
            calls = []
            r = graphcvt.fit_bones(V, T, bones, model=model, threads=1,
                                   progress=lambda rnd, it, f: calls.append(it) or answer)
            assert r["cancelled"] and len(calls) == 1, (model, answer)
            assert r["bones"]["upper"][1].tolist() == bones[0]["tail"], (model, answer)  # the bones as they came


def test_a_null_tail_is_a_zero_length_bone_as_in_the_skeleton_json(slab):
    """tail=None, as a null tail in graphcvt-fit's JSON (docs/formats.md): a zero-length bone, not fitted, that
    follows its fitted parent."""
    V, T = slab
    bones = two_bone_arm()
    bones[2].update(tail=None, deform=True)  # a deforming bone, left out of the fit for its zero length alone
    r = graphcvt.fit_bones(V, T, bones, threads=1)
    head, tail = r["bones"]["ik_target"]
    np.testing.assert_array_equal(head, tail)
    assert "ik_target" not in r["bone_names"] and np.isfinite(head).all()


def two_bone_arm():
    return [
        dict(name="upper", parent=None, head=[-0.8, 0.1, 0.0], tail=[0.0, -0.1, 0.0], connected=False, deform=True),
        dict(name="lower", parent="upper", head=[0.0, -0.1, 0.0], tail=[0.7, 0.1, 0.0], connected=True, deform=True),
        dict(name="ik_target", parent="lower", head=[0.7, 0.1, 0.0], tail=[0.7, 0.1, 0.2], deform=False),
    ]


def test_fit_bones_moves_bones_into_the_slab_and_labels_every_vertex(slab):
    V, T = slab
    r = graphcvt.fit_bones(V, T, two_bone_arm())
    assert r["bone_names"] == ["upper", "lower"]
    assert set(r["bones"]) == {"upper", "lower", "ik_target"}
    head, tail = r["bones"]["lower"]
    np.testing.assert_array_equal(head, r["bones"]["upper"][1])  # still connected
    assert abs(tail[1]) < 0.02
    assert r["vertex_labels"].shape == (V.shape[0],)
    assert set(r["vertex_labels"]) <= {0, 1}
    # The helper bone follows "lower" rigidly: same offset from its tail in lower's frame.
    ik_head, ik_tail = r["bones"]["ik_target"]
    assert np.linalg.norm(ik_head - tail) < 1e-9
    assert np.linalg.norm(ik_tail - ik_head) == pytest.approx(0.2 * np.linalg.norm(tail - head) / np.linalg.norm([0.7, 0.2, 0]), rel=1e-6)


def test_a_fixed_bone_stays_and_gets_a_group(slab):
    """fixed=True (Selected Bones' unselected bones): the bone takes part and stays; the joint it shares with a free
    bone moves."""
    V, T = slab
    bones = two_bone_arm()
    bones[0]["fixed"] = True
    r = graphcvt.fit_bones(V, T, bones, model="centring", threads=1)
    head, tail = r["bones"]["upper"]
    np.testing.assert_allclose(head, bones[0]["head"], atol=1e-12)
    assert np.linalg.norm(tail - np.array(bones[0]["tail"])) > 1e-3  # "lower" ends there, and is free
    assert r["bone_names"] == ["upper", "lower"] and 0 in set(r["vertex_labels"])


def test_results_identical_for_one_and_two_threads(slab, chain):
    V, T = slab
    X, E = chain
    a, b = graphcvt.fit(V, T, X, E, threads=1), graphcvt.fit(V, T, X, E, threads=2)
    np.testing.assert_array_equal(a.joints, b.joints)
    np.testing.assert_array_equal(a.energy_history, b.energy_history)


def test_segment_labels_give_each_vertex_its_nearest_samples_segment():
    V1, T1 = box([0, 0, 0], [1, 2, 1])
    V2, T2 = box([3, 0, 0], [4, 2, 1])
    V, T = np.vstack([V1, V2]), np.vstack([T1, T2 + len(V1)])
    X = np.array([[0.5, 0.2, 0.5], [0.5, 1.8, 0.5], [3.5, 0.2, 0.5], [3.5, 1.8, 0.5]])
    E = np.array([[0, 1], [2, 3]])
    for segmentation in ("cells", "heat"):
        labels = graphcvt.segment_labels(V, T, X, E, segmentation=segmentation, h=0.1)
        assert labels.tolist() == [0] * len(V1) + [1] * len(V2)
        with pytest.raises(ValueError, match="out of range"):
            graphcvt.segment_labels(V, T + 100, X, E, segmentation=segmentation, h=0.1)
    with pytest.raises(ValueError, match="unknown segmentation"):
        graphcvt.segment_labels(V, T, X, E, segmentation="voronoi")
    with pytest.raises(ValueError, match="h finite and positive"):
        graphcvt.segment_labels(V, T, X, E, segmentation="cells")


def test_heat_segmentation_follows_the_artists_weights_on_the_bundled_human(character):
    """With the artist's own joints, the share of vertices whose segment is the artist's heaviest bone (S of
    docs/accuracy.md): heat measures 93.2% here (Blender's bone heat 93.3%), the nearest sample's cells 83.7%."""
    mesh, rig = character
    V, T = graphcvt.read_mesh(str(mesh))
    document = json.loads(rig.read_text())
    joints = document["joints"]
    weights = document["skin"]["weights"]
    carried = sorted({j for vertex in weights for j, w in vertex if w > 0})
    X = np.array([end for j in carried for end in (joints[j]["head"], joints[j]["tail"])])
    E = np.arange(2 * len(carried)).reshape(-1, 2)
    heaviest = np.array([max(vertex, key=lambda jw: jw[1])[0] for vertex in weights])
    share = {segmentation: np.mean(np.array(carried)[graphcvt.segment_labels(
        V, T, X, E, segmentation=segmentation, h=0.02 * np.linalg.norm(V.max(0) - V.min(0)))] == heaviest)
        for segmentation in ("heat", "cells")}
    assert share["heat"] > 0.9
    assert share["heat"] > share["cells"] + 0.04


def test_automatic_segmentation_is_heat_up_to_the_limit_and_cells_above_with_a_warning(slab, chain):
    V, T = slab
    X, E = chain
    small = graphcvt.fit(V, T, X, E, model="centring", threads=1)
    heat = graphcvt.fit(V, T, X, E, model="centring", threads=1, segmentation="heat")
    np.testing.assert_array_equal(small.vertex_labels, heat.vertex_labels)
    assert not any("nearest sample" in w for w in small.warnings)
    # 150,000 more vertices that no triangle uses, on the slab's axis: over the limit, so the cells label them
    x = np.linspace(-0.95, 0.95, 150_000)
    big_V = np.vstack([V, np.stack([x, np.zeros_like(x), np.zeros_like(x)], axis=1)])
    big = graphcvt.fit(big_V, T, X, E, model="centring", threads=1)
    assert any("vertex groups by nearest sample" in w for w in big.warnings)
    cells = graphcvt.segment_labels(big_V, T, big.joints, E, segmentation="cells", h=0.02 * np.linalg.norm([2, .6, .6]))
    np.testing.assert_array_equal(big.vertex_labels, cells)


def test_fit_bones_gives_each_vertex_up_to_four_weights_led_by_its_label(character):
    mesh, rig = character
    V, T = graphcvt.read_mesh(str(mesh))
    joints = json.loads(rig.read_text())["joints"]
    bones = [dict(name=j["name"], parent=None if j["parent"] is None else joints[j["parent"]]["name"],
                  head=j["head"], tail=j["tail"], connected=j["use_connect"], deform=j["use_deform"]) for j in joints]
    for segmentation in ("heat", "cells"):
        r = graphcvt.fit_bones(V, T, bones, model="paper", move_joints=False, segmentation=segmentation)
        groups, weights = r["vertex_weight_groups"], r["vertex_weights"]
        assert groups.shape == weights.shape == (len(V), 4)
        np.testing.assert_array_equal(groups[:, 0], r["vertex_labels"])
        np.testing.assert_allclose(weights.sum(axis=1), 1.0, atol=1e-12)
        assert ((groups < 0) == (weights == 0)).all() and (groups < len(r["bone_names"])).all()
        blended = (groups[:, 1] >= 0).mean()
        assert (blended > 0.2) if segmentation == "heat" else (blended == 0)


def test_weights_only_keeps_every_bone_in_either_model(character):
    """move_joints=False (the add-on's Move Bones off): the bones come back as they went in, bit for bit, and the
    groups are the same for both models. The centring model used to ignore it and fit the rig first."""
    mesh, rig = character
    V, T = graphcvt.read_mesh(str(mesh))
    joints = json.loads(rig.read_text())["joints"]
    bones = [dict(name=j["name"], parent=None if j["parent"] is None else joints[j["parent"]]["name"],
                  head=j["head"], tail=j["tail"], connected=j["use_connect"], deform=j["use_deform"]) for j in joints]
    by_model = {model: graphcvt.fit_bones(V, T, bones, model=model, move_joints=False, threads=1)
                for model in ("paper", "centring")}
    for r in by_model.values():
        assert r["iterations"] == 0
        for j in joints:
            np.testing.assert_array_equal(np.array(r["bones"][j["name"]]), [j["head"], j["tail"]], err_msg=j["name"])
    np.testing.assert_array_equal(by_model["paper"]["vertex_labels"], by_model["centring"]["vertex_labels"])
    np.testing.assert_array_equal(by_model["paper"]["vertex_weights"], by_model["centring"]["vertex_weights"])


def test_weights_only_says_when_most_bones_lie_outside_the_mesh(character):
    """An armature left beside the character still gets its groups, from whichever bones are nearest, with a
    warning; the artist's rig where it stands (13 of its 42 bones, helpers and ends, lie outside) gets none."""
    mesh, rig = character
    V, T = graphcvt.read_mesh(str(mesh))
    joints = json.loads(rig.read_text())["joints"]
    shift = np.array([0.3 * np.linalg.norm(V.max(0) - V.min(0)), 0, 0])

    def warnings(offset):
        bones = [dict(name=j["name"], parent=None if j["parent"] is None else joints[j["parent"]]["name"],
                      head=list(np.add(j["head"], offset)), tail=list(np.add(j["tail"], offset))) for j in joints]
        return graphcvt.fit_bones(V, T, bones, move_joints=False, threads=1)["warnings"]

    assert not any("outside the mesh" in w for w in warnings(0 * shift))
    assert "33 of 42 bones lie wholly outside the mesh: the vertices go to the nearest bones, which may not be " \
           "theirs (is the armature placed on the character?)" in warnings(shift)


def test_weights_only_weights_bones_far_beyond_where_cells_can_be_computed(slab):
    """A run that moves no joint computes no cells: its groups need only the samples. It had computed the final
    cells anyway, and refused bones a million mesh sizes off with a message about cells, which the heat weights."""
    V, T = slab
    for x in (5.0, 5e9):
        bones = [dict(name="a", head=(x, 0, 0), tail=(x, 0, 0.1)), dict(name="b", parent="a", head=(x, 0, 0.1),
                                                                         tail=(x, 0, 0.2), connected=True)]
        r = graphcvt.fit_bones(V, T, bones, move_joints=False, threads=1)
        assert r["iterations"] == 0 and len(r["vertex_labels"]) == len(V), x
        assert np.isfinite(r["vertex_weights"]).all() and np.allclose(r["vertex_weights"].sum(1), 1), x
        assert any("outside the mesh" in w for w in r["warnings"]), x


def test_a_bone_on_another_bones_ends_is_named_since_it_gets_no_vertices(character):
    """The graph has one segment per pair of joints: a copy of the Head on the Head's ends shares its segment, and
    its group stayed empty without a word."""
    mesh, rig = character
    V, T = graphcvt.read_mesh(str(mesh))
    joints = json.loads(rig.read_text())["joints"]
    bones = [dict(name=j["name"], parent=None if j["parent"] is None else joints[j["parent"]]["name"],
                  head=j["head"], tail=j["tail"], connected=j["use_connect"], deform=j["use_deform"]) for j in joints]
    assert not any("lies on bone" in w for w in graphcvt.fit_bones(V, T, bones, move_joints=False)["warnings"])
    head = next(b for b in bones if b["name"] == "Head")
    r = graphcvt.fit_bones(V, T, bones + [dict(head, name="Head.copy")], move_joints=False)
    assert "bone 'Head.copy' lies on bone 'Head' (the same two ends): it gets no vertices" in r["warnings"]
    k = r["bone_names"].index("Head.copy")
    assert not (r["vertex_weight_groups"] == k).any()


def test_faces_across_tells_a_rig_turned_a_quarter_from_one_turned_a_half(character):
    """The bundled human's rig faces as its mesh does; turned a quarter about z its left-right axis is the mesh's
    front-back one (Align First would turn it back), turned a half it is along the mesh's own again."""
    mesh, rig = character
    V, T = graphcvt.read_mesh(str(mesh))
    joints = json.loads(rig.read_text())["joints"]
    middle = (V.min(0) + V.max(0)) / 2

    def turned(degrees):
        a = np.radians(degrees)
        R = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
        return [dict(name=j["name"], parent=None if j["parent"] is None else joints[j["parent"]]["name"],
                     head=list(middle + R @ (np.array(j["head"]) - middle)),
                     tail=list(middle + R @ (np.array(j["tail"]) - middle))) for j in joints]

    assert [graphcvt.faces_across(V, T, turned(d)) for d in (0, 90, -90, 180)] == [False, True, True, False]


def test_align_first_survives_a_trial_step_that_collapses_a_segment(character):
    """The paper's Align First (axis scales exp(s) and a translation) from the bundled rig shifted 0.7 of the diagonal
    along x: an L-BFGS trial step shrinks a scale until two joints coincide. That step is refused and the best joints
    kept (it had stopped the fit with "segment 3 has zero length")."""
    V, T = graphcvt.read_mesh(str(character[0]))
    joints = json.loads(character[1].read_text())["joints"]
    shift = np.array([0.7 * np.linalg.norm(V.max(0) - V.min(0)), 0, 0])
    bones = [dict(name=j["name"], parent=None if j["parent"] is None else joints[j["parent"]]["name"],
                  head=list(np.add(j["head"], shift)), tail=list(np.add(j["tail"], shift))) for j in joints]
    r = graphcvt.fit_bones(V, T, bones, model="paper", align=True, threads=1)
    assert "an L-BFGS trial step collapsed a segment; the best joints seen were kept" in r["warnings"]
    heads = np.array([head for head, _ in r["bones"].values()])
    assert np.isfinite(heads).all() and (heads[:, 0] < V[:, 0].max()).all()  # drawn back into the mesh's x range
    assert abs(np.asarray(r["vertex_weights"]).sum(1) - 1).max() < 1e-9


def test_a_thread_count_beyond_cs_int_asks_for_all_there_are(character):
    """threads=2**40 (a Python int beyond C++'s int) gives the same fit as one thread; it was a TypeError."""
    V, T = graphcvt.read_mesh(str(character[0]))
    joints = json.loads(character[1].read_text())["joints"]
    bones = [dict(name=j["name"], parent=None if j["parent"] is None else joints[j["parent"]]["name"],
                  head=j["head"], tail=j["tail"]) for j in joints]
    many, one = (graphcvt.fit_bones(V, T, bones, model="centring", threads=n) for n in (2**40, 1))
    np.testing.assert_array_equal(many["joints"], one["joints"])
    np.testing.assert_array_equal(many["vertex_labels"], one["vertex_labels"])
