#!/usr/bin/env python3
"""bench/bench_vp.sh and its summary: the interval that decides the speed goal, and a short
run of the script itself (its output, its refusals, nothing left behind)."""
import os
import random
import subprocess
import sys
import tempfile
import unittest

BENCH = os.path.join(os.environ["HVP_SOURCE_DIR"], "bench")
sys.path.insert(0, BENCH)
import bench_vp_summary as summary  # noqa: E402


class MedianInterval(unittest.TestCase):
    def test_order_statistics_of_the_binomial_tables(self):
        # Tables of the median's interval at 95 %: ranks 2 and 8 of 9, 10 and 22 of 31 (1-based).
        self.assertEqual(summary.median_interval(list(range(9))), (1, 7))
        self.assertEqual(summary.median_interval(list(range(31))), (9, 21))
        self.assertEqual(summary.median_interval(list(range(6))), (0, 5))  # 1 - 2/64 = 0.969

    def test_too_few_rounds_give_no_interval(self):
        self.assertIsNone(summary.median_interval([1.0, 1.1, 1.2, 1.3, 1.4]))  # 1 - 2/32 < 0.95

    def test_the_input_order_does_not_matter(self):
        xs = [1.0 + i / 100 for i in range(31)]
        shuffled = xs[:]
        random.Random(7).shuffle(shuffled)
        self.assertEqual(summary.median_interval(shuffled), (xs[9], xs[21]))


class Verdict(unittest.TestCase):
    def test_decided_only_where_the_interval_lies_on_one_side(self):
        self.assertEqual(summary.verdict((1.02, 1.08)), "within 10 %")
        self.assertEqual(summary.verdict((1.02, 1.10)), "within 10 %")
        self.assertEqual(summary.verdict((1.11, 1.20)), "more than 10 % slower")
        self.assertTrue(summary.verdict((1.05, 1.15)).startswith("undecided"))
        self.assertTrue(summary.verdict(None).startswith("undecided"))

    def test_the_sequential_time_by_the_same_rule(self):
        self.assertEqual(summary.time_verdict((7.0, 9.1)), "within 9.3 ms")
        self.assertEqual(summary.time_verdict((7.0, 9.3)), "within 9.3 ms")
        self.assertEqual(summary.time_verdict((9.31, 9.8)), "over 9.3 ms")
        self.assertTrue(summary.time_verdict((9.0, 9.5)).startswith("undecided"))
        self.assertTrue(summary.time_verdict(None).startswith("undecided"))


class Script(unittest.TestCase):
    def run_bench(self, *args):
        with tempfile.TemporaryDirectory() as tmp:
            env = dict(os.environ, TMPDIR=tmp)
            p = subprocess.run(["bash", os.path.join(BENCH, "bench_vp.sh"), *args], env=env,
                               capture_output=True, text=True, timeout=600)
            self.assertEqual(os.listdir(tmp), [], "bench_vp.sh left files behind")
        return p

    def test_a_short_run_reports_every_case_and_the_goal(self):
        p = self.run_bench("--runs", "6", "--short", "1", "--long", "2")
        self.assertEqual(p.returncode, 0, p.stderr)
        lines = p.stdout.splitlines()
        inputs = ["repeated", "sequence"] if os.path.exists(
            "/usr/share/doc/opencv-doc/examples/data/left01.jpg") else ["scene"]
        for name in inputs:
            for mode, sim in (("sequential", "10.00 fps simulated"), ("overlap", "30.01 fps simulated")):
                row = [l for l in lines if l.split()[:2] == [mode, name]]
                self.assertEqual(len(row), 1, p.stdout)
                self.assertIn(sim, row[0])
            for what in ("wall", "CPU"):
                ratio = [l for l in lines if l.startswith(f"overlap / sequential, {name}, {what}: ")]
                self.assertEqual(len(ratio), 1, p.stdout)
                self.assertIn("95 % interval of the median", ratio[0])
            self.assertEqual(len([l for l in lines if l.startswith(f"  the goal on {name}: overlap ")]), 1, p.stdout)
            self.assertEqual(len([l for l in lines if l.startswith(f"  the goal on {name}: sequential ")]), 1,
                             p.stdout)
            time = [l for l in lines if l.startswith(f"sequential, {name}: ")]
            self.assertEqual(len(time), 1, p.stdout)
            self.assertIn("ms a frame, 95 % interval of the median", time[0])

    def test_the_modes_take_turns_at_going_first(self):
        # A stand-in harris-vp that logs the mode of each run and writes the one report field
        # the script reads: the order of the runs is what this checks, not their times.
        with tempfile.TemporaryDirectory() as build:
            os.makedirs(os.path.join(build, "bin"))
            log = os.path.join(build, "runs.log")
            fake = os.path.join(build, "bin", "harris-vp")
            with open(fake, "w") as f:
                f.write("#!/bin/sh\n"
                        "out=; mode=; prev=\n"
                        "for a in \"$@\"; do\n"
                        "  [ \"$prev\" = --out ] && out=$a\n"
                        "  case $a in fw.pipeline=*) mode=${a#fw.pipeline=} ;; esac\n"
                        "  prev=$a\n"
                        "done\n"
                        f"echo $mode >>{log}\n"
                        "mkdir -p \"$out\"\n"
                        "echo '{\"system\": {\"fps\": 1, \"frames_dropped\": 0}}' >\"$out/report.json\"\n")
            os.chmod(fake, 0o755)
            with tempfile.TemporaryDirectory() as tmp:
                p = subprocess.run(["bash", os.path.join(BENCH, "bench_vp.sh"), "--runs", "4", "--short", "1", "--long",
                                    "2"], env=dict(os.environ, TMPDIR=tmp, BUILD_DIR=build), capture_output=True,
                                   text=True, timeout=120)
                self.assertEqual(os.listdir(tmp), [], "bench_vp.sh left files behind")
            self.assertEqual(p.returncode, 0, p.stderr)
            modes = open(log).read().split()
        inputs = 2 if os.path.exists("/usr/share/doc/opencv-doc/examples/data/left01.jpg") else 1
        per_round = 4 * inputs  # each input: each mode's short run and long run
        self.assertEqual(len(modes), 4 * per_round)
        firsts = [modes[r * per_round] for r in range(4)]
        self.assertEqual(firsts, ["sequential", "overlap", "sequential", "overlap"])
        for r in range(4):  # within a round, every input runs its two modes in the round's order
            rnd = modes[r * per_round:(r + 1) * per_round]
            for i in range(inputs):
                self.assertEqual(rnd[4 * i:4 * i + 4], [firsts[r]] * 2 + [rnd[4 * i + 2]] * 2)
                self.assertNotEqual(rnd[4 * i + 2], firsts[r])

    def test_bad_options_are_refused_in_one_line(self):
        for args, what in ((["--runs", "0"], "0 is not a whole number"), (["--short", "3", "--long", "2"], "must exceed"),
                           (["--frobnicate"], "unknown option --frobnicate")):
            p = self.run_bench(*args)
            self.assertEqual(p.returncode, 2, args)
            self.assertEqual(p.stdout, "")
            self.assertEqual(len(p.stderr.splitlines()), 1, p.stderr)
            self.assertIn(what, p.stderr)


if __name__ == "__main__":
    unittest.main()
