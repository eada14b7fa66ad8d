# SPDX-License-Identifier: GPL-3.0-or-later
"""The add-on's logic that needs no Blender: bone lists, the mesh soup, vertex groups from labels, reports and the
fitting job. Nothing in this package imports bpy, so plain Python tests it (tests/blender/core)."""
