# SPDX-License-Identifier: GPL-3.0-or-later
"""Tests that need Blender: the add-on is packaged from the build with tools/build_addon.py and installed the way
a user installs it (Preferences > Add-ons > Install, into a throw-away BLENDER_USER_SCRIPTS), then enabled."""

import importlib.util
import os
import sys

import bpy
import pytest

import blender_scene

PACKAGE = "cvt_armature_fit"


def load_build_tool():
    spec = importlib.util.spec_from_file_location("build_addon", blender_scene.REPO / "tools" / "build_addon.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    return tool


@pytest.fixture(scope="session")
def package_files(tmp_path_factory):
    """{"package", "extension", "legacy"} made from the build by tools/build_addon.py"""
    return load_build_tool().build(blender_scene.REPO, blender_scene.build_dir(),
                                   tmp_path_factory.mktemp("dist"))


@pytest.fixture(scope="session", autouse=True)
def addon(package_files, tmp_path_factory):
    """The add-on, installed from the legacy zip into a temporary user scripts folder and enabled."""
    import addon_utils
    scripts = tmp_path_factory.mktemp("user_scripts")
    os.environ["BLENDER_USER_SCRIPTS"] = str(scripts)
    assert bpy.ops.preferences.addon_install(filepath=str(package_files["legacy"]), overwrite=True) == {'FINISHED'}
    assert bpy.ops.preferences.addon_enable(module=PACKAGE) == {'FINISHED'}
    module = sys.modules[PACKAGE]
    assert module.__file__.startswith(str(scripts)), module.__file__
    yield module
    addon_utils.disable(PACKAGE)


@pytest.fixture
def empty_scene():
    bpy.ops.wm.read_homefile(use_empty=True)
    return bpy.context.scene
