#!/usr/bin/env python3
"""The summary of bench/bench_vp.sh: steady state, CPU time and start-up per case, and the
two firmware modes' ratio with how far it can be trusted.

    bench_vp_summary.py RESULTS SHORT LONG RUNS

RESULTS has one line a round and case, "mode input wall(S) cpu(S) wall(L) cpu(L)" in
seconds, and one "mode input sim <text>" line a case (the simulated frame rate).
"""
import math
import statistics
import sys

GOAL_RATIO = 1.10  # issue 13: the pipelined mode within 10 % of the sequential one
# Issue 13: the sequential mode's steady state at most half the board's 18.57 ms a stereo frame.
GOAL_SEQUENTIAL_MS = 9.3


def median_interval(xs, confidence=0.95):
    """A distribution-free interval that holds the median with at least `confidence`: the
    order statistics j and n - 1 - j (0-based) for the largest j with P(j < B < n - j) >=
    confidence, B ~ Binomial(n, 1/2) the count of values below the median. None when even
    [min, max] falls short (fewer than 6 values at 95 %)."""
    xs, n = sorted(xs), len(xs)
    best = None
    for j in range(n // 2):
        if sum(math.comb(n, k) for k in range(j + 1, n - j)) / 2**n < confidence:
            break
        best = j
    return None if best is None else (xs[best], xs[n - 1 - best])


def decide(interval, goal, within, over):
    """A goal decided only where the interval of the median lies on one side of it."""
    if interval is None:
        return "undecided (too few rounds for an interval)"
    lo, hi = interval
    if hi <= goal:
        return within
    if lo > goal:
        return over
    return "undecided (the interval straddles the goal; more rounds narrow it)"


def verdict(interval, goal=GOAL_RATIO):
    """The pipelined mode's ratio to the sequential one."""
    pct = round(100 * (goal - 1))
    return decide(interval, goal, f"within {pct} %", f"more than {pct} % slower")


def time_verdict(interval_ms, goal_ms=GOAL_SEQUENTIAL_MS):
    """The sequential mode's steady state, ms a frame."""
    return decide(interval_ms, goal_ms, f"within {goal_ms} ms", f"over {goal_ms} ms")


def read_results(path):
    cases, sims = {}, {}
    for line in open(path):
        f = line.split()
        if f[2] == "sim":
            sims[(f[0], f[1])] = " ".join(f[3:])
            continue
        cases.setdefault((f[0], f[1]), []).append(tuple(map(float, f[2:6])))
    return cases, sims


def main(argv):
    path, short, long_, runs = argv[1], int(argv[2]), int(argv[3]), int(argv[4])
    cases, sims = read_results(path)
    print(f"harris-vp, {runs} runs of {short} and {long_} stereo frames each (median, fastest)")
    print(f"{'mode':<11} {'input':<9} {'steady ms/frame':>16} {'CPU ms/frame':>14} {'start-up ms':>12}   simulated")
    steadies, cpus = {}, {}
    for (mode, name), rs in sorted(cases.items(), key=lambda c: (c[0][0] != "sequential", c[0])):
        steady = [(tl - ts) / (long_ - short) for ts, _, tl, _ in rs]
        cpu = [(cl - cs) / (long_ - short) for _, cs, _, cl in rs]
        steadies[(mode, name)], cpus[(mode, name)] = steady, cpu
        start = [r[0] - short * st for r, st in zip(rs, steady)]
        print(f"{mode:<11} {name:<9} {1000 * statistics.median(steady):8.2f} ({1000 * min(steady):5.2f})"
              f" {1000 * statistics.median(cpu):7.2f} ({1000 * min(cpu):5.2f})"
              f" {1000 * statistics.median(start):6.0f} ({1000 * min(start):4.0f})   {sims.get((mode, name), '')}")
    for (mode, name), steady in steadies.items():
        if mode != "sequential":
            continue
        ci = median_interval([1000 * x for x in steady])
        between = f", 95 % interval of the median {ci[0]:.2f} to {ci[1]:.2f}" if ci else ""
        print(f"sequential, {name}: {1000 * statistics.median(steady):.2f} ms a frame{between}")
        print(f"  the goal on {name}: sequential {time_verdict(ci)}")
    for (mode, name), steady in steadies.items():
        seq = ("sequential", name)
        if mode != "overlap" or seq not in steadies:
            continue
        for what, a, b in (("wall", steady, steadies[seq]), ("CPU", cpus[(mode, name)], cpus[seq])):
            # The rounds' own ratios: the two modes of a round run seconds apart, so the host's
            # drift (tens of per cent within minutes) falls on both alike.
            ratios = [o / s for o, s in zip(a, b)]
            # How far one round's ratio can be trusted on this host (the quartiles, which do
            # not narrow with more rounds) and where their median lies (the interval, which does).
            spread = ""
            if len(ratios) >= 4:
                q = statistics.quantiles(ratios, n=4)
                spread = f"; quartiles {q[0]:.3f} to {q[2]:.3f}"
            ci = median_interval(ratios)
            if ci:
                spread += f"; 95 % interval of the median {ci[0]:.3f} to {ci[1]:.3f}"
            print(f"overlap / sequential, {name}, {what}: {statistics.median(ratios):.3f}"
                  f" (median of the rounds' ratios{spread})")
            if what == "wall":
                print(f"  the goal on {name}: overlap {verdict(ci)}")
    print("board: 18.57 ms of processing a stereo frame (paper); goal: steady <= 9.3 ms sequential, overlap within 10 %")


if __name__ == "__main__":
    main(sys.argv)
