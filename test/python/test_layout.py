"""What the architecture issue fixes about the tree (issue 21): a README a user reads, files of
one concept, and the layers of DESIGN.md (the target graph is checked by ctest
readme_target_graph)."""
from conftest import ROOT

SOURCE_DIRS = ["core", "io", "net", "calib", "sim", "tools", "bindings", "python/mocomp", "bench"]


def test_the_readme_is_at_most_250_lines():
    assert len((ROOT / "README.md").read_text().splitlines()) <= 250


def test_no_source_file_over_500_lines_outside_tests_and_generated_stubs():
    long = []
    for d in SOURCE_DIRS:
        for f in (ROOT / d).rglob("*"):
            if f.suffix not in (".h", ".cc", ".py") or "test" in f.parts or f.name.endswith("_test.cc"):
                continue
            n = len(f.read_text().splitlines())
            if n > 500:
                long.append(f"{f.relative_to(ROOT)}: {n} lines")
    assert not long, long


def test_core_includes_only_core_and_eigen():
    bad = []
    for f in (ROOT / "core").rglob("*"):
        if f.suffix not in (".h", ".cc") or "test" in f.parts:
            continue
        for line in f.read_text().splitlines():
            if line.startswith("#include") and ('"mocomp/' in line and '"mocomp/core/' not in line
                                                 or any(x in line for x in ("ceres", "btBullet", "opencv", "yaml"))):
                bad.append(f"{f.relative_to(ROOT)}: {line}")
    assert not bad, bad
