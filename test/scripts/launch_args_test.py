#!/usr/bin/env python3
"""Every argument a launch file declares (an <arg> with no value=) says what it is (doc=), so
`roslaunch --ros-args` documents the whole interface. Exit 1 naming each undocumented one."""
import glob
import os
import sys
import xml.etree.ElementTree as ET

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
missing, declared = [], 0
files = sorted(glob.glob(os.path.join(root, "launch", "*.launch")))
for path in files:
    for arg in ET.parse(path).getroot().findall("arg"):  # top-level declarations only
        if "value" in arg.attrib:
            continue
        declared += 1
        if not arg.attrib.get("doc", "").strip():
            missing.append(f"{os.path.relpath(path, root)}: arg '{arg.attrib.get('name')}' has no doc")
for m in missing:
    print(m)
print(f"launch_args_test: {declared} declared args in {len(files)} files, {len(missing)} without doc")
sys.exit(1 if missing or not files else 0)
