"""A sweep's definition, from SWEEP.json and the command line (docs/exploration.md has the schema)."""

import itertools
import json
import os
from concurrent.futures import ThreadPoolExecutor

from . import SweepError
from . import harris

FILE_KEYS = {"grid", "inputs", "set", "frames", "out", "plot"}


def text_of(v, where):
    """A JSON scalar as harris-vp's --set takes it."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float, str)):
        return str(v)
    raise SweepError(f"{where}: {json.dumps(v)} is not a number, a boolean or a string")


class Point:
    def __init__(self, values, pair, settings, key):
        self.values = values      # {grid name: value as report.json records it}
        self.pair = pair          # (name, left, right)
        self.settings = settings  # {name: --set text}: fixed settings and this point's grid values
        self.key = key
        self.id = harris.point_id(key)


class Sweep:
    def __init__(self):
        self.grid = {}     # name -> [--set text, ...], in the order given
        self.inputs = []   # [(name, left, right)]
        self.fixed = {}    # name -> --set text
        self.frames = 1
        self.out = None
        self.plot_y = []
        self.plot_x = None

    def read_file(self, path):
        try:
            with open(path) as f:
                doc = json.load(f)
        except OSError as e:
            raise SweepError(f"{path}: cannot be read ({e.strerror})")
        except json.JSONDecodeError as e:
            raise SweepError(f"{path}: not JSON ({e})")
        except UnicodeDecodeError:
            raise SweepError(f"{path}: not JSON (not UTF-8 text: a binary file?)")
        if not isinstance(doc, dict):
            raise SweepError(f"{path}: not a JSON object")
        unknown = sorted(set(doc) - FILE_KEYS)
        if unknown:
            raise SweepError(f"{path}: unknown key {unknown[0]} (the keys are {', '.join(sorted(FILE_KEYS))})")
        base = os.path.dirname(os.path.abspath(path))
        grid = doc.get("grid", {})
        if not isinstance(grid, dict):
            raise SweepError(f"{path}: grid must be an object of parameter name: [values]")
        for name, values in grid.items():
            if not isinstance(values, list):
                values = [values]
            self.add_grid(name, [text_of(v, f"{path}: grid {name}") for v in values], f"{path}: grid")
        inputs = doc.get("inputs", [])
        if not isinstance(inputs, list):
            raise SweepError(f"{path}: inputs must be a list of {{\"left\": ..., \"right\": ...}}")
        for i, pair in enumerate(inputs):
            if not isinstance(pair, dict) or not isinstance(pair.get("left"), str) or not isinstance(
                    pair.get("right"), str) or set(pair) - {"name", "left", "right"}:
                raise SweepError(f"{path}: inputs[{i}] must be {{\"name\": optional, \"left\": \"...\", \"right\": \"...\"}}")
            left, right = (p if harris.is_scene(p) else os.path.join(base, p) for p in (pair["left"], pair["right"]))
            self.inputs.append((str(pair.get("name", "")), left, right))
        fixed = doc.get("set", {})
        if not isinstance(fixed, dict):
            raise SweepError(f"{path}: set must be an object of parameter name: value")
        for name, v in fixed.items():
            self.fixed[name] = text_of(v, f"{path}: set {name}")
        if "frames" in doc:
            if not isinstance(doc["frames"], int) or isinstance(doc["frames"], bool) or doc["frames"] < 1:
                raise SweepError(f"{path}: frames must be a whole number of at least 1")
            self.frames = doc["frames"]
        if "out" in doc:
            if not isinstance(doc["out"], str) or not doc["out"]:
                raise SweepError(f"{path}: out must be a folder name")
            self.out = os.path.abspath(doc["out"])  # as --out: from the current folder
        if "plot" in doc:
            plot = doc["plot"]
            if not isinstance(plot, dict) or set(plot) - {"x", "y"} or not isinstance(plot.get("x"), str):
                raise SweepError(f"{path}: plot must be {{\"x\": \"grid parameter\", \"y\": [\"column\", ...]}}")
            y = plot.get("y", [])
            self.plot_y = [y] if isinstance(y, str) else list(y)
            self.plot_x = plot["x"]

    def add_grid(self, name, values, where):
        if not values or any(v == "" for v in values):
            raise SweepError(f"{where} {name}: needs one or more values")
        self.grid[name] = values

    def check_names(self, params):
        """Names that harris-vp --list-params does not list, a name both in the grid and fixed,
        a value given twice."""
        for name in list(self.grid) + list(self.fixed):
            harris.check_name(params, name, "--grid" if name in self.grid else "--set")
        for name in self.grid:
            if name in self.fixed:
                raise SweepError(f"{name}: is both in the grid and a fixed setting (--set)")
            seen = {}
            for text in self.grid[name]:
                try:
                    v = params[name].value(text)
                except ValueError:
                    continue  # not a number: check() has harris-vp refuse it in its own words
                if v in seen:
                    raise SweepError(f"--grid {name}: {seen[v]} and {text} are the same value")
                seen[v] = text

    def points(self, params):
        """Every grid point times every input pair, inputs outermost, grid in the order given."""
        inputs = self.inputs or [("scene", "scene:left", "scene:right")]
        out = []
        for name, left, right in inputs:
            lkey, rkey = harris.input_key(left, self.frames), harris.input_key(right, self.frames)
            for combo in itertools.product(*self.grid.values()):
                settings = dict(self.fixed)
                settings.update(zip(self.grid, combo))
                config = {p.name: p.default() for p in params.values()}
                config.update({n: params[n].value(t) for n, t in settings.items()})
                values = {n: config[n] for n in self.grid}
                out.append(Point(values, (name, left, right), settings, harris.point_key(config, lkey, rkey,
                                                                                        self.frames)))
        return out

    def check(self, exe):
        """harris-vp's verdict on every grid value and every input pair, before anything runs.
        A few settings that together hold each value and each pair once are enough: harris-vp
        names the first setting or input it refuses."""
        pairs = self.inputs or [("", "scene:left", "scene:right")]
        n = max([len(v) for v in self.grid.values()] + [len(pairs)])
        checks = []
        for i in range(n):
            settings = dict(self.fixed)
            settings.update({name: values[i % len(values)] for name, values in self.grid.items()})
            checks.append((settings, pairs[i % len(pairs)]))
        with ThreadPoolExecutor(max_workers=2) as pool:
            verdicts = pool.map(lambda c: harris.dry_check(exe, c[0], c[1][1], c[1][2], self.frames), checks)
            why = next((v for v in verdicts if v), None)
        if why:
            raise SweepError(why)
