# SPDX-License-Identifier: GPL-3.0-or-later
"""The command line that the Blender tools over shared/data share (bone_heat.py, metarig_cases.py): what follows
`--` on Blender's command line, with --build-dir, --data, --json and the characters' names."""
import argparse
import pathlib
import sys

REPO = pathlib.Path(__file__).resolve().parents[1]


def character_tool_parser(prog):
    """A parser with the shared arguments; the tool adds its own."""
    parser = argparse.ArgumentParser(prog=prog)
    parser.add_argument("--build-dir", type=pathlib.Path, default=REPO / "build")
    parser.add_argument("--data", type=pathlib.Path, default=REPO.parent / "shared" / "data" / "quaternius")
    parser.add_argument("--json", type=pathlib.Path)
    parser.add_argument("names", nargs="*")
    return parser


def parse_after_dashes(parser):
    """The arguments after Blender's `--` (none without it)."""
    return parser.parse_args(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])
