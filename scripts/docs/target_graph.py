"""The dependency graph of mocomp's libraries and programs, from CMake (`cmake --graphviz`).

    python3 scripts/docs/target_graph.py build                # prints the graph as text
    python3 scripts/docs/target_graph.py build --check README.md
    python3 scripts/docs/target_graph.py --configure . --check README.md   # in a scratch build


The README holds the printed block between `<!-- target-graph -->` markers; --check fails
(exit 1) when it differs from what the build says, so the picture cannot drift from CMake.
"""
import argparse
import pathlib
import re
import subprocess
import sys
import tempfile

# The programs and libraries shown, in the order of the layers (top depends on lower).
SHOWN = ["mocomp", "_mocomp", "mocomp_sim_config", "mocomp_calib_io", "mocomp_calib",
         "mocomp_sim", "mocomp_net", "mocomp_io", "mocomp_offline", "mocomp_core"]
# Third-party names as a user knows them.
EXTERNAL = [("Ceres", "Ceres"), ("opencv", "OpenCV"), ("Bullet", "Bullet"),
            ("mocomp_bullet", "Bullet"), ("yaml-cpp", "yaml-cpp"), ("Eigen", "Eigen"),
            ("CLI11", "CLI11"), ("nlohmann", "nlohmann_json"), ("pybind11", "pybind11"),
            ("openigtlink", "OpenIGTLink")]
BEGIN, END = "<!-- target-graph -->", "<!-- /target-graph -->"


def short(name):
    if name == "mocomp":
        return "mocomp (command)"
    if name == "_mocomp":
        return "_mocomp (Python)"
    return name.replace("mocomp_", "mocomp::")


def graph(build_dir=None, source_dir=None):
    with tempfile.TemporaryDirectory() as tmp:
        dot = pathlib.Path(tmp) / "g.dot"
        if source_dir:  # a scratch configure, so that a build in use is not touched
            where = ["-S", str(pathlib.Path(source_dir).resolve()), "-B", str(pathlib.Path(tmp) / "b")]
        else:
            where = [str(pathlib.Path(build_dir).resolve())]
        subprocess.run(["cmake", f"--graphviz={dot}", *where], check=True, capture_output=True,
                       cwd=tmp)
        text = dot.read_text()
    labels = {n: l.split("\\n")[0] for n, l in re.findall(r'"(node\d+)" \[ label = "([^"]*)"', text)}
    edges = {}
    for a, b in re.findall(r'"(node\d+)" -> "(node\d+)"', text):
        edges.setdefault(labels[a], []).append(labels[b])
    lines = []
    width = max(len(short(n)) for n in SHOWN)
    for name in SHOWN:
        deps = edges.get(name, [])
        ours = [short(d) for d in SHOWN if d in deps]
        theirs = []
        for d in deps:
            for key, label in EXTERNAL:
                if key in d and label not in theirs:
                    theirs.append(label)
        right = ", ".join(ours)
        if theirs:
            right += ("  + " if right else "+ ") + ", ".join(sorted(theirs))
        lines.append(f"{short(name):<{width}}  -> {right}")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build_dir", nargs="?", help="a configured build folder")
    ap.add_argument("--configure", metavar="SOURCE", help="configure SOURCE in a scratch folder")
    ap.add_argument("--check", metavar="README", help="fail when README's block differs")
    a = ap.parse_args()
    if bool(a.build_dir) == bool(a.configure):
        ap.error("give a build folder or --configure SOURCE")
    g = graph(a.build_dir, a.configure)
    if not a.check:
        sys.stdout.write(g)
        return 0
    text = pathlib.Path(a.check).read_text()
    m = re.search(re.escape(BEGIN) + r"\n```\n(.*?)```\n" + re.escape(END), text, re.S)
    if not m:
        print(f"{a.check}: no {BEGIN} block", file=sys.stderr)
        return 1
    if m.group(1) != g:
        print(f"{a.check}: the target graph differs from CMake's; it is now:\n{g}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
