#!/usr/bin/env python3
"""Checks the layering of the ROS-free core (README "Layout").

The core lives in five folders, each allowed to include only itself and the folders below it:

    monitoring  ->  signal, io, vbi, fem
    signal      ->  fem            (signal processing needs no vehicle, no file format)
    io          ->  vbi, fem
    vbi         ->  fem
    fem         ->  (nothing of ours)

Also: no ROS header anywhere in the core, and no core header outside the five folders.
Prints every violation as FILE:LINE: message and exits 1 if there is any; 0 otherwise.
Usage: check_layers.py [REPOSITORY_ROOT]
"""
import os
import re
import sys

ALLOWED = {
    "fem": {"fem"},
    "vbi": {"vbi", "fem"},
    "signal": {"signal", "fem"},
    "io": {"io", "vbi", "fem"},
    "monitoring": {"monitoring", "signal", "io", "vbi", "fem"},
}
# Headers of ROS and its message packages: the core must build without any of them.
ROS_INCLUDE = re.compile(
    r'#\s*include\s*[<"](ros/|rosbag/|roscpp|std_msgs/|sensor_msgs/|geometry_msgs/|'
    r'diagnostic_|rosgraph_msgs/|topic_tools/|tf2|visualization_msgs/|vbi_monitor/[A-Z]|'
    r'vbi_monitor/ros/)')
CORE_INCLUDE = re.compile(r'#\s*include\s*"vbi_monitor/core/([^"]+)"')


def layer_of(path, core_roots):
    for root in core_roots:
        rel = os.path.relpath(path, root)
        if not rel.startswith(".."):
            return rel.split(os.sep)[0] if os.sep in rel else None
    return None


def main():
    repo = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                           os.path.join(os.path.dirname(__file__), ".."))
    core_roots = [os.path.join(repo, "include", "vbi_monitor", "core"),
                  os.path.join(repo, "src", "core")]
    problems = []
    files = 0
    for root in core_roots:
        for dirpath, _, names in os.walk(root):
            for name in sorted(names):
                if not name.endswith((".h", ".hpp", ".cpp")):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, repo)
                files += 1
                layer = layer_of(path, core_roots)
                if layer not in ALLOWED:
                    problems.append(f"{rel}:1: outside the five core folders "
                                    f"({', '.join(sorted(ALLOWED))})")
                    continue
                with open(path, encoding="utf-8") as f:
                    for lineno, line in enumerate(f, 1):
                        if ROS_INCLUDE.search(line):
                            problems.append(f"{rel}:{lineno}: ROS header in the core: {line.strip()}")
                        m = CORE_INCLUDE.search(line)
                        if not m:
                            continue
                        target = m.group(1).split("/")[0] if "/" in m.group(1) else None
                        if target not in ALLOWED:
                            problems.append(f"{rel}:{lineno}: includes core/{m.group(1)}, "
                                            "which is in no layer folder")
                        elif target not in ALLOWED[layer]:
                            problems.append(
                                f"{rel}:{lineno}: {layer}/ includes {target}/ ({m.group(1)}); "
                                f"{layer}/ may include only {', '.join(sorted(ALLOWED[layer]))}")
    for p in problems:
        print(p)
    if files == 0:
        print(f"check_layers: no core files found under {repo}")
        return 1
    print(f"check_layers: {files} core files, {len(problems)} layering violation(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
