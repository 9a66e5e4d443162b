"""python -m mocomp.report RUN_DIR: one HTML page (RUN_DIR/report.html) with the summary table
of a run of `mocomp simulate` (summary.json) and its figures (the PNGs in RUN_DIR).

Works for every experiment: the table lists each numeric figure of summary.json with its median
and worst over the seeds when the run had several."""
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
    return str(v)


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
           f"<h1>{html.escape(title)}</h1>", "<h2>Summary</h2>", "<table>",
           "<tr><th>figure</th><th>value</th></tr>"]
    for key, value in _rows(summary):
        out.append(f"<tr><td>{html.escape(key)}</td><td>{html.escape(value)}</td></tr>")
    out.append("</table>")
    if figures:
        out.append("<h2>Figures</h2>")
        for name in figures:
            out.append(f"<h3>{html.escape(name)}</h3><img src='{html.escape(name)}' alt='{html.escape(name)}'>")
    else:
        out.append("<p>No figures in this run (it was made with --no-plots).</p>")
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
