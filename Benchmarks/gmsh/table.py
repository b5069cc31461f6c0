"""Print the Markdown table of a run.sh output directory.

    python3 Benchmarks/gmsh/table.py OUTDIR CASE... -- MESHER...

For every CASE and MESHER it reads OUTDIR/CASE.MESHER.json (measure.py's output) and
OUTDIR/CASE.MESHER.time ("seconds peak-KB" from /usr/bin/time), prints one row each, then the
validity of every mesh and the warnings and errors Gmsh printed.
"""

import json
import os
import re
import sys

LABELS = {
    "gmsh-segments": "Gmsh, 1 line/segment",
    "gmsh-chains": "Gmsh, 1 curve/chain",
    "aqmesh": "aqmesh",
}


def row(out, case, mesher):
    base = os.path.join(out, "%s.%s" % (case, mesher))
    label = LABELS.get(mesher, mesher)
    seconds = peak = "-"
    if os.path.exists(base + ".time"):
        with open(base + ".time") as fh:
            last = fh.read().split("\n")
            fields = [l for l in last if re.match(r"^[0-9.]+ [0-9]+$", l.strip())]
            if fields:
                s, kb = fields[-1].split()
                seconds = "%.2f" % float(s)
                peak = "%.0f" % (int(kb) / 1024.0)
    if not os.path.exists(base + ".json"):
        return "| %s | %s | failed | | | | | | | | %s | %s |" % (case, label, seconds, peak), None
    with open(base + ".json") as fh:
        q = json.load(fh)
    cells = [
        case,
        label,
        "%d" % q["Quads"],
        "%d" % q["Triangles"],
        "%.3f" % q["EdgesInBand"],
        "%.1f° / %.1f°" % (q["AlignmentMedian"], q["AlignmentP90"]),
        "%.1f%% (%.1f%%)" % (100.0 * q.get("EdgesOff10Degrees", float("nan")),
                             100.0 * q.get("BoundaryEdgesOff10Degrees", float("nan"))),
        "%.2f / %.3f / %.3f" % (q["MetricJacobianMin"], q["MetricJacobianMean"], q["MetricJacobianAbove05"]),
        "%.3f" % q["ElementsOverMetricArea"],
        "%.1f%%" % (100.0 * q["IrregularVertices"]),
        seconds,
        peak,
    ]
    return "| " + " | ".join(cells) + " |", q


def main(argv):
    if "--" not in argv or len(argv) < 4:
        raise SystemExit(__doc__)
    out = argv[0]
    sep = argv.index("--")
    cases, meshers = argv[1:sep], argv[sep + 1:]
    print("| case | mesher | quads | triangles | in band | alignment median / p90 "
          "| edges > 10° off (on the boundary) "
          "| metric SJ min / mean / >0.5 | elements / metric area | irregular | seconds | peak MB |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    notes = []
    for case in cases:
        for mesher in meshers:
            line, q = row(out, case, mesher)
            print(line)
            if q is not None:
                v = q["MeshValidity"]
                bad = [int(n) for n in re.findall(r"(\d+) (?:not strictly convex|non-manifold edges|misoriented edges)", v)]
                if any(bad):
                    notes.append("- %s, %s: INVALID: %s" % (case, LABELS.get(mesher, mesher), v))
    print()
    if notes:
        print("\n".join(notes))
    else:
        print("Every mesh is valid (QuadMeshQuality's MeshValidity: no cell that is not strictly convex, "
              "no non-manifold or misoriented edge).")
    spread = []
    for case in cases:
        for mesher in meshers:
            runs = []
            for k in range(0, 100):
                path = os.path.join(out, "%s.%s.json" % (case, mesher)) if k == 0 else \
                    os.path.join(out, "spread", "%s.%s.rep%d.json" % (case, mesher, k))
                if os.path.exists(path):
                    with open(path) as fh:
                        runs.append(json.load(fh))
                elif k > 0:
                    break
            if len(runs) < 2:
                continue

            def rng(key, fmt, scale=1.0):
                vals = [r[key] * scale for r in runs]
                lo, hi = fmt % min(vals), fmt % max(vals)
                return lo if lo == hi else lo + "-" + hi

            spread.append("- %s, %s (%d runs): quads %s, triangles %s, in band %s, alignment median %s°, "
                          "metric SJ min %s, mean %s, elements / metric area %s, irregular %s%%"
                          % (case, LABELS.get(mesher, mesher), len(runs), rng("Quads", "%d"), rng("Triangles", "%d"),
                             rng("EdgesInBand", "%.3f"), rng("AlignmentMedian", "%.1f"),
                             rng("MetricJacobianMin", "%.2f"), rng("MetricJacobianMean", "%.3f"),
                             rng("ElementsOverMetricArea", "%.3f"), rng("IrregularVertices", "%.1f", 100.0)))
    if spread:
        print("\nGmsh run-to-run spread: the table's run and repeats of the same .geo that differ only in "
              "the output file name (Gmsh 4.8.4's result depends on such incidental things):\n")
        print("\n".join(spread))
    warnings = []
    for case in cases:
        for mesher in meshers:
            log = os.path.join(out, "%s.%s.log" % (case, mesher))
            if mesher.startswith("gmsh") and os.path.exists(log):
                with open(log) as fh:
                    for l in fh:
                        if l.startswith("Warning") or l.startswith("Error"):
                            warnings.append("- %s, %s: %s" % (case, LABELS.get(mesher, mesher), l.strip()))
    if warnings:
        print("\nGmsh warnings and errors:\n")
        print("\n".join(warnings))
    else:
        print("\nGmsh printed no warning and no error.")


if __name__ == "__main__":
    main(sys.argv[1:])
