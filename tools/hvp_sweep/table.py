"""results.csv: a row per point, made from the point's report.json and status.json, and the
resume rule (a point whose folder or earlier row has the same key is not run again)."""

import csv
import json
import os

from . import harris

# What a report of today's harris-vp has; other phases or resource kinds in a report get
# columns too, after these.
PHASES = ["sogp", "cm", "nms"]
RESOURCES = ["block_rams", "ramb36", "ramb18", "dsp48e"]
# Where each phase's clocks go (report.json `breakdown`, docs/timing.md).
BREAKDOWN = ["pixels", "pipeline_drain", "initial_fill", "br_fill_wait", "ddr2_port_stall", "final_writes"]
REUSABLE = {"ok", "failed"}  # "crashed" (a signal, a lost worker, no report) is run again


def metric_columns(phases=PHASES, kinds=RESOURCES):
    cols = []
    for ph in phases:
        cols += [f"{ph}_cycles", f"{ph}_occupancy_active", f"{ph}_occupancy_total"]
        cols += [f"{ph}_{b}" for b in BREAKDOWN]
    cols += ["total_cycles", "total_ms", "stereo_fps", "ddr2_efficiency", "ddr2_efficiency_whole_run"]
    for k in kinds:
        cols += [f"{k}_used", f"{k}_available"]
    cols += ["block_rams_if_ramb18_paired", "fits", "left_corners_found", "left_corners_stored", "right_corners_found", "right_corners_stored"]
    cols += SYSTEM + STEREO
    return cols


# The whole board over the run (report.json `system`): what the firmware mode sustains.
SYSTEM = ["system_fps", "frames_dropped", "capture_to_corners_ms", "capture_to_display_ms"]
# The stereo matcher, when the point runs it (report.json `stereo`; empty otherwise): its
# clocks and where they go (compute- or memory-bound as its lanes grow), its DDR2 rows.
STEREO_BREAKDOWN = ["busy", "window_fill", "pipeline_drain", "coordinate_reads", "candidate_scan", "label_accept",
                    "ddr2_row_wait"]
STEREO = (["stereo_cycles", "stereo_ms", "stereo_occupancy_active"] + [f"stereo_{b}" for b in STEREO_BREAKDOWN] +
          ["stereo_ddr2_rows_read", "stereo_ddr2_bytes_read", "stereo_matches", "processing_fps_with_matching"])


TAIL = ["status", "exit_code", "error", "wall_s", "git_revision"]


def head_columns(grid_names):
    return ["point"] + list(grid_names) + ["input", "left", "right", "left_input", "right_input", "frames"]


def status_of(exit_code, has_report):
    if exit_code == 0 and has_report:
        return "ok"
    if exit_code in (1, 2):
        return "failed"  # harris-vp stopped and said why
    return "crashed"


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def metrics(report):
    m = {}
    for ph, v in report.get("phases", {}).items():
        m[f"{ph}_cycles"] = v.get("cycles")
        m[f"{ph}_occupancy_active"] = v.get("occupancy_active")
        m[f"{ph}_occupancy_total"] = v.get("occupancy_total")
        for b, clocks in report.get("breakdown", {}).get(ph, {}).items():
            if isinstance(clocks, (int, float)):
                m[f"{ph}_{b}"] = clocks
    m["total_cycles"] = report.get("total_cycles")
    total_ms = report.get("total_ms")
    m["total_ms"] = total_ms
    m["stereo_fps"] = 1000.0 / total_ms if total_ms else None
    ddr2 = report.get("ddr2", {})
    m["ddr2_efficiency"] = ddr2.get("efficiency")
    m["ddr2_efficiency_whole_run"] = ddr2.get("whole_run", {}).get("efficiency")
    res = report.get("resources", {})
    for k, v in res.items():
        if isinstance(v, dict) and "used" in v and "available" in v:
            m[f"{k}_used"], m[f"{k}_available"] = v["used"], v["available"]
    m["block_rams_if_ramb18_paired"] = res.get("block_rams_if_ramb18_paired")
    m["fits"] = res.get("fits")
    for side in ("left", "right"):
        img = report.get("images", {}).get(side, {})
        m[f"{side}_corners_found"] = img.get("corners_found", {}).get("mean")
        m[f"{side}_corners_stored"] = img.get("corners_stored", {}).get("mean")
    system = report.get("system", {})
    m["system_fps"] = system.get("fps")
    m["frames_dropped"] = system.get("frames_dropped")
    latency = system.get("latency_ms", {})
    m["capture_to_corners_ms"] = latency.get("capture_to_corners", {}).get("mean")
    m["capture_to_display_ms"] = latency.get("capture_to_display", {}).get("mean")
    stereo = report.get("stereo")
    if stereo:
        m["stereo_cycles"] = stereo.get("cycles")
        m["stereo_ms"] = stereo.get("ms")
        m["stereo_occupancy_active"] = stereo.get("occupancy_active")
        for b in STEREO_BREAKDOWN:
            m[f"stereo_{b}"] = stereo.get("breakdown", {}).get(b)
        m["stereo_ddr2_rows_read"] = stereo.get("ddr2", {}).get("rows_read")
        m["stereo_ddr2_bytes_read"] = stereo.get("ddr2", {}).get("bytes_read")
        m["stereo_matches"] = stereo.get("matches_found", {}).get("mean")
        m["processing_fps_with_matching"] = stereo.get("processing_fps_with_matching")
    return m


MISMATCH = ("report.json's configuration or input hashes are not the ones hvp-sweep worked out for this "
            "point, so a resume will run it again")


def point_row(point, folder, just_run=False):
    """The point's row from its folder, or None when the folder does not hold this point. A
    point just run is taken as it is, with a note when its report does not match its key."""
    status = read_json(os.path.join(folder, "status.json"))
    if not status or json.dumps(status.get("key"), sort_keys=True) != point.key:
        return None
    report = read_json(os.path.join(folder, "report.json"))
    mismatch = report is not None and harris.report_key(report) != point.key
    if mismatch and not just_run:
        return None  # another configuration or other input content ran there
    name, left, right = point.pair
    row = {"point": point.id, **point.values, "input": name, "left": left, "right": right,
           "frames": json.loads(point.key)["frames"]}
    inputs = (report or {}).get("provenance", {}).get("inputs", {})
    keys = json.loads(point.key)["inputs"]
    row["left_input"] = harris.report_input_key(inputs["left"]) if "left" in inputs else keys[0]
    row["right_input"] = harris.report_input_key(inputs["right"]) if "right" in inputs else keys[1]
    row["status"] = status_of(status.get("exit_code"), report is not None)
    row["exit_code"] = status.get("exit_code")
    row["error"] = status.get("error", "") or (MISMATCH if mismatch else "")
    row["wall_s"] = status.get("wall_s")
    row["git_revision"] = (report or {}).get("provenance", {}).get("git_revision", "")
    if row["status"] == "ok":
        row.update(metrics(report))
    return row


def earlier_rows(path):
    """An earlier results.csv's rows by point id (text, as written)."""
    try:
        with open(path, newline="") as f:
            return {r["point"]: r for r in csv.DictReader(f) if r.get("point")}
    except (OSError, csv.Error, KeyError):
        return {}


def cell(v):
    # A flag as config and harris-vp spell it (true / false), not Python's True / False.
    if isinstance(v, bool):
        return "true" if v else "false"
    return "" if v is None else v


def write(path, rows, grid_names):
    cols = head_columns(grid_names) + metric_columns()
    extra = [c for r in rows for c in r if c not in cols and c not in TAIL]
    cols += list(dict.fromkeys(extra)) + TAIL
    tmp = path + ".part"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({c: cell(r.get(c)) for c in cols})
    os.replace(tmp, path)
