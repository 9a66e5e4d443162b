"""python -m mocomp.sweep GRID.yaml --out DIR: runs a grid of motion-compensation runs on Dask."""
import argparse
import sys

from mocomp.sweep import run_sweep


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m mocomp.sweep", description=__doc__)
    p.add_argument("grid", help="the grid file (YAML: scenarios, parameters, modes, seeds)")
    p.add_argument("--out", required=True, help="output folder (resumed when it exists)")
    p.add_argument("--workers", type=int, default=None,
                   help="local cluster: worker processes (default: one per core)")
    p.add_argument("--scheduler", default=None,
                   help="an existing Dask scheduler, tcp://HOST:PORT, instead of a local cluster")
    p.add_argument("--retries", type=int, default=1,
                   help="Dask's retries of a run whose worker died (default 1)")
    p.add_argument("--no-plots", action="store_true", help="do not write the plots")
    a = p.parse_args(argv)
    try:
        table = run_sweep(a.grid, a.out, workers=a.workers, scheduler=a.scheduler,
                          retries=a.retries)
    except ValueError as e:
        print(f"mocomp.sweep: {e}", file=sys.stderr)
        return 2
    failed = int((table["error"] != "").sum()) if "error" in table else 0
    print(f"mocomp.sweep: {len(table)} runs in {a.out}/runs.parquet, {failed} failed"
          + (f" (their errors in {a.out}/failures/; run again to retry them)" if failed else ""))
    if not a.no_plots and len(table) > failed:
        from mocomp.sweep import plot

        for path in plot.plot_sweep(a.out):
            print(f"wrote {path}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
