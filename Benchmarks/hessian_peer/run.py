"""aqmesh's Hessian adaptation against FreeFem++'s (BAMG) on the front, at the same vertex counts.

    /usr/bin/python3 run.py AQMESH OUTDIR [N ...]     (N: elements asked of aqmesh; default
                                                       500 1000 2000 4000 8000)

For each N and for 1 and 3 turns of adaptation: aqmesh meshes Data/front_solution.vtp with
--hessian u --elements N, once with the L2-optimal metric (the default) and once with the
L-infinity one (--error-norm inf; a next turn samples u at its output and meshes that); FreeFem++ runs
front.edp, from front_solution.vtp's own triangles, with the tolerance that gives as many
vertices as each of the two (within 2%, found by a secant search on log err against log
vertices): L2 errors are compared with the first, largest errors with the second. The meshes are measured by front.py. Each
command is timed with /usr/bin/time: wall seconds summed over the turns (for FreeFem++, the run
that matched), peak resident memory the largest of them. Prints one Markdown table; every mesh
and log stays in OUTDIR (rows.json: all figures).
"""

import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PY = "/usr/bin/python3"


def timed(cmd, log):
    """Runs cmd under /usr/bin/time; returns (seconds, peak MB); exits on failure."""
    tf = log + ".time"
    with open(log, "w") as f:
        r = subprocess.run(["/usr/bin/time", "-f", "%e %M", "-o", tf] + cmd, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        raise SystemExit("FAILED (see %s): %s" % (log, " ".join(cmd)))
    with open(tf) as f:
        s, kb = f.read().split()[-2:]
    return float(s), float(kb) / 1024.0


def measure(mesh):
    out = subprocess.run([PY, os.path.join(HERE, "front.py"), "measure", mesh], capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit("cannot measure %s: %s" % (mesh, out.stderr))
    return json.loads(out.stdout)


def aqmesh(exe, outdir, n, turns, norm):
    source = os.path.join(TOP, "Data", "front_solution.vtp")
    seconds, peak = 0.0, 0.0
    for k in range(1, turns + 1):
        mesh = os.path.join(outdir, "aqm_%s_%d_%d_%d.vtu" % (norm, n, turns, k))
        s, mb = timed([exe, source, mesh, "--hessian", "u", "--elements", str(n), "--error-norm", norm],
                      mesh + ".log")
        seconds, peak = seconds + s, max(peak, mb)
        if k < turns:
            source = mesh[:-4] + "_u.vtu"
            subprocess.run([PY, os.path.join(HERE, "front.py"), "sample", mesh, source], check=True)
    m = measure(mesh)
    m.update(Seconds=seconds, PeakMB=peak)
    return m


def freefem(outdir, vertices, turns):
    """The tolerance whose mesh has `vertices` within 2%, by a secant search in log-log, from
    front_solution.vtp's own triangles."""
    start = os.path.join(outdir, "start.msh")
    if not os.path.exists(start):
        subprocess.run([PY, os.path.join(HERE, "front.py"), "tomsh",
                        os.path.join(TOP, "Data", "front_solution.vtp"), start], check=True)
    mesh = os.path.join(outdir, "ff_%d_%d.msh" % (vertices, turns))
    tried = []
    err = 0.005 * 1500.0 / vertices
    for attempt in range(14):
        s, mb = timed(["FreeFem++", "-nw", "-v", "0", os.path.join(HERE, "front.edp"), "-err", repr(err),
                       "-turns", str(turns), "-out", mesh, "-mesh", start], mesh + ".log")
        m = measure(mesh)
        m.update(Seconds=s, PeakMB=mb, Err=err)
        tried.append((math.log(err), math.log(m["Vertices"]), m))
        if abs(m["Vertices"] - vertices) <= 0.02 * vertices:
            return m
        if len(tried) == 1:
            slope = -1.0  # vertices ~ 1 / err
        else:
            (e0, v0, _), (e1, v1, _) = tried[-2], tried[-1]
            slope = (v1 - v0) / (e1 - e0) if v1 != v0 and e1 != e0 else -1.0
            slope = min(-0.3, max(-3.0, slope))
        err = math.exp(tried[-1][0] + (math.log(vertices) - tried[-1][1]) / slope)
    best = min(tried, key=lambda t: abs(t[1] - math.log(vertices)))[2]
    best["Unmatched"] = True
    return best


def main(argv):
    if len(argv) < 3:
        raise SystemExit(__doc__)
    exe, outdir = argv[1], argv[2]
    sizes = [int(a) for a in argv[3:]] or [500, 1000, 2000, 4000, 8000]
    os.makedirs(outdir, exist_ok=True)
    rows = []
    for turns in (1, 3):
        for n in sizes:
            a = aqmesh(exe, outdir, n, turns, "2")
            i = aqmesh(exe, outdir, n, turns, "inf")
            f = freefem(outdir, a["Vertices"], turns)
            fi = freefem(outdir, i["Vertices"], turns)
            rows.append((n, turns, a, i, f, fi))
            print("N %d turns %d: aqmesh %d vertices L2 %.3g, FreeFem++ %d vertices L2 %.3g" % (
                n, turns, a["Vertices"], a["L2"], f["Vertices"], f["L2"]), file=sys.stderr)
    with open(os.path.join(outdir, "rows.json"), "w") as f:
        json.dump([{"N": n, "Turns": t, "aqmesh": a, "aqmeshInf": i, "FreeFem": ff, "FreeFemInf": fi}
                   for n, t, a, i, ff, fi in rows], f, indent=1)
    print("| asked | turns | aqmesh L2 metric: vertices / quads | L2 | max | s | MB "
          "| FreeFem++ as many vertices: vertices / triangles | L2 | max | s | MB "
          "| aqmesh L-inf metric: vertices | L2 | max | FreeFem++ as many: vertices | max "
          "| FreeFem++ / aqmesh: L2 (L2 metric) | max (L-inf metric) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    unmatched = lambda m: " (unmatched)" if m.get("Unmatched") else ""
    for n, t, a, i, f, fi in rows:
        print(("| %d | %d | %d / %d | %.3g | %.3g | %.2f | %.0f | %d / %d%s | %.3g | %.3g | %.2f | %.0f "
               "| %d | %.3g | %.3g | %d%s | %.3g | %.2f | %.2f |") % (
            n, t, a["Vertices"], a["Elements"], a["L2"], a["Max"], a["Seconds"], a["PeakMB"],
            f["Vertices"], f["Elements"], unmatched(f), f["L2"], f["Max"], f["Seconds"], f["PeakMB"],
            i["Vertices"], i["L2"], i["Max"], fi["Vertices"], unmatched(fi), fi["Max"],
            f["L2"] / a["L2"], fi["Max"] / i["Max"]))


if __name__ == "__main__":
    main(sys.argv)
