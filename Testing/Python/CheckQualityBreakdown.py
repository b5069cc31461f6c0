"""Examples/quality_breakdown.py against the mesher's own measure: one aqmesh run on rect30
(a rectangle whose walls are all 30 degrees off the metric's constant axes) writes a mesh and its
--stats; the script, an independent implementation in Python, must find
  - the same share of edges more than 10 degrees off (EdgesOff10Degrees) and of boundary edges
    so (BoundaryEdgesOff10Degrees), to the JSON's six digits;
  - every boundary edge more than 10 degrees off (each lies on a wall, 30 degrees off);
  - classes that add up to the off edges, none of them negative;
  - the valence identity (sum over the interior of (4 - edges) = 4 chi + the boundary's
    sum of (quads - 2)), chi = 1 for the rectangle, the irregular share aqmesh gives, and at least
    as many valence-3 vertices as the sum when it is positive.
and on the thin band (shock_band, isotropic beyond 10 from its curve), the same edges with axes
(1 - IsotropicEdges) and the same off shares.
Usage: python3 CheckQualityBreakdown.py AQMESH DATA_DIR OUT_DIR
"""
import json
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "Examples"))
from quality_breakdown import breakdown, read, valence  # noqa: E402

from aqmchecks import check, summary  # noqa: E402


def mesh_case(aqmesh, data, out, case, options):
    """aqmesh on Data/CASE.vtp with --stats: (the mesh read back, its metric, the Mesh summary),
    or None after a failed check."""
    path = os.path.join(out, "breakdown_%s.vtu" % case)
    p = subprocess.run([aqmesh, os.path.join(data, case + ".vtp"), path] + options + ["--stats"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if not check(p.returncode == 0, "aqmesh on %s exits 0 (%d: %s)" % (case, p.returncode, p.stderr.strip())):
        return None
    return read(path) + (json.loads(p.stdout)["Mesh"],)


def main(argv):
    if len(argv) != 3:
        raise SystemExit(__doc__)
    aqmesh, data, out = argv
    os.makedirs(out, exist_ok=True)
    run = mesh_case(aqmesh, data, out, "rect30", ["--tensors", "Metric"])
    if run is None:
        return summary("CheckQualityBreakdown")
    mesh, metric, q = run
    edges, boundary_edges, measured, off, off_irregular = breakdown(mesh, metric)
    total = sum(off.values())
    check(edges == q["Edges"] and measured == edges, "edges %d, with axes %d (aqmesh: %d, all with axes)"
          % (edges, measured, q["Edges"]))
    check(abs(total / measured - q["EdgesOff10Degrees"]) < 1e-5,
          "off share %.6f (aqmesh %.6f)" % (total / measured, q["EdgesOff10Degrees"]))
    check(abs(off[0] / measured - q["BoundaryEdgesOff10Degrees"]) < 1e-5,
          "boundary off share %.6f (aqmesh %.6f)" % (off[0] / measured, q["BoundaryEdgesOff10Degrees"]))
    check(off[0] == boundary_edges > 0, "every one of the %d boundary edges off (%d)" % (boundary_edges, off[0]))
    check(all(v >= 0 for v in off.values()) and set(off) <= set(range(5)) and
          all(off_irregular[k] <= off[k] for k in off), "classes consistent: %s" % dict(off))
    interior, irregular, three, total, four_chi, excess = valence(mesh)
    check(total == four_chi + excess and four_chi == 4, "valence sum %d = 4 chi %d + boundary %d"
          % (total, four_chi, excess))
    check(abs(irregular / interior - q["IrregularVertices"]) < 1e-5 and three >= total,
          "irregular %d of %d (aqmesh %.6f), valence 3: %d >= %d" % (irregular, interior, q["IrregularVertices"],
                                                                      three, total))
    # The thin band, isotropic beyond 10 from its curve: the isotropic edges left out the same way.
    run = mesh_case(aqmesh, data, out, "shock_band",
                    ["--direction", "X2", "--size", "BaseSize", "--aspect", "AspectRatio"])
    if run is not None:
        mesh, metric, q = run
        edges, boundary_edges, measured, off, off_irregular = breakdown(mesh, metric)
        check(edges == q["Edges"] and 0 < measured < edges and
              abs(1.0 - measured / edges - q["IsotropicEdges"]) < 1e-5,
              "shock_band: %d of %d edges with axes (aqmesh: isotropic share %.6f)"
              % (measured, edges, q["IsotropicEdges"]))
        check(abs(sum(off.values()) / measured - q["EdgesOff10Degrees"]) < 1e-5 and
              abs(off[0] / measured - q["BoundaryEdgesOff10Degrees"]) < 1e-5,
              "shock_band: off shares %.6f / %.6f (aqmesh %.6f / %.6f)"
              % (sum(off.values()) / measured, off[0] / measured, q["EdgesOff10Degrees"],
                 q["BoundaryEdgesOff10Degrees"]))
    return summary("CheckQualityBreakdown")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
