"""What the sweep asks harris-vp itself: its parameters, whether a setting is valid, and the
key that names a point (its effective configuration and its inputs' content hashes)."""

import difflib
import hashlib
import json
import os
import subprocess

from . import SweepError


class Param:
    """One entry of `harris-vp --list-params=json`: enough to write a value as report.json does."""

    def __init__(self, entry):
        self.name, self.kind, self.default_value = entry["name"], entry["type"], entry["default"]
        self.choices = entry.get("choices", [])

    def value(self, text):
        """The value report.json's `config` records for a valid --set text."""
        if self.kind == "real":
            return float(text)
        if self.kind == "int":
            return int(text)
        if self.kind == "bool":
            return text.strip().lower() == "true"
        if self.kind == "choice":  # any case, recorded as the list spells it
            return next((c for c in self.choices if c.lower() == text.lower()), text)
        return text

    def default(self):
        return self.default_value


def list_params(exe):
    """harris-vp's parameters by name, in its order."""
    try:
        p = subprocess.run([exe, "--list-params=json"], capture_output=True, text=True, timeout=60)
    except OSError as e:
        raise SweepError(f"--harris-vp {exe}: cannot be run ({e.strerror})")
    if p.returncode != 0:
        raise SweepError(f"--harris-vp {exe}: --list-params=json exited with {p.returncode}")
    try:
        params = {e["name"]: Param(e) for e in json.loads(p.stdout)}
    except (ValueError, KeyError, TypeError) as e:
        raise SweepError(f"--harris-vp {exe}: --list-params=json is not a list of parameters ({e})")
    if not params:
        raise SweepError(f"--harris-vp {exe}: --list-params listed no parameter")
    return params


def check_name(params, name, where):
    if name in params:
        return
    close = difflib.get_close_matches(name, list(params), n=1)
    hint = f"; did you mean {close[0]}?" if close else ""
    raise SweepError(f"{where}: {name} is not a harris-vp parameter (harris-vp --list-params names them){hint}")


def set_args(settings):
    """--set arguments for {name: text}."""
    args = []
    for name, text in settings.items():
        args += ["--set", f"{name}={text}"]
    return args


def dry_check(exe, settings, left, right, frames):
    """harris-vp's own verdict on the settings, inputs and frame count, without a run: harris-vp
    checks its options, parameters and inputs before it looks at --out (apps/harris-vp/main.cpp),
    so an --out that is an existing file (the executable itself) stops it right after them.
    Returns None when all are valid, else harris-vp's error line."""
    cmd = [exe, "--quiet", "--frames", str(frames), "--left", left, "--right", right]
    cmd += set_args(settings) + ["--out", exe]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    lines = [line for line in p.stderr.splitlines() if line.strip()]
    line = lines[-1] if lines else f"exit status {p.returncode}"
    if p.returncode == 2 and f"--out {exe}: exists and is not a folder" in line:
        return None
    return line


# FNV-1a 64 of files, as apps/harris-vp/input_hashes.cpp computes it for report.json.
FNV_BASIS = 0xCBF29CE484222325
FNV_PRIME = 0x100000001B3
PICTURES = {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".ppm", ".pgm", ".pnm", ".webp"}
_hashes = {}


def _fnv_file(path, h):
    stat = os.stat(path)
    cached = _hashes.get((path, stat.st_size, stat.st_mtime_ns, h))
    if cached is not None:
        return cached
    start = h
    mask = 0xFFFFFFFFFFFFFFFF
    with open(path, "rb") as f:
        while chunk := f.read(1 << 16):
            for b in chunk:
                h = ((h ^ b) * FNV_PRIME) & mask
    _hashes[(path, stat.st_size, stat.st_mtime_ns, start)] = h
    return h


def _files_of(spec, frames):
    """The files a --left/--right spec reads, in harris-vp's order (input_hashes.cpp)."""
    if os.path.isdir(spec):
        names = [e.path for e in os.scandir(spec) if e.is_file() and os.path.splitext(e.name)[1].lower() in PICTURES]
        files = sorted(names)
    elif "%" in spec:
        files = []
        i = 0 if os.path.exists(spec % 0) else 1
        while os.path.exists(spec % i) and len(files) < frames:
            files.append(spec % i)
            i += 1
    else:
        files = [spec]
    return files[:frames]


def is_scene(spec):
    return spec == "scene" or spec.startswith("scene:")


def input_key(spec, frames):
    """What report.json's provenance says of an input: the scene's name, or the hash of its files."""
    if is_scene(spec):
        return "scene:left" if spec == "scene" else spec
    h = FNV_BASIS
    for f in _files_of(spec, frames):
        h = _fnv_file(f, h)
    return f"{h:016x}"


def report_input_key(entry):
    return entry.get("scene") or entry.get("fnv1a64", "")


# Parameters of the host, not of the board (harris-vp --list-params: host.threads): they change
# how fast a run goes, never what it gives, so they are no part of a point's identity.
HOST_PREFIX = "host."

# Each point runs in a process of its own, one a core: the accelerator's arithmetic on one
# thread (a second would only take a core from the next point). A --set or --grid of
# host.threads comes after this in the command, and wins.
POINT_SETTINGS = ["--set", "host.threads=1"]


def point_key(config, left_key, right_key, frames):
    """The identity of a point: every board parameter's effective value, both inputs' content, frames."""
    config = {name: v for name, v in config.items() if not name.startswith(HOST_PREFIX)}
    return json.dumps({"config": config, "inputs": [left_key, right_key], "frames": frames}, sort_keys=True)


def report_key(report):
    """point_key of a finished run, from its report.json alone."""
    config = {name: v["value"] for name, v in report.get("config", {}).items()}
    inputs = report.get("provenance", {}).get("inputs", {})
    return point_key(config, report_input_key(inputs.get("left", {})), report_input_key(inputs.get("right", {})),
                     report.get("frames_requested"))


def point_id(key):
    return hashlib.sha256(key.encode()).hexdigest()[:12]
