"""MoorDyn side of the side-by-side benchmark: the report's test line, its
fairlead held at (28.8873, 50.3312) m and driven in heave (1.5 m, 7 s), for
300 s, explicit RK2 at 5 ms. Prints one JSON object: the median wall time
of the runs and the steady (t > 150 s) max and min fairlead tension.

Run by bench/compare.sh inside a venv with moordyn==2.7.2."""

import json
import math
import os
import statistics
import sys
import tempfile
import time

import moordyn

DEPTH = 50.0
FAIRLEAD = (28.8873, 0.0, 50.3312 - DEPTH)  # MoorDyn's z is height above the surface
AMPLITUDE, PERIOD, DURATION, DT = 1.5, 7.0, 300.0, 0.005
EA = math.pi * 0.1**2 / 4 * 1.0e10

INPUT = f"""--------------------- MoorDyn Input File ------------------------------------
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
{DT}     dtM       - time step (s)
rk2      tScheme   - time integrator
1025     rho       - water density (kg/m^3)
9.81     g         - gravity (m/s^2)
{DEPTH}  WtrDpth   - water depth (m)
3.0e6    kbot      - seabed stiffness (Pa/m)
3.0e5    cbot      - seabed damping (Pa-s/m)
60       TmaxIC    - initial-condition relaxation time (s)
----------------------- OUTPUTS -----------------------------------------
FairTen1
END
------------------------- need this line -------------------------------------
"""


def run(path):
    system = moordyn.Create(path)
    x = list(FAIRLEAD)
    moordyn.Init(system, x, [0.0, 0.0, 0.0])
    line = moordyn.GetLine(system, 1)
    omega = 2 * math.pi / PERIOD
    steps = int(round(DURATION / DT))
    t = 0.0
    tensions = []
    start = time.perf_counter()
    for i in range(steps):
        t_next = (i + 1) * DT
        z = FAIRLEAD[2] + AMPLITUDE * math.sin(omega * t_next)
        vz = AMPLITUDE * omega * math.cos(omega * t_next)
        moordyn.Step(system, [FAIRLEAD[0], 0.0, z], [0.0, 0.0, vz], t, DT)
        t = t_next
        if t > 150.0 and i % 10 == 0:
            tensions.append(moordyn.GetLineFairTen(line))
    wall = time.perf_counter() - start
    moordyn.Close(system)
    return wall, tensions


def main():
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    # MoorDyn prints its progress on standard output: send it to /dev/null
    # and keep the real standard output for the result.
    out = os.fdopen(os.dup(1), "w")
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "line.txt")
        with open(path, "w") as f:
            f.write(INPUT)
        walls, tensions = [], []
        for _ in range(runs):
            wall, tensions = run(path)
            walls.append(wall)
    out.write(json.dumps({"wall_seconds": statistics.median(walls), "walls": walls, "max_tension": max(tensions), "min_tension": min(tensions)}) + "\n")
    out.flush()


if __name__ == "__main__":
    main()
