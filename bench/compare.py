"""Side-by-side benchmark of Moorlab and MoorDyn 2.7.2 on the report's test
line under forced heave (bench/moordyn_line.py, examples/heave_line.rs),
each at its best honest setting, run by bench/compare.sh:

1. Each program's converged answer: MoorDyn with RK4 at 0.5 ms (checked
   against 0.25 ms), Moorlab with Dormand-Prince at 1e-9.
2. MoorDyn's cheapest setting within 0.3% of its own converged steady max
   and min tension: every scheme it offers that suits (Euler, Heun, RK2,
   RK4, AB3, AB4), each at its largest time step dtM that reaches that
   accuracy (from the coupling step down to 1 ms; accuracy is not monotone
   in dtM: RK2 is within 0.1% at 7.5 ms and 0.45% off at 5 ms), with
   coupling steps of 10, 20 and 50 ms; its output file off; the fastest of
   these, timed once each here.
3. Five rounds, interleaved: MoorDyn at that setting, then Moorlab's
   default (what a user gets), then Moorlab's Rosenbrock-W at 1e-4 and
   1e-3; each timed over its stepping loop only (initialisation apart),
   each side's time in a round the median of three runs in one process
   (MoorDyn's in this one, Moorlab's in its own).
   Medians, and the ratio for the default first; then how much of
   MoorDyn's time is the Python loop that drives it (bench/moordyn_line.py,
   `harness`), and the ratio without it.

Prints tables; the ratios are printed, not asserted."""

import json
import os
import statistics
import subprocess
import sys

import moordyn_line as md

ML = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "target", "release", "examples", "heave_line")
TOLERANCE = 0.003
ROUNDS = 5
RUNS_PER_ROUND = 3


def moorlab(*args, runs=1):
    """One `heave_line` process of `runs` runs: its median wall time, max
    and min steady tension, and its JSON."""
    out = subprocess.run([ML, str(runs), *map(str, args)], capture_output=True, text=True, check=True)
    r = json.loads(out.stdout)
    return r["wall_seconds"], r["max_tension"], r["min_tension"], r


def error(result, ref):
    """Largest relative error of the steady max and min tension."""
    _, mx, mn = result[:3]
    if mx != mx or mn != mn:
        return float("inf")
    return max(abs(mx / ref[1] - 1), abs(mn / ref[2] - 1))


def main():
    print("==> converged answers", flush=True)
    md_ref = md.run("RK4", 0.0005, 0.01)
    md_check = md.run("RK4", 0.00025, 0.01)
    ml_ref = moorlab(10, 1, 300, "dopri5", 1e-9)
    print(f"MoorDyn RK4 0.5 ms: max {md_ref[1]/1e3:.3f} kN, min {md_ref[2]/1e3:.3f} kN "
          f"(0.25 ms differs by {100*error(md_check, md_ref):.4f}%)")
    print(f"Moorlab Dormand-Prince 1e-9: max {ml_ref[1]/1e3:.3f} kN, min {ml_ref[2]/1e3:.3f} kN")

    print(f"==> MoorDyn's cheapest setting within {100*TOLERANCE:.1f}% of its converged tensions", flush=True)
    found = []
    for scheme in ["Euler", "Heun", "RK2", "RK4", "AB3", "AB4"]:
        for coupling in [0.01, 0.02, 0.05]:
            for dt in [0.05, 0.025, 0.02, 0.01, 0.0075, 0.005, 0.004, 0.003, 0.0025, 0.002, 0.0015, 0.001]:
                if dt > coupling:
                    continue
                r = md.run(scheme, dt, coupling)
                e = error(r, md_ref)
                if e <= TOLERANCE:
                    wall = statistics.median([r[0]] + [md.run(scheme, dt, coupling)[0] for _ in range(2)])
                    print(f"  {scheme:5} dtM {1e3*dt:5.2f} ms, coupling {1e3*coupling:3.0f} ms: "
                          f"{wall:.3f} s (median of 3), error {100*e:.3f}%")
                    found.append((wall, scheme, dt, coupling))
                    break
            else:
                print(f"  {scheme:5} coupling {1e3*coupling:3.0f} ms: none within {100*TOLERANCE:.1f}% down to 1 ms")
    _, scheme, dt, coupling = min(found)
    best = f"MoorDyn 2.7.2, {scheme} {1e3*dt:g} ms, coupling {1e3*coupling:g} ms"
    print(f"cheapest: {best}")

    print(f"==> {ROUNDS} interleaved rounds", flush=True)
    # Each side, each round: RUNS_PER_ROUND runs in one process, their
    # median (MoorDyn's in this Python process, Moorlab's in its own).
    def moordyn_side():
        runs = [md.run(scheme, dt, coupling) for _ in range(RUNS_PER_ROUND)]
        return sorted(runs, key=lambda r: r[0])[len(runs) // 2]
    sides = {
        best: moordyn_side,
        "Moorlab default": lambda: moorlab(10, 1, 300, runs=RUNS_PER_ROUND),
        "Moorlab Dormand-Prince 1e-6 (the default before auto)": lambda: moorlab(10, 1, 300, "dopri5", 1e-6, runs=RUNS_PER_ROUND),
        "Moorlab Rosenbrock-W 1e-4": lambda: moorlab(10, 1, 300, "rosenbrock", 1e-4, runs=RUNS_PER_ROUND),
        "Moorlab Rosenbrock-W 1e-3": lambda: moorlab(10, 1, 300, "rosenbrock", 1e-3, runs=RUNS_PER_ROUND),
    }
    walls = {name: [] for name in sides}
    harness = []
    last = {}
    for _ in range(ROUNDS):
        for name, side in sides.items():
            r = side()
            walls[name].append(r[0])
            last[name] = r
        harness.append(statistics.median(md.harness(coupling) for _ in range(RUNS_PER_ROUND)))
    md_wall = statistics.median(walls[best])
    default = statistics.median(walls["Moorlab default"])
    python = statistics.median(harness)
    print()
    print(f"Moorlab's default is {md_wall/default:.2f}x MoorDyn's speed at its best honest setting "
          f"({best}), stepping loops only, median of {ROUNDS} interleaved rounds "
          f"(each side's time in a round: the median of {RUNS_PER_ROUND} runs in one process).")
    print(f"Of MoorDyn's {md_wall:.3f} s, {python:.3f} s is its Python loop alone (MoorDyn's calls "
          f"replaced by functions that do nothing, median of {ROUNDS}, interleaved); without it "
          f"the default is {(md_wall - python)/default:.2f}x.")
    print()
    print(f"{'':52}{'wall (s)':>10}{'range (s)':>16}{'vs MoorDyn':>12}{'max T (kN)':>12}{'min T (kN)':>12}{'error vs own converged':>24}")
    for name in sides:
        w = walls[name]
        ref = md_ref if name == best else ml_ref
        r = last[name]
        print(f"{name:52}{statistics.median(w):10.3f}{f'{min(w):.3f}-{max(w):.3f}':>16}"
              f"{md_wall/statistics.median(w):11.2f}x{r[1]/1e3:12.2f}{r[2]/1e3:12.2f}{100*error(r, ref):23.3f}%")


if __name__ == "__main__":
    sys.exit(main())
