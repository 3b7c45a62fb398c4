"""tools/hvp-sweep end to end: a small grid on a LocalCluster over the loopback interface, each
row against a single harris-vp run of the same point, a failing point's row, resume, the plot.
HARRIS_VP and HVP_SWEEP name the programs (tests/tools/CMakeLists.txt sets them)."""

import csv
import io
import json
import os
import shutil
import subprocess
import tempfile
import unittest

HARRIS_VP = os.environ["HARRIS_VP"]
HVP_SWEEP = os.environ["HVP_SWEEP"]
GRID = ["--grid", "board.clock_mhz=50,100", "--grid", "accel.arch=shared,dedicated"]
# A phase timeout of 1 us stops the firmware at the first phase: harris-vp exits 1.
GROWN = GRID + ["--grid", "fw.phase_timeout_us=200000,1"]
PLOT = ["--plot", "stereo_fps,block_rams_used", "--x", "board.clock_mhz"]


def sweep(*args):
    return subprocess.run([HVP_SWEEP, "--harris-vp", HARRIS_VP, "--workers", "2", *args],
                          capture_output=True, text=True, timeout=600)


def rows(text):
    return list(csv.DictReader(io.StringIO(text)))


def single_run(folder, settings):
    cmd = [HARRIS_VP, "--quiet", "--save-frames", "none", "--out", folder]
    for name, value in settings.items():
        cmd += ["--set", f"{name}={value}"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    with open(os.path.join(folder, "report.json")) as f:
        return p, json.load(f)


class SweepTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.scratch = tempfile.mkdtemp(prefix="hvp-sweep-test-")
        cls.out = os.path.join(cls.scratch, "sweep")
        cls.first = sweep(*GRID, "--out", cls.out, *PLOT)
        cls.first_csv = cls._csv()
        with open(os.path.join(cls.out, "plot.png"), "rb") as f:
            cls.first_plot = f.read()
        cls.second = sweep(*GRID, "--out", cls.out, *PLOT)
        cls.second_csv = cls._csv()
        # The same sweep as a file: the same points, so all of them reused.
        cls.sweep_file = os.path.join(cls.scratch, "sweep.json")
        with open(cls.sweep_file, "w") as f:
            json.dump({"grid": {"board.clock_mhz": [50, 100], "accel.arch": ["shared", "dedicated"]},
                       "inputs": [{"name": "scene", "left": "scene:left", "right": "scene:right"}],
                       "frames": 1, "plot": {"x": "board.clock_mhz", "y": ["stereo_fps"]}}, f)
        cls.from_file = sweep(cls.sweep_file, "--out", cls.out)
        cls.from_file_csv = cls._csv()
        cls.grown = sweep(*GROWN, "--out", cls.out)
        cls.grown_csv = cls._csv()
        cls.plot_after_grown = os.path.exists(os.path.join(cls.out, "plot.png"))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.scratch)

    @classmethod
    def _csv(cls):
        path = os.path.join(cls.out, "results.csv")
        if not os.path.exists(path):
            return ""
        with open(path) as f:
            return f.read()

    def test_first_call_runs_every_point_of_the_grid(self):
        self.assertEqual(self.first.returncode, 0, self.first.stderr)
        table = rows(self.first_csv)
        self.assertEqual([(r["board.clock_mhz"], r["accel.arch"]) for r in table],
                         [("50.0", "shared"), ("50.0", "dedicated"), ("100.0", "shared"), ("100.0", "dedicated")])
        self.assertEqual({r["status"] for r in table}, {"ok"})
        self.assertIn("4 points (4 run, 0 reused, 0 failed)", self.first.stdout)
        # Piped, the progress is a line a point, not a bar redrawn with carriage returns.
        self.assertIn("hvp-sweep: 4/4 ", self.first.stderr)
        self.assertNotIn("\r", self.first.stderr)

    def test_each_row_is_what_a_single_run_of_its_point_reports(self):
        for r in rows(self.first_csv):
            settings = {"board.clock_mhz": r["board.clock_mhz"], "accel.arch": r["accel.arch"]}
            with self.subTest(**settings):
                p, report = single_run(os.path.join(self.scratch, "single", r["point"]), settings)
                self.assertEqual(p.returncode, 0, p.stderr)
                self.assertEqual(int(r["total_cycles"]), report["total_cycles"])
                for phase, v in report["phases"].items():
                    self.assertEqual(int(r[f"{phase}_cycles"]), v["cycles"])
                    self.assertEqual(float(r[f"{phase}_occupancy_total"]), v["occupancy_total"])
                self.assertEqual(float(r["total_ms"]), report["total_ms"])
                self.assertEqual(float(r["stereo_fps"]), 1000.0 / report["total_ms"])
                self.assertEqual(float(r["ddr2_efficiency"]), report["ddr2"]["efficiency"])
                for side in ("left", "right"):
                    self.assertEqual(float(r[f"{side}_corners_stored"]),
                                     report["images"][side]["corners_stored"]["mean"])
                for kind in ("block_rams", "ramb36", "ramb18", "dsp48e"):
                    self.assertEqual(int(r[f"{kind}_used"]), report["resources"][kind]["used"])
                    self.assertEqual(int(r[f"{kind}_available"]), report["resources"][kind]["available"])
                self.assertEqual(r["fits"], json.dumps(report["resources"]["fits"]))  # true / false, as JSON
        # The grid's points differ where they should: dedicated does not fit, shared does.
        fits = {r["accel.arch"]: r["fits"] for r in rows(self.first_csv)}
        self.assertEqual(fits, {"shared": "true", "dedicated": "false"})

    def test_the_plot_is_a_png_and_a_sweep_without_plot_leaves_none_behind(self):
        head = self.first_plot[:24]
        # The grown sweep asked for no plot: the earlier one, of other rows, is gone.
        self.assertFalse(self.plot_after_grown)
        self.assertEqual(head[:8], b"\x89PNG\r\n\x1a\n")
        width, height = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
        self.assertGreater(width, 100)
        self.assertGreater(height, 100)

    def test_each_point_runs_on_one_host_thread_which_is_no_part_of_its_identity(self):
        # Points run side by side, one a core: host.threads=1, and the second call above still
        # reused them (host.* parameters change how fast a run goes, not what it gives).
        folders = sorted(os.listdir(os.path.join(self.out, "points")))
        self.assertGreaterEqual(len(folders), 4)
        for point in folders:
            with open(os.path.join(self.out, "points", point, "status.json")) as f:
                command = json.load(f)["command"]
            self.assertIn("host.threads=1", command, point)
            with open(os.path.join(self.out, "points", point, "report.json")) as f:
                self.assertEqual(json.load(f)["config"]["host.threads"]["value"], 1, point)

    def test_a_second_call_reuses_every_point(self):
        self.assertEqual(self.second.returncode, 0, self.second.stderr)
        self.assertIn("4 points (0 run, 4 reused, 0 failed)", self.second.stdout)
        self.assertEqual(self.second_csv, self.first_csv)

    def test_the_same_sweep_from_a_file_is_the_same_points(self):
        self.assertEqual(self.from_file.returncode, 0, self.from_file.stderr)
        self.assertIn("4 points (0 run, 4 reused, 0 failed)", self.from_file.stdout)
        self.assertEqual(self.from_file_csv, self.first_csv)

    def test_a_grown_grid_runs_only_its_new_points_and_a_failing_point_is_a_row(self):
        self.assertEqual(self.grown.returncode, 0, self.grown.stderr)
        # The points with the default phase timeout are the same configurations as before.
        self.assertIn("8 points (4 run, 4 reused, 4 failed)", self.grown.stdout)
        table = rows(self.grown_csv)
        before = {r["point"]: r for r in rows(self.first_csv)}
        kept = [r for r in table if r["fw.phase_timeout_us"] == "200000"]
        self.assertEqual(sorted(r["point"] for r in kept), sorted(before))
        for r in kept:
            self.assertEqual(r["total_cycles"], before[r["point"]]["total_cycles"])
        failing = [r for r in table if r["fw.phase_timeout_us"] == "1"]
        self.assertEqual(len(failing), 4)
        p, _ = single_run(os.path.join(self.scratch, "failing"),
                          {"board.clock_mhz": "50", "accel.arch": "shared", "fw.phase_timeout_us": "1"})
        self.assertEqual(p.returncode, 1)
        for r in failing:
            self.assertEqual((r["status"], r["exit_code"], r["total_cycles"]), ("failed", "1", ""))
            self.assertIn("timed out after 1 us", r["error"])
            self.assertEqual(len(r["error"].splitlines()), 1)
        # The folder named in harris-vp's line differs between the two runs; the rest is the same.
        shared50 = next(r for r in failing if r["board.clock_mhz"] == "50.0" and r["accel.arch"] == "shared")
        self.assertEqual(shared50["error"].split(" (stopped")[0], p.stderr.strip().split(" (stopped")[0])


class SystemAndStereoColumnsTest(unittest.TestCase):
    """Both firmware modes with and without the stereo matcher, two frames: the board's frame rate
    and the matcher's figures are columns, each the single run's, empty where the matcher is off."""

    def test_each_row_has_its_single_run_s_system_and_stereo_figures(self):
        scratch = tempfile.mkdtemp(prefix="hvp-sweep-test-")
        try:
            out = os.path.join(scratch, "sweep")
            p = sweep("--grid", "fw.pipeline=sequential,overlap", "--grid", "stereo.enable=false,true",
                      "--frames", "2", "--out", out)
            self.assertEqual(p.returncode, 0, p.stderr)
            with open(os.path.join(out, "results.csv")) as f:
                table = rows(f.read())
            self.assertEqual(len(table), 4)
            fps = {}
            for r in table:
                # results.csv has the values as config records them (a flag as true / false).
                settings = {"fw.pipeline": r["fw.pipeline"], "stereo.enable": r["stereo.enable"]}
                with self.subTest(**settings):
                    folder = os.path.join(scratch, "single", r["point"])
                    cmd = [HARRIS_VP, "--quiet", "--save-frames", "none", "--frames", "2", "--out", folder]
                    for name, value in settings.items():
                        cmd += ["--set", f"{name}={value}"]
                    self.assertEqual(subprocess.run(cmd, timeout=120).returncode, 0)
                    with open(os.path.join(folder, "report.json")) as f:
                        report = json.load(f)
                    system = report["system"]
                    self.assertEqual(float(r["system_fps"]), system["fps"])
                    self.assertEqual(int(r["frames_dropped"]), system["frames_dropped"])
                    self.assertEqual(float(r["capture_to_display_ms"]),
                                     system["latency_ms"]["capture_to_display"]["mean"])
                    fps[r["fw.pipeline"]] = float(r["system_fps"])
                    if settings["stereo.enable"] == "true":
                        st = report["stereo"]
                        self.assertEqual(float(r["stereo_cycles"]), st["cycles"])
                        self.assertEqual(float(r["stereo_matches"]), st["matches_found"]["mean"])
                        self.assertEqual(float(r["stereo_occupancy_active"]), st["occupancy_active"])
                        # Where the clocks go, each the report's, adding up to the matcher's clocks.
                        parts = ["busy", "window_fill", "pipeline_drain", "coordinate_reads", "candidate_scan",
                                 "label_accept", "ddr2_row_wait"]
                        for b in parts:
                            self.assertEqual(float(r[f"stereo_{b}"]), st["breakdown"][b], b)
                        self.assertEqual(sum(float(r[f"stereo_{b}"]) for b in parts), float(r["stereo_cycles"]))
                        self.assertEqual(float(r["stereo_ddr2_rows_read"]), st["ddr2"]["rows_read"])
                        self.assertEqual(float(r["stereo_ddr2_bytes_read"]), st["ddr2"]["bytes_read"])
                        self.assertEqual(float(r["processing_fps_with_matching"]),
                                         report["stereo"]["processing_fps_with_matching"])
                    else:
                        self.assertEqual((r["stereo_cycles"], r["stereo_matches"], r["stereo_ddr2_row_wait"]),
                                         ("", "", ""))
            # The modes differ where they should: the pipelined firmware takes every sensor frame.
            self.assertGreater(fps["overlap"], 2.5 * fps["sequential"])
        finally:
            shutil.rmtree(scratch)


class BadSweepTest(unittest.TestCase):
    def setUp(self):
        self.scratch = tempfile.mkdtemp(prefix="hvp-sweep-test-")
        self.out = os.path.join(self.scratch, "sweep")

    def tearDown(self):
        shutil.rmtree(self.scratch)

    def refused(self, *args):
        p = sweep(*args, "--out", self.out)
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertEqual(len(p.stderr.splitlines()), 1, p.stderr)
        self.assertFalse(os.path.exists(self.out), "nothing is written before the sweep is refused")
        return p.stderr

    def test_an_unknown_parameter_is_named_before_anything_runs(self):
        err = self.refused("--grid", "board.clock_mz=50,100")
        self.assertIn("board.clock_mz is not a harris-vp parameter", err)
        self.assertIn("did you mean board.clock_mhz?", err)

    def test_a_bad_value_is_found_by_harris_vp_before_anything_runs(self):
        err = self.refused("--grid", "accel.sogp.depth=10,65")
        self.assertEqual(err, "hvp-sweep: harris-vp: --set accel.sogp.depth=65 is outside 1..64\n")
        # Not a number at all: harris-vp's line too (the sweep's own value parsing failed first).
        err = self.refused("--grid", "accel.sogp.depth=abc,3")
        self.assertEqual(err, "hvp-sweep: harris-vp: --set accel.sogp.depth=abc is not a whole number in 1..64\n")
        err = self.refused("--grid", "board.clock_mhz=50,fast")
        self.assertEqual(err, "hvp-sweep: harris-vp: --set board.clock_mhz=fast is not a decimal number in 10..500\n")

    def test_an_unknown_key_of_a_sweep_file_is_named(self):
        path = os.path.join(self.scratch, "sweep.json")
        with open(path, "w") as f:
            json.dump({"grid": {"board.clock_mhz": [50]}, "frame": 2}, f)
        err = self.refused(path)
        self.assertIn("unknown key frame", err)

    def test_a_plot_of_points_that_all_failed_is_no_plot_and_says_so(self):
        # A phase timeout of 1 us stops every point; the sweep itself runs (exit 0), with no plot.
        p = sweep("--grid", "board.clock_mhz=50,100", "--grid", "fw.phase_timeout_us=1", "--out", self.out,
                  "--plot", "stereo_fps", "--x", "board.clock_mhz")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("hvp-sweep: plot: no point ran ok: nothing to plot, no plot written", p.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.out, "plot.png")))

    def test_a_binary_sweep_file_is_one_line(self):
        path = os.path.join(self.scratch, "sweep.db")
        with open(path, "wb") as f:
            f.write(b"SQLite format 3\x00\xff\xfe\x80" * 8)
        err = self.refused(path)
        self.assertIn("sweep.db: not JSON", err)

    def test_an_out_folder_that_cannot_be_made_is_one_line(self):
        a_file = os.path.join(self.scratch, "a_file")
        open(a_file, "w").close()
        cases = [("/proc/hvp-sweep-out", "--out /proc/hvp-sweep-out: cannot be created (/proc cannot be written)"),
                 (os.path.join(a_file, "sub"), f"--out {a_file}/sub: {a_file} is not a folder"),
                 (a_file, f"--out {a_file}: exists and is not a folder")]
        for out, message in cases:
            p = sweep("--grid", "board.clock_mhz=50", "--out", out)
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertEqual(p.stderr, f"hvp-sweep: {message}\n")
        self.assertEqual(os.listdir(self.scratch), ["a_file"], "nothing made")

    def test_output_piped_into_a_reader_that_stops_is_no_error(self):
        p = subprocess.run(f"'{HVP_SWEEP}' --help | head -c 0", shell=True, capture_output=True, text=True,
                           timeout=60)
        self.assertEqual(p.stderr, "")

    def test_a_missing_input_is_found_before_anything_runs(self):
        err = self.refused("--grid", "board.clock_mhz=50", "--left", os.path.join(self.scratch, "none.png"),
                           "--right", "scene:right")
        self.assertIn("none.png", err)


if __name__ == "__main__":
    unittest.main()
