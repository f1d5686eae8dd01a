#!/usr/bin/env python3
"""Fails when a source file includes a header of a wing above its own, or a third-party header
outside the one file of ours that wraps that library (docs/architecture.md).

usage: check_layering.py SOURCE_DIR

The build runs it (target ritstar_layering, part of ALL), so a wrong include fails the build
even where it would still compile and link: every wing shares one include root, so the compiler
alone cannot refuse a header-only include into a higher wing.
"""
import os
import re
import sys

# Each wing and the wings its files may include, lowest first (kernels <- core <- geometry <-
# experiments; inside core: model <- evaluation <- search <- planners; core <- ompl_adapter).
WINGS = [
    ("kernels", {"kernels"}),
    ("core/model", {"kernels", "core/model"}),
    ("core/evaluation", {"kernels", "core/model", "core/evaluation"}),
    ("core/search", {"kernels", "core/model", "core/evaluation", "core/search"}),
    ("core/planners", {"kernels", "core/model", "core/evaluation", "core/search", "core/planners"}),
    ("geometry", {"kernels", "core/model", "geometry"}),
    ("experiments/scenes", {"kernels", "core/model", "geometry", "experiments/scenes"}),
    # Our one OMPL wrapper, both directions: OMPL's planners on our problems (ompl_bridge) and RIT*
    # as an OMPL planner (rit_star). It plans with core and knows nothing of geometry or the app.
    ("ompl_adapter", {"kernels", "core/model", "core/evaluation", "core/search", "core/planners", "ompl_adapter"}),
    ("experiments/app", None),  # the program: everything
    ("bench", None),
    ("tests", None),
]

# Third-party headers (by include prefix) and the only files of ours that may include them.
WRAPPERS = {
    "tbb/": ["core/model/parallel_tbb.cpp"],
    "oneapi/tbb": ["core/model/parallel_tbb.cpp"],
    "nanoflann": ["core/search/neighbours.cpp"],
    "embree3/": ["geometry/embree_scene.cpp"],
    "yaml-cpp/": ["experiments/scenes/yaml_document.cpp"],
    "urdf_parser/": ["geometry/urdf_model.cpp"],
    "urdf_model/": ["geometry/urdf_model.cpp"],
    "assimp/": ["geometry/mesh.cpp"],
    "tinyxml": ["geometry/urdf_model.cpp"],
    # The adapter wraps OMPL; its tests and the outside-project example are OMPL users.
    "ompl/": ["ompl_adapter/", "tests/ompl_adapter/"],
    "hwy/": ["kernels/simd_"],
}
# Tests may include test-only libraries; they never include the wrapped ones above but through us.
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)


def wing_of(path):
    for wing, allowed in WINGS:
        if path == wing or path.startswith(wing + "/"):
            return wing, allowed
    return None, None


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    problems = []
    for top in ("kernels", "core", "geometry", "ompl_adapter", "experiments", "bench", "tests"):
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for name in files:
                if not name.endswith((".cpp", ".hpp", ".h", ".cc")):
                    continue
                path = os.path.relpath(os.path.join(dirpath, name), root)
                wing, allowed = wing_of(path)
                with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
                    text = f.read()
                for kind, header in INCLUDE.findall(text):
                    for prefix, owners in WRAPPERS.items():
                        if header.startswith(prefix) and not any(path.startswith(o) for o in owners):
                            problems.append(f"{path}: includes <{header}>, which only {' or '.join(owners)} may include")
                    if kind != '"' or allowed is None:
                        continue
                    target, _ = wing_of(header)
                    if target is not None and target not in allowed:
                        problems.append(f"{path} ({wing}) includes {header} ({target}), a wing above it")
    for p in problems:
        print("layering: " + p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
