"""graphcvt-fit: a real character end to end, and one-line errors with a non-zero exit."""
import json
import subprocess

import numpy as np


def run(cli, *args, cwd=None):
    return subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=600, cwd=cwd)


def test_fits_the_bundled_character(cli, character, tmp_path):
    mesh, skeleton = character
    out = tmp_path / "result.json"
    r = run(cli, mesh, skeleton, "-o", out)
    assert r.returncode == 0, r.stderr
    result = json.loads(out.read_text())
    joints = json.loads(skeleton.read_text())["joints"]
    assert set(result["bones"]) == {j["name"] for j in joints}
    assert len(result["vertex_labels"]) == json.loads(skeleton.read_text())["stats"]["vertices"]
    assert 0 <= min(result["vertex_labels"]) and max(result["vertex_labels"]) < len(result["bone_names"])
    for label, pairs in zip(result["vertex_labels"], result["vertex_weights"]):
        assert pairs[0][0] == label and 1 <= len(pairs) <= 4
        assert abs(sum(w for _, w in pairs) - 1) < 1e-9
    assert result["iterations"] > 0 and result["seconds"] > 0
    assert result["energy_history"][-1] < result["energy_history"][0]
    assert np.isfinite([b["head"] + b["tail"] for b in result["bones"].values()]).all()
    assert result["mirror_axis"] == 0  # the human is its own mirror image across x = 0


def test_no_mirror_leaves_the_fit_as_it_comes(cli, character, tmp_path):
    mesh, skeleton = character
    out = tmp_path / "result.json"
    r = run(cli, mesh, skeleton, "-o", out, "--model", "centring", "--no-mirror")
    assert r.returncode == 0, r.stderr
    result = json.loads(out.read_text())
    assert result["mirror_axis"] == -1
    left, right = result["bones"]["UpperArm.L"]["tail"], result["bones"]["UpperArm.R"]["tail"]
    assert abs(left[0] + right[0]) > 1e-6  # the artist's rig is not exactly symmetric, nor is its fit


def test_weights_only_keeps_the_bones_and_follows_the_artists_weights(cli, character, tmp_path):
    """--weights-only (either model) writes the bones back as they came and groups the vertices: with the artist's own
    rig, 9 in 10 of them go to the bone the artist weighted most (docs/accuracy.md, "Segmentation against bone
    heat")."""
    mesh, skeleton = character
    document = json.loads(skeleton.read_text())
    names = [j["name"] for j in document["joints"]]
    artist = [names[max(w, key=lambda pair: pair[1])[0]] if w else None for w in document["skin"]["weights"]]
    for model in ("centring", "paper"):
        out = tmp_path / f"{model}.json"
        r = run(cli, mesh, skeleton, "-o", out, "--weights-only", "--model", model)
        assert r.returncode == 0, r.stderr
        result = json.loads(out.read_text())
        assert result["iterations"] == 0
        for j in document["joints"]:
            assert result["bones"][j["name"]]["head"] == j["head"] and result["bones"][j["name"]]["tail"] == j["tail"]
        ours = [result["bone_names"][label] for label in result["vertex_labels"]]
        assert np.mean([a == o for a, o in zip(artist, ours) if a is not None]) > 0.9


def test_align_brings_a_small_rig_placed_off_centre_back(cli, character, tmp_path):
    """--align moves the rig as a whole first: the artist's rig scaled 0.6 about the mesh's middle and lifted by a
    tenth of the height comes back nearer its artist's joints with it than without it."""
    mesh, skeleton = character
    document = json.loads(skeleton.read_text())
    low, high = np.array(document["stats"]["bbox_min"]), np.array(document["stats"]["bbox_max"])
    middle, lift = (low + high) / 2, np.array([0, 0, 0.1 * (high[2] - low[2])])
    artist = {j["name"]: np.array(j["head"]) for j in document["joints"]}
    for j in document["joints"]:
        for end in ("head", "tail"):
            j[end] = list(middle + 0.6 * (np.array(j[end]) - middle) + lift)
    moved = tmp_path / "moved.json"
    moved.write_text(json.dumps(document))

    def error(*flags):
        out = tmp_path / "result.json"
        r = run(cli, mesh, moved, "-o", out, "--model", "centring", "--pose-weight", "1", *flags)
        assert r.returncode == 0, r.stderr
        heads = {name: np.array(b["head"]) for name, b in json.loads(out.read_text())["bones"].items()}
        return np.mean([np.linalg.norm(heads[name] - artist[name]) for name in artist]) / np.linalg.norm(high - low)

    start = np.mean([np.linalg.norm(np.array(j["head"]) - artist[j["name"]]) for j in document["joints"]])
    start /= np.linalg.norm(high - low)
    aligned, unaligned = error("--align"), error()
    assert aligned < 0.5 * unaligned and aligned < 0.3 * start, (start, aligned, unaligned)


def test_reference_method_gives_the_same_first_energy(cli, character, tmp_path):
    mesh, skeleton = character
    for method in ("fast", "reference"):
        assert run(cli, mesh, skeleton, "--method", method, "--max-iterations", "1", "-o", tmp_path / f"{method}.json").returncode == 0
    fast = json.loads((tmp_path / "fast.json").read_text())["energy_history"][0]
    reference = json.loads((tmp_path / "reference.json").read_text())["energy_history"][0]
    assert abs(fast - reference) <= 1e-9 * abs(reference)


def one_line_error(r, text):
    assert r.returncode != 0
    lines = [line for line in r.stderr.splitlines() if line.startswith("graphcvt-fit: error:")]
    assert len(lines) == 1 and text in lines[0], r.stderr


def test_missing_mesh(cli, character, tmp_path):
    one_line_error(run(cli, tmp_path / "nope.obj", character[1]), "does not exist")


def test_malformed_skeleton(cli, character, tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{ not json")
    one_line_error(run(cli, character[0], bad), "bad.json")


def test_mesh_without_volume(cli, character, tmp_path):
    plane = tmp_path / "plane.obj"
    plane.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n")
    one_line_error(run(cli, plane, character[1]), "no volume")


def test_an_output_that_cannot_be_written_is_refused_before_the_fit(cli, character, tmp_path):
    """Found before the fit, not after it (which on a big mesh is minutes); an output that exists keeps its
    contents when the fit then fails, and a check that made the file removes it."""
    blocked = tmp_path / "file"
    blocked.write_text("")
    r = run(cli, *character, "-o", blocked / "result.json")
    one_line_error(r, f"cannot write '{blocked / 'result.json'}'")
    assert "fitted" not in r.stderr
    kept = tmp_path / "kept.json"
    kept.write_text("mine\n")
    one_line_error(run(cli, tmp_path / "nope.obj", character[1], "-o", kept), "does not exist")
    assert kept.read_text() == "mine\n"
    one_line_error(run(cli, tmp_path / "nope.obj", character[1], "-o", tmp_path / "new.json"), "does not exist")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file", "kept.json"]
    link = tmp_path / "link.json"  # a dangling link: the check had made its target and removed the link
    link.symlink_to(tmp_path / "target.json")
    one_line_error(run(cli, tmp_path / "nope.obj", character[1], "-o", link), "does not exist")
    assert link.is_symlink() and not (tmp_path / "target.json").exists()


def usage_error(r, text):
    """A usage error: exit 2 and one line on stderr, the usage itself left to --help."""
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert r.stderr.count("\n") == 1 and r.stderr.startswith("graphcvt-fit: error:"), r.stderr
    assert text in r.stderr and r.stderr.rstrip().endswith("(see --help)"), r.stderr


def test_bad_option_values_are_one_line_usage_errors(cli, character):
    mesh, skeleton = character
    usage_error(run(cli, mesh, skeleton, "--gamma", "abc"), "--gamma needs a number, got 'abc'")
    for flag in ("--gamma", "--h", "--h-fraction", "--pose-weight", "--cell-reach", "--threads", "--max-iterations"):
        usage_error(run(cli, mesh, skeleton, flag, ""), f"{flag} needs a number, got ''")  # '' was read as 0
        usage_error(run(cli, mesh, skeleton, flag, "2x"), f"{flag} needs a number, got '2x'")
    usage_error(run(cli, mesh, skeleton, "--gamma", "1e999"), "--gamma is out of range, got '1e999'")
    usage_error(run(cli, mesh, skeleton, "--gamma", "nan"), "--gamma needs a number, got 'nan'")
    # values the library refuses are usage errors too, found before any file is read (they had exited 1)
    usage_error(run(cli, mesh, skeleton, "--cell-reach", "-1"), "cell_reach must be finite and non-negative")
    usage_error(run(cli, "nope.obj", skeleton, "--gamma", "-1"), "gamma must be finite and non-negative")
    usage_error(run(cli, mesh, skeleton, "--h-fraction", "0"), "h_fraction must be finite and positive")
    usage_error(run(cli, mesh, skeleton, "--h", "0"), "--h must be positive")
    usage_error(run(cli, mesh, skeleton, "--method", "slow"), "unknown clipping method")
    usage_error(run(cli, mesh, skeleton, "--model", "exact"), "unknown fit model 'exact'")
    usage_error(run(cli, mesh, skeleton, "--segmentation", "voronoi"), "unknown segmentation")
    usage_error(run(cli, mesh), "expected MESH and SKELETON.json")
    usage_error(run(cli, mesh, skeleton, "--frobnicate"), "unknown option --frobnicate")
    usage_error(run(cli, *character, "--threads", "99999999999"), "--threads needs a whole number from 0 to")
    usage_error(run(cli, *character, "--max-iterations", "2.5"), "--max-iterations needs a whole number from 1")
    one_line_error(run(cli, *character, "--h", "1e-9"), "sampling interval h = 1e-09 is too small")  # the mesh's units


def test_help_prints_the_usage(cli):
    r = run(cli, "--help")
    assert r.returncode == 0 and r.stdout.startswith("usage: graphcvt-fit MESH SKELETON.json") and "--h-fraction F" in r.stdout


def test_bad_files_are_named_with_what_is_wrong(cli, character, tmp_path):
    empty = tmp_path / "empty.json"
    empty.write_text("\n")
    one_line_error(run(cli, character[0], empty), "empty.json': file is empty")
    overflow = tmp_path / "overflow.json"
    overflow.write_text('{"joints": [{"name": "a", "head": [0, 0, 1e400], "tail": [0, 0, 1]}]}')
    one_line_error(run(cli, character[0], overflow), "overflow.json': malformed JSON")
    before_first = tmp_path / "relative.obj"  # OBJ's relative index -7 with three vertices: before the first
    before_first.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -7\n")
    one_line_error(run(cli, before_first, character[1]), "refers to vertex -4 (0-based)")


def test_a_directory_as_the_skeleton_is_named(cli, character, tmp_path):
    r = run(cli, character[0], tmp_path)
    one_line_error(r, f"skeleton '{tmp_path}': is a directory, not a file")
    assert r.returncode == 1
