#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Package the Blender add-on from a build: addon/ + the compiled module + libgraphcvt.so + blender_manifest.toml.

    /usr/bin/python3 tools/build_addon.py [--build-dir build] [--out build/addon]

writes into --out:
    cvt_armature_fit/                            the package folder (legacy add-on: copy it into scripts/addons)
    cvt_armature_fit-VERSION-linux_x64.zip       Blender 4.2+ extension: manifest, __init__.py and module at the
                                                 top (Preferences > Get Extensions > Install from Disk)
    cvt_armature_fit-VERSION-legacy-linux_x64.zip  Blender 3.4+ add-on: the package folder inside
                                                 (Preferences > Add-ons > Install)
"""

import argparse
import ast
import shutil
import sys
import tomllib
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
PACKAGE = "cvt_armature_fit"
MANIFEST = "blender_manifest.toml"
SKIP = shutil.ignore_patterns("__pycache__", "*.pyc")


class BuildError(Exception):
    pass


def version(repo):
    """The manifest's version, checked against bl_info's."""
    manifest = tomllib.loads((repo / MANIFEST).read_text())
    if manifest["id"] != PACKAGE:
        raise BuildError(f"{MANIFEST} has id '{manifest['id']}', the package is '{PACKAGE}'")
    tree = ast.parse((repo / "addon" / "__init__.py").read_text())
    bl_info = next(ast.literal_eval(node.value) for node in tree.body
                   if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", None) == "bl_info")
    legacy = ".".join(map(str, bl_info["version"]))
    if legacy != manifest["version"]:
        raise BuildError(f"bl_info version {legacy} differs from {MANIFEST} version {manifest['version']}")
    return manifest["version"]


def native_files(build_dir):
    """The compiled module and the shared library it loads through RPATH $ORIGIN."""
    modules = sorted((build_dir / "python").glob("graphcvt*.so"))
    libraries = sorted((build_dir / "lib").glob("libgraphcvt.so*"))
    if not modules or not libraries:
        raise BuildError(f"no graphcvt module in {build_dir / 'python'} or no libgraphcvt.so in "
                         f"{build_dir / 'lib'}: build the project first (cmake --build {build_dir})")
    return modules + libraries


def stage(repo, build_dir, out):
    """@return the package folder out/cvt_armature_fit"""
    package = out / PACKAGE
    if package.exists():
        shutil.rmtree(package)
    shutil.copytree(repo / "addon", package, ignore=SKIP)
    shutil.copy2(repo / MANIFEST, package / MANIFEST)
    for path in native_files(build_dir):
        shutil.copy2(path, package / path.name)  # follows symlinks: the zip holds real files
    return package


def write_zip(package, path, prefix):
    files = sorted(p for p in package.rglob("*") if p.is_file())
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as archive:
        for file in files:
            archive.write(file, prefix + file.relative_to(package).as_posix())
    return path


def build(repo=REPO, build_dir=None, out=None):
    """@return {"package": folder, "extension": zip, "legacy": zip}"""
    build_dir = Path(build_dir or repo / "build").resolve()
    out = Path(out or build_dir / "addon").resolve()
    out.mkdir(parents=True, exist_ok=True)
    number = version(repo)
    package = stage(repo, build_dir, out)
    return {
        "package": package,
        "extension": write_zip(package, out / f"{PACKAGE}-{number}-linux_x64.zip", ""),
        "legacy": write_zip(package, out / f"{PACKAGE}-{number}-legacy-linux_x64.zip", PACKAGE + "/"),
    }


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build-dir", type=Path, help="CMake build directory (default: build)")
    parser.add_argument("--out", type=Path, help="where to write the package (default: BUILD_DIR/addon)")
    arguments = parser.parse_args(argv)
    try:
        made = build(REPO, arguments.build_dir, arguments.out)
    except BuildError as error:
        print(f"build_addon.py: error: {error}", file=sys.stderr)
        return 1
    for kind, path in made.items():
        print(f"{kind}: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
