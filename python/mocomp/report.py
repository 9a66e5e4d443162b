"""python -m mocomp.report RUN_DIR: one HTML page (RUN_DIR/report.html) for a run of
`mocomp simulate` (summary.json and the PNGs in RUN_DIR).

First the comparison a reader looks for: for the main job paper mode against predictive mode
against the paper's figures and the project's goals (DESIGN.md section 8), for the task-space
experiment each move without and with the observer, for tracking the EKF against its baselines;
each cell median (worst) over the seeds, with whether the goal is met. Then the figures, then
every number of summary.json (folded)."""
import argparse
import html
import json
import os
import sys


def _rows(summary, prefix=""):
    """Flattens summary.json to (dotted key, value) rows of numbers, booleans and strings."""
    for key, value in summary.items():
        if key in ("per_seed",):
            continue
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            if set(value) >= {"median", "worst"}:
                yield name, f"{_fmt(value['median'])} (worst {_fmt(value['worst'])})"
            else:
                yield from _rows(value, name + ".")
        elif isinstance(value, (int, float, bool, str)) or value is None:
            yield name, _fmt(value)
        elif isinstance(value, list) and all(isinstance(v, (int, float, str)) for v in value):
            yield name, ", ".join(_fmt(v) for v in value)


def _fmt(v):
    if isinstance(v, float):
        return f"{v:.4g}"
    if v is None:
        return "n/a"
    return str(v)


# (label, dotted key in summary.json, goal as (bound, "max"|"min") or None), per experiment.
_COMPARISONS = {
    "motion-comp": (["paper", "predictive"], [
        ("tool RMS mm", "tool_error_mm.rms", (0.5, "max")),
        ("tool max mm", "tool_error_mm.max", (1.5, "max")),
        ("tool RMS deg", "tool_error_deg.rms", None),
        ("tool max deg", "tool_error_deg.max", (0.3, "max")),
        ("max mm vs OTS", "ots_error_mm.max", None),
        ("held s", "hold_time_s", None),
    ], "goal (predictive): RMS < 0.5 mm, max < 1.5 mm, +-0.3 deg; the paper: < 5 mm, +-1 deg"),
    "task-space": (["slow.no_observer", "slow.observer", "fast.no_observer", "fast.observer"], [
        ("steady mm", "steady_error_mm", None),
        ("steady deg", "steady_error_deg", None),
        ("settle s", "settle_time_s", None),
        ("max mm", "max_error_mm", None),
    ], "the paper: ~1 mm without the observer, < 0.1 mm with it, 0.6 s to settle; goal: "
       "< 0.05 mm, <= 0.3 s"),
    "tracking": (["tight", "loose", "ots-only"], [
        ("RMS mm", "rms_mm", (0.2, "max")),
        ("max mm, 3+ markers", "three_plus_max_mm", (0.5, "max")),
        ("max mm, 1-2 markers", "one_two_max_mm", (1.0, "max")),
        ("RMS deg", "rms_deg", (0.1, "max")),
        ("lag ms", "lag_ms", None),
        ("NEES in bounds", "nees_in_bounds", (0.9, "min")),
    ], "goal (tight): RMS < 0.2 mm, max < 0.5 / 1.0 mm, < 0.1 deg, NEES in bounds >= 90 %"),
}
# The rows whose figures the goal column judges.
_GOAL_ROWS = {"motion-comp": "predictive", "task-space": None, "tracking": "tight"}


def _get(d, dotted):
    for k in dotted.split("."):
        if not isinstance(d, dict) or k not in d:
            return None
        d = d[k]
    return d


def comparison(summary):
    """The comparison table of a run as (title, header, rows, note), or None for an experiment
    without one; rows are lists of strings, a cell "median (worst)" over the seeds."""
    exp = summary.get("experiment")
    if exp not in _COMPARISONS:
        return None
    names, columns, note = _COMPARISONS[exp]
    several = len(summary.get("seeds", [])) > 1
    rows = []
    for name in names:
        if _get(summary, name) is None:
            continue
        row = [name]
        for _, key, goal in columns:
            m = _get(summary, f"{name}.{key}")
            w = _get(summary.get("worst", {}), f"{name}.{key}")
            cell = "n/a" if m is None else _fmt(m)
            if several and w is not None and w != m:
                cell += f" ({_fmt(w)})"
            if goal and name == _GOAL_ROWS.get(exp) and m is not None:
                bound, side = goal
                ok = (w if w is not None else m) <= bound if side == "max" else \
                    (w if w is not None else m) >= bound
                cell += " ✓" if ok else " ✗"
            row.append(cell)
        rows.append(row)
    header = ["run"] + [c[0] for c in columns]
    return f"{exp}: seeds {', '.join(map(str, summary.get('seeds', [])))}", header, rows, note


def write_report(run_dir):
    """Writes run_dir/report.html and returns its path. Raises OSError/ValueError when the run
    folder has no readable summary.json."""
    path = os.path.join(run_dir, "summary.json")
    with open(path) as f:
        try:
            summary = json.load(f)
        except json.JSONDecodeError as e:
            raise ValueError(f"{path}: not JSON ({e})") from e
    title = f"mocomp {summary.get('experiment', 'run')}: {os.path.abspath(run_dir)}"
    figures = sorted(n for n in os.listdir(run_dir) if n.endswith(".png"))
    out = ["<!DOCTYPE html>", "<html><head><meta charset='utf-8'>",
           f"<title>{html.escape(title)}</title>",
           "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
           "td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}"
           "img{max-width:100%;margin:1em 0}</style></head><body>",
           f"<h1>{html.escape(title)}</h1>"]
    table = comparison(summary)
    if table:
        heading, header, rows, note = table
        out += [f"<h2>{html.escape(heading)}</h2>", "<table class='comparison'>",
                "<tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr>"]
        for r in rows:
            out.append("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>")
        out += ["</table>", f"<p>{html.escape(note)}; ✓ met, ✗ not met (worst seed).</p>"]
    deferred = ["<details><summary>Every figure of summary.json</summary>", "<table>",
                "<tr><th>figure</th><th>value</th></tr>"]
    for key, value in _rows(summary):
        deferred.append(f"<tr><td>{html.escape(key)}</td><td>{html.escape(value)}</td></tr>")
    deferred += ["</table>", "</details>"]
    if figures:
        out.append("<h2>Figures</h2>")
        for name in figures:
            out.append(f"<h3>{html.escape(name)}</h3><img src='{html.escape(name)}' alt='{html.escape(name)}'>")
    else:
        out.append("<p>No figures in this run (it was made with --no-plots).</p>")
    out += deferred
    out.append("</body></html>")
    target = os.path.join(run_dir, "report.html")
    with open(target, "w") as f:
        f.write("\n".join(out) + "\n")
    return target


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m mocomp.report", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir", help="output folder of `mocomp simulate` (with summary.json)")
    a = p.parse_args(argv)
    try:
        print(f"wrote {write_report(a.run_dir)}")
    except (OSError, ValueError) as e:
        print(f"mocomp.report: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
