#!/usr/bin/python3
"""Figures from lcmsph run directories.

    lcmsph_plot.py plot OUT_DIR [--out FIG_DIR] [--title TEXT]
    lcmsph_plot.py compare RUN_DIR RUN_DIR... --out FIG_DIR [--labels A,B,C] [--depth METRES]
    lcmsph_plot.py cost RUN_DIR... --out FIG_DIR [--labels "SERIES POINT,..."]

`plot` writes snapshots.png, wetted_fraction.png, gate_pressure.png, fill_time_map.png and, for
a run with sensors (sensors.csv), sensors.png (default FIG_DIR: OUT_DIR/figures); for a run on a 3D
part, surface_resin.png, fill_time_surface.png, wetted_fraction.png and gate_pressure.png. `compare`
writes gate_pressure_compare.png, wetted_fraction_compare.png, front_shapes_compare.png and
compare.json, and prints the front numbers. `cost` writes cost_per_particle_step.png (wall time
per particle-step against the mean particles per step; labels "case1 1 mm" put the runs of one
first word on one line) and cost.json, and prints the table. `plot` and `compare` then write manifest.json: what each figure shows
(lcmsph_figures/manifest.py). A run directory is read through the files lcmsph wrote there,
geometry.json included; the case file is not read again. One `wrote PATH` line per file on
stdout; notes about skipped figures on stderr. Bad input gives one `lcmsph plot: error: ...` line
on stderr and exit status 2.

Needs Debian's /usr/bin/python3 with python3-matplotlib and python3-numpy.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
os.environ.setdefault("MPLBACKEND", "Agg")

PREFIX = "lcmsph plot"


class Parser(argparse.ArgumentParser):
    def error(self, message):
        sys.stderr.write(f"{PREFIX}: error: {message}\n")
        sys.exit(2)


def fail(message: str) -> None:
    sys.stderr.write(f"{PREFIX}: error: {message}\n")
    sys.exit(2)


def parse_args(argv):
    parser = Parser(prog="lcmsph_plot.py", description="PNG figures from lcmsph run directories.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="{plot,compare,cost}")
    p = sub.add_parser("plot", help="figures of one run")
    p.add_argument("run_dir", metavar="OUT_DIR", help="output directory of `lcmsph run`")
    p.add_argument("--out", metavar="FIG_DIR", help="where to write (default OUT_DIR/figures)")
    p.add_argument("--title", help="name of the case in the titles (default: the directory name)")
    c = sub.add_parser("compare", help="overlay several runs")
    c.add_argument("run_dirs", metavar="RUN_DIR", nargs="+", help="output directories")
    c.add_argument("--out", metavar="FIG_DIR", required=True, help="where to write")
    c.add_argument("--labels", help="comma-separated labels, one per run (default: dir names)")
    c.add_argument("--depth", type=float, metavar="METRES",
                   help="front comparison depth below the first gate, m (default: 60 %% of the "
                        "gate-to-wall distance, or what every run reaches)")
    k = sub.add_parser("cost", help="cost per particle-step against the run's size")
    k.add_argument("run_dirs", metavar="RUN_DIR", nargs="+", help="output directories")
    k.add_argument("--out", metavar="FIG_DIR", required=True, help="where to write")
    k.add_argument("--labels", help="comma-separated labels, one per run (default: dir names)")
    return parser.parse_args(argv)


def labels_for(args, runs):
    if args.labels is None:
        return None
    labels = [s.strip() for s in args.labels.split(",")]
    if len(labels) != len(runs) or not all(labels):
        fail(f"--labels has {len(labels)} labels for {len(runs)} runs")
    return labels


def report(written, notes) -> None:
    for n in notes:
        sys.stderr.write(f"{PREFIX}: note: {n}\n")
    for path in written:
        print(f"wrote {path}")


def main(argv=None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    from lcmsph_figures.part_figures import is_part_run, plot_part_run
    from lcmsph_figures.run_data import RunDataError, load_run

    try:
        if args.command == "plot" and is_part_run(args.run_dir):
            run_dir = Path(args.run_dir)
            written, notes = plot_part_run(run_dir, Path(args.out) if args.out else run_dir / "figures", args.title)
            report(written, notes)
        elif args.command == "plot":
            from lcmsph_figures.figures import plot_run
            run = load_run(args.run_dir)
            fig_dir = Path(args.out) if args.out else run.path / "figures"
            written, notes = plot_run(run, fig_dir, args.title)
            report(written, run.notes + notes)
        elif args.command == "cost":
            from lcmsph_figures.cost import plot_cost
            runs = [load_run(d) for d in args.run_dirs]
            labels = labels_for(args, runs) or [r.path.name for r in runs]
            written, rows = plot_cost(runs, labels, Path(args.out))
            report(written, [n for r in runs for n in r.notes])
            for r in rows:
                print(f"{r['label']}: {r['mean_particles']:.0f} particles per step (at most {r['particles_max']}), "
                      f"{r['steps']} steps, {r['wall_s']:.1f} s, {r['us_per_particle_step']:.2f} us per particle-step")
        else:
            from lcmsph_figures.compare import compare_runs, default_labels
            runs = [load_run(d) for d in args.run_dirs]
            labels = labels_for(args, runs) or default_labels(runs)
            if args.depth is not None and not args.depth > 0:
                fail(f"--depth must be a positive length in metres, not {args.depth:g}")
            written, notes, lines, _ = compare_runs(runs, labels, Path(args.out), args.depth)
            report(written, [n for r in runs for n in r.notes] + notes)
            for line in lines:
                print(line)
    except RunDataError as e:
        fail(str(e))
    except OSError as e:
        where = f" {e.filename}" if e.filename else ""
        fail(f"cannot write{where}: {e.strerror or e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
