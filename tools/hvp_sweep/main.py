"""hvp-sweep's command line: define the sweep, check it with harris-vp, run the points that are
not already in DIR, write DIR/results.csv and the plot."""

import argparse
import contextlib
import json
import os
import shutil
import sys
import tempfile

from . import SweepError
from . import harris
from . import table
from .progress import Progress
from .spec import Sweep

MARKER = ".hvp-sweep"  # names a folder as a sweep's, so that a resume may write into it
USAGE = """hvp-sweep SWEEP.json [options]
       hvp-sweep --grid NAME=v1,v2,... [--grid ...] [--left L --right R ...] --out DIR [options]"""


class Parser(argparse.ArgumentParser):
    def error(self, message):
        raise SweepError(f"{message} (see --help)")


def parse_args(argv):
    p = Parser(prog="hvp-sweep", usage=USAGE,
               description="Runs harris-vp for every point of a grid of parameter values times input pairs, "
                           "on a Dask cluster, into DIR/results.csv (docs/exploration.md).")
    p.add_argument("sweep_file", nargs="?", metavar="SWEEP.json", help="the sweep as JSON (docs/exploration.md)")
    p.add_argument("--grid", action="append", default=[], metavar="NAME=v1,v2,...",
                   help="a harris-vp parameter and its values (repeatable; harris-vp --list-params names them)")
    p.add_argument("--left", action="append", default=[], help="left input of a pair (repeatable, with --right)")
    p.add_argument("--right", action="append", default=[], help="right input of a pair")
    p.add_argument("--set", action="append", default=[], metavar="NAME=V", help="a fixed setting of every point")
    p.add_argument("--frames", type=int, help="stereo frames a point (default 1)")
    p.add_argument("--out", help="the sweep's folder: results.csv, points/, plot.png")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="an existing Dask scheduler instead of a LocalCluster")
    p.add_argument("--workers", type=int, help="LocalCluster worker processes (default: one a core)")
    p.add_argument("--harris-vp", dest="harris_vp", help="the harris-vp to run (default: build/bin/harris-vp)")
    p.add_argument("--plot", metavar="Y1,Y2", help="results.csv columns to plot into DIR/plot.png")
    p.add_argument("--x", metavar="NAME", help="the grid parameter on the plot's x axis")
    p.add_argument("--rerun", action="store_true", help="run every point again, reusing nothing")
    return p.parse_args(argv)


def split_setting(text, opt):
    name, eq, value = text.partition("=")
    if not eq or not name:
        raise SweepError(f"{opt} {text}: expected NAME=VALUE")
    return name.strip(), value.strip()


def build_sweep(a):
    s = Sweep()
    if a.sweep_file:
        s.read_file(a.sweep_file)
    for g in a.grid:
        name, values = split_setting(g, "--grid")
        s.add_grid(name, [v.strip() for v in values.split(",")], "--grid")
    for x in a.set:
        name, value = split_setting(x, "--set")
        s.fixed[name] = value
    if len(a.left) != len(a.right):
        raise SweepError(f"{len(a.left)} --left and {len(a.right)} --right: inputs come in pairs")
    if a.left:
        s.inputs = [("", os.path.abspath(l) if not harris.is_scene(l) else l,
                     os.path.abspath(r) if not harris.is_scene(r) else r) for l, r in zip(a.left, a.right)]
    s.inputs = [(n or ("scene" if harris.is_scene(l) and harris.is_scene(r) else
                       f"{os.path.basename(l)}|{os.path.basename(r)}"), l, r) for n, l, r in s.inputs]
    if a.frames is not None:
        if a.frames < 1:
            raise SweepError(f"--frames {a.frames}: must be at least 1")
        s.frames = a.frames
    if a.out:
        s.out = os.path.abspath(a.out)
    if not s.out:
        raise SweepError("--out DIR is needed (or \"out\" in SWEEP.json)")
    if a.plot:
        s.plot_y = [y.strip() for y in a.plot.split(",") if y.strip()]
    if a.x:
        s.plot_x = a.x
    if bool(s.plot_y) != bool(s.plot_x):
        raise SweepError("--plot and --x go together: the columns and the grid parameter they are plotted against")
    if s.plot_x and s.plot_x not in s.grid:
        raise SweepError(f"--x {s.plot_x}: not a parameter of the grid ({', '.join(s.grid) or 'the grid is empty'})")
    return s


def default_harris_vp():
    here = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    built = os.path.join(here, "build", "bin", "harris-vp")
    return built if os.access(built, os.X_OK) else shutil.which("harris-vp") or built


def can_create_in(folder):
    """Can a folder be made in `folder`? Tried, as harris-vp does: permissions do not say it for
    root, nor for a read-only or virtual file system (/proc)."""
    try:
        os.rmdir(tempfile.mkdtemp(prefix=".hvp-sweep-probe-", dir=folder))
        return True
    except OSError:
        return False


def check_out(out):
    """What may go wrong with --out, found without creating anything."""
    if os.path.exists(out):
        if not os.path.isdir(out):
            raise SweepError(f"--out {out}: exists and is not a folder")
        if os.listdir(out) and not os.path.exists(os.path.join(out, MARKER)):
            raise SweepError(f"--out {out}: folder is not empty and is not a sweep's (it has no {MARKER})")
        if not can_create_in(out):
            raise SweepError(f"--out {out}: folder cannot be written")
        return
    base = os.path.dirname(out)
    while base != os.path.dirname(base) and not os.path.lexists(base):
        base = os.path.dirname(base)
    if not os.path.isdir(base):
        raise SweepError(f"--out {out}: {base} is not a folder")
    if not can_create_in(base):
        raise SweepError(f"--out {out}: cannot be created ({base} cannot be written)")


def check_plot_columns(s):
    known = set(table.head_columns(s.grid) + table.metric_columns() + table.TAIL)
    for y in s.plot_y:
        if y not in known:
            raise SweepError(f"--plot {y}: not a results.csv column (docs/exploration.md lists them)")


def run(argv):
    a = parse_args(argv)
    s = build_sweep(a)
    exe = os.path.abspath(a.harris_vp) if a.harris_vp else default_harris_vp()
    if a.workers is not None and a.workers < 1:
        raise SweepError(f"--workers {a.workers}: must be at least 1")
    check_out(s.out)
    check_plot_columns(s)
    params = harris.list_params(exe)
    s.check_names(params)
    s.check(exe)
    points = s.points(params)
    ids = [p.id for p in points]
    twice = next((p for p in points if ids.count(p.id) > 1), None)
    if twice:
        raise SweepError(f"the input pair --left {twice.pair[1]} --right {twice.pair[2]} is given twice")

    csv_path = os.path.join(s.out, "results.csv")
    rows, todo = reusable_rows(s, points, csv_path, a.rerun)
    reused = len(points) - len(todo)
    print(f"hvp-sweep: {len(points)} points, {reused} reused from {s.out}, {len(todo)} to run", file=sys.stderr)

    with contextlib.ExitStack() as stack:
        # The cluster first: a scheduler that cannot be reached stops the sweep before it writes.
        c = stack.enter_context(open_cluster(s, a, len(todo))) if todo else None
        os.makedirs(os.path.join(s.out, "points"), exist_ok=True)
        open(os.path.join(s.out, MARKER), "a").close()
        progress = Progress(len(points), reused)
        try:
            if todo:
                run_points(c, s, exe, todo, rows, progress)
        finally:
            progress.close()
            table.write(csv_path, [rows[p.id] for p in points if p.id in rows], s.grid)
    failed = sum(1 for r in rows.values() if r["status"] != "ok")
    print(f"hvp-sweep: {len(points)} points ({len(todo)} run, {reused} reused, {failed} failed): {csv_path}")
    revisions = {r.get("git_revision") for r in rows.values() if r.get("git_revision")}
    if len(revisions) > 1:
        print(f"hvp-sweep: warning: the rows come from harris-vp builds {', '.join(sorted(revisions))} "
              "(--rerun runs every point with this one)", file=sys.stderr)
    png = os.path.join(s.out, "plot.png")
    if os.path.exists(png):
        os.remove(png)  # an earlier sweep's: it would no longer show results.csv
    if s.plot_y:
        from .plot import plot
        grid_values = {n: list(dict.fromkeys(p.values[n] for p in points)) for n in s.grid}
        notes = plot(csv_path, png, s.plot_y, s.plot_x, grid_values, len({p.pair for p in points}) > 1)
        for n in notes:
            print(f"hvp-sweep: plot: {n}", file=sys.stderr)
        if os.path.exists(png):
            print(f"hvp-sweep: plot: {png}")
    return 0


def folder(s, p):
    return os.path.join(s.out, "points", p.id)


def reusable_rows(s, points, csv_path, rerun):
    """The rows of the points already done (from their folders, else the earlier results.csv),
    and the points to run."""
    earlier = {} if rerun else table.earlier_rows(csv_path)
    rows, todo = {}, []
    for p in points:
        row = None if rerun else table.point_row(p, folder(s, p))
        if row is None:
            row = earlier.get(p.id)
        if row is not None and row["status"] in table.REUSABLE:
            rows[p.id] = row
        else:
            todo.append(p)
    return rows, todo


def open_cluster(s, a, points):
    from . import cluster
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
    workers = min(a.workers or cores, points)
    return cluster.client(a.scheduler, workers, os.path.join(s.out, ".dask"))


def run_points(c, s, exe, todo, rows, progress):
    from . import task
    import cloudpickle
    cloudpickle.register_pickle_by_value(task)
    from distributed import as_completed

    futures, commands = {}, {}
    for p in todo:
        commands[p.id] = [exe, "--quiet", "--save-frames", "none", "--frames", str(s.frames),
                          "--left", p.pair[1], "--right", p.pair[2]] + harris.POINT_SETTINGS + harris.set_args(p.settings)
        futures[c.submit(task.run_point, commands[p.id], folder(s, p), key=f"point-{p.id}", pure=False)] = p
    for f in as_completed(futures):
        p = futures[f]
        try:
            result = f.result()
        except Exception as e:  # a worker lost, or the task could not start there
            result = {"exit_code": None, "error": f"{type(e).__name__}: {e}".splitlines()[0], "wall_s": None}
        os.makedirs(folder(s, p), exist_ok=True)
        with open(os.path.join(folder(s, p), "status.json"), "w") as out:
            status = {**result, "command": commands[p.id] + ["--out", folder(s, p)], "key": json.loads(p.key)}
            json.dump(status, out, indent=1)
        rows[p.id] = table.point_row(p, folder(s, p), just_run=True)
        progress.point_done(p, rows[p.id])


def main(argv=None):
    try:
        return run(sys.argv[1:] if argv is None else argv)
    except SweepError as e:
        print(f"hvp-sweep: {e}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # its output piped into a reader that stopped (| head): quietly, as cat
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # Python's flush at exit
        return 141
    except OSError as e:  # a file the sweep writes (disk full, a folder removed under it): one line, not a trace
        where = f"{e.filename}: " if e.filename else ""
        print(f"hvp-sweep: {where}{e.strerror or e} (the points done are kept: the same command resumes)",
              file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("hvp-sweep: interrupted; the points done so far are kept, run the same command to resume",
              file=sys.stderr)
        return 130
