"""MoorDyn side of the side-by-side benchmark (bench/compare.py): the report's
test line, its fairlead held at (28.8873, 50.3312) m and driven in heave
(1.5 m, 7 s) for 300 s, with no output file (the OUTPUTS section is empty)
and only the stepping loop timed. `run(scheme, dt, coupling)` returns the
loop's wall time and the steady (t > 150 s) max and min fairlead tension,
read every 50 ms of simulated time.

Runs inside a venv with moordyn==2.7.2 (scripts/moordyn-venv.sh)."""

import math
import os
import tempfile
import time

import moordyn

DEPTH = 50.0
FAIRLEAD = (28.8873, 0.0, 50.3312 - DEPTH)  # MoorDyn's z is height above the surface
AMPLITUDE, PERIOD, DURATION = 1.5, 7.0, 300.0
SAMPLE = 0.05  # s between tension readings, as Moorlab's outputs
EA = math.pi * 0.1**2 / 4 * 1.0e10


def input_file(scheme, dt):
    return f"""--------------------- MoorDyn Input File ------------------------------------
Moorlab benchmark: the report's test line under forced heave
----------------------- LINE TYPES ------------------------------------------
TypeName   Diam    Mass/m     EA        BA/-zeta   EI    Cd    Ca    CdAx   CaAx
(name)     (m)     (kg/m)     (N)       (N-s/-)    (-)   (-)   (-)   (-)    (-)
report     0.1     150.0      {EA:.6e}  -0.8       0.0   1.2   1.0   0.008  0.0
---------------------- POINTS --------------------------------
ID  Attachment  X        Y     Z        Mass  Volume  CdA   Ca
(#)   (-)       (m)      (m)   (m)      (kg)  (m^3)   (m^2) (-)
1    Fixed      0.0      0.0   {-DEPTH}   0     0       0     0
2    Coupled    {FAIRLEAD[0]}  0.0   {FAIRLEAD[2]:.4f}   0     0       0     0
---------------------- LINES --------------------------------------
ID   LineType  AttachA  AttachB  UnstrLen  NumSegs  Outputs
(#)   (name)    (#)      (#)       (m)       (-)     (-)
1     report     1        2        60.0      11       -
---------------------- OPTIONS -----------------------------------------
{dt}     dtM       - time step (s)
{scheme}      tScheme   - time integrator
1025     rho       - water density (kg/m^3)
9.81     g         - gravity (m/s^2)
{DEPTH}  WtrDpth   - water depth (m)
3.0e6    kbot      - seabed stiffness (Pa/m)
3.0e5    cbot      - seabed damping (Pa-s/m)
60       TmaxIC    - initial-condition relaxation time (s)
----------------------- OUTPUTS -----------------------------------------
END
------------------------- need this line -------------------------------------
"""


def drive(system, line, step, read, coupling):
    """The coupling loop, timed: the fairlead moved by the forced heave
    every `coupling` seconds through `step` (MoorDyn's Step), its tension
    read through `read` every SAMPLE seconds of the second half. Returns
    (wall seconds, tensions); a RuntimeError from `step` is raised again
    with the wall time so far as its last argument."""
    omega = 2 * math.pi / PERIOD
    steps = int(round(DURATION / coupling))
    every = max(1, int(round(SAMPLE / coupling)))
    x, z0 = FAIRLEAD[0], FAIRLEAD[2]
    t = 0.0
    tensions = []
    start = time.perf_counter()
    try:
        for i in range(steps):
            t_next = (i + 1) * coupling
            z = z0 + AMPLITUDE * math.sin(omega * t_next)
            vz = AMPLITUDE * omega * math.cos(omega * t_next)
            step(system, [x, 0.0, z], [0.0, 0.0, vz], t, coupling)
            t = t_next
            if t > DURATION / 2 and (i + 1) % every == 0:
                tensions.append(read(line))
    except RuntimeError as e:
        raise RuntimeError(*e.args, time.perf_counter() - start) from e
    return time.perf_counter() - start, tensions


def harness(coupling):
    """The wall time of `drive`'s loop alone, MoorDyn's calls replaced by
    Python functions that do nothing: the share of MoorDyn's timed loop
    that is Python, not MoorDyn."""
    def nothing(*_):
        return 0.0
    return drive(None, None, nothing, nothing, coupling)[0]


def run(scheme, dt, coupling):
    """One run; (wall seconds of the stepping loop, max, min steady tension)."""
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "line.txt")
        with open(path, "w") as f:
            f.write(input_file(scheme, dt))
        quiet = os.dup(1)
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)  # MoorDyn prints its progress on standard output
        try:
            system = moordyn.Create(path)
            moordyn.Init(system, list(FAIRLEAD), [0.0, 0.0, 0.0])
            line = moordyn.GetLine(system, 1)
            try:
                wall, tensions = drive(system, line, moordyn.Step, moordyn.GetLineFairTen, coupling)
            except RuntimeError as e:  # unstable at this step: NaN in the nodes
                wall, tensions = e.args[-1], [math.nan]
            moordyn.Close(system)
        finally:
            os.dup2(quiet, 1)
            os.close(devnull)
            os.close(quiet)
    finite = all(math.isfinite(v) for v in tensions) and tensions
    if not finite:
        return wall, math.nan, math.nan
    return wall, max(tensions), min(tensions)
