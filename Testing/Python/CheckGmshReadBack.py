"""Gmsh reads our .msh back: one aqmesh run writes the mesh as OUT.msh and OUT.vtu, then Debian's
gmsh reads the .msh twice (`gmsh -check OUT.msh`, and `gmsh OUT.msh -0 -format msh41 -o back.msh`,
which rewrites it from Gmsh's own data structures). Checks:
  - aqmesh succeeds; its .vtu holds the cells --cells asked (VTK_QUAD, or 8- / 9-node quads);
  - the boundary curves are what the mesher says: each curve's edges chain from one end to the
    other, and the curves meet at the input's corners (its boundary's vertices that turn by more
    than 30 degrees: run it without --feature-angle), one at each, or run round a loop with no
    corner or one;
  - our .msh row by row: element c + 1 is the .vtu's cell c with its nodes in VTK's order (node
    tag = point index + 1), and each 3-node boundary line's middle is its cell's edge's middle;
  - gmsh exits 0 and prints no "Error" (its warnings are reported), both times; the node and
    element counts it reports are the .vtu's points, and its cells plus boundary edges;
  - in back.msh (Gmsh keeps the elements of physical groups only): as many quads (type 3, or 16 /
    10 for second-order quads) in the 2D physical group "domain" as the .vtu has cells, nothing
    else in 2D; as many line elements (type 1, or 3-node type 8) in the loops' groups as the .vtu
    has boundary edges, and, per loop, the group "boundary_k" has the edge count of the k-th
    boundary loop of the .vtu by decreasing |area|; per boundary curve c of the .vtu's
    "BoundaryCurve" array, the group "curve_c" has the edge count of that curve (the edges leaving
    the points where the array is c), and no line is in two curves;
  - with regions (the .vtu's "Region" cell array, aqmesh --regions): the 2D groups are
    "region_L", each with the .vtu's cells of label L and no "domain"; the 1D groups
    "interface_A_B" hold as many lines as the .vtu has edges between cells of labels A and B, and
    gmsh's element count includes them;
  - with periodic boundaries (the .vtu's "PeriodicSource" point array, aqmesh --periodic): our
    .msh has a $Periodic section whose node pairs are apart by their link's translation and name
    every image point of the .vtu, and back.msh has the same section.
Usage: python3 CheckGmshReadBack.py GMSH AQMESH INPUT.vtp OUT_DIR [aqmesh options...]
Needs vtkmodules (ParaView's, or python3-vtk9) to read the .vtu. Exit status 1 on a failed check.
"""
import math
import os
import re
import subprocess
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader

from aqmchecks import check, summary


def run(command):
    print("$ " + " ".join(command))
    sys.stdout.flush()
    p = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return p.returncode, p.stdout


def vtu_cells(path):
    """The cells' point ids, and for second-order quads the middle node of each directed edge."""
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    cells, middle_of = [], {}
    for c in range(grid.GetNumberOfCells()):
        ids = grid.GetCell(c).GetPointIds()
        cells.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
        if len(cells[-1]) >= 8:
            for k in range(4):
                middle_of[(cells[-1][k], cells[-1][(k + 1) % 4])] = cells[-1][4 + k]
    return cells, middle_of


def input_corners(path):
    """The points of the input's boundary (the edges of one polygon, or the lines) that turn by
    more than 30 degrees, and the input's extent."""
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    count = {}
    for c in range(data.GetNumberOfCells()):
        ids = data.GetCell(c).GetPointIds()
        n = ids.GetNumberOfIds()
        ring = data.GetCellType(c) not in (3, 4)  # polygons close, lines and polylines do not
        for k in range(n if ring else n - 1):
            a, b = ids.GetId(k), ids.GetId((k + 1) % n)
            key = (min(a, b), max(a, b))
            count[key] = count.get(key, 0) + 1
    neighbours = {}
    for (a, b), uses in count.items():
        if uses == 1:
            neighbours.setdefault(a, []).append(b)
            neighbours.setdefault(b, []).append(a)
    corners = []
    for p, (a, b) in neighbours.items():
        x, y, z = (data.GetPoint(q) for q in (a, p, b))
        u, v = (y[0] - x[0], y[1] - x[1]), (z[0] - y[0], z[1] - y[1])
        if (u[0] * v[0] + u[1] * v[1]) < math.cos(math.radians(30.0)) * math.hypot(*u) * math.hypot(*v):
            corners.append(y)
    bounds = data.GetBounds()
    return corners, math.hypot(bounds[1] - bounds[0], bounds[3] - bounds[2])


def vtu_regions(path):
    """({label: cells}, {(A, B): edges between cells of labels A < B}) of the .vtu's "Region"
    cell array (both empty without it)."""
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    region = grid.GetCellData().GetArray("Region")
    if region is None:
        return {}, {}
    cells, at = {}, {}
    for c in range(grid.GetNumberOfCells()):
        label = int(region.GetValue(c))
        cells[label] = cells.get(label, 0) + 1
        ids = grid.GetCell(c).GetPointIds()
        n = min(ids.GetNumberOfIds(), 4)
        for k in range(n):
            a, b = ids.GetId(k), ids.GetId((k + 1) % n)
            at.setdefault((min(a, b), max(a, b)), []).append(label)
    interfaces = {}
    for labels in at.values():
        if len(labels) == 2 and labels[0] != labels[1]:
            key = (min(labels), max(labels))
            interfaces[key] = interfaces.get(key, 0) + 1
    return cells, interfaces


def vtu_figures(path, corners, extent):
    """(points, cells, cell types, [edges of each boundary loop, by decreasing |area|],
    {curve: edges}, [problems with the curves])."""
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    types = set(grid.GetCellType(c) for c in range(grid.GetNumberOfCells()))
    uses = {}
    for c in range(grid.GetNumberOfCells()):
        ids = grid.GetCell(c).GetPointIds()
        n = min(ids.GetNumberOfIds(), 4)  # the corners (of second-order quads too)
        for k in range(n):
            a, b = ids.GetId(k), ids.GetId((k + 1) % n)
            uses.setdefault((min(a, b), max(a, b)), []).append((a, b))
    following = {}
    for directed in uses.values():
        if len(directed) == 1:
            a, b = directed[0]
            following[a] = b
    loops = []
    seen = set()
    for start in sorted(following):
        if start in seen:
            continue
        loop, p = [], start
        while p not in seen:
            seen.add(p)
            loop.append(p)
            p = following[p]
        area = 0.0
        for i, a in enumerate(loop):
            xa, ya, _ = grid.GetPoint(a)
            xb, yb, _ = grid.GetPoint(loop[(i + 1) % len(loop)])
            area += 0.5 * (xa * yb - xb * ya)
        loops.append((abs(area), loop))
    loops.sort(key=lambda x: -x[0])
    curve_array = grid.GetPointData().GetArray("BoundaryCurve")
    curves, problems = {}, []
    if curve_array is None:
        problems.append("the .vtu has no BoundaryCurve array")
    else:
        curve = [int(curve_array.GetValue(p)) for p in range(grid.GetNumberOfPoints())]
        runs = {}
        for _, loop in loops:
            n = len(loop)
            # Where the curve changes, and whether the boundary turns there (a corner).
            changes = [i for i in range(n) if curve[loop[i]] != curve[loop[i - 1]]]
            at_corner = [i for i in range(n)
                         if any(math.hypot(grid.GetPoint(loop[i])[0] - c[0],
                                           grid.GetPoint(loop[i])[1] - c[1]) <= 1e-9 * extent
                                for c in corners)]
            # (a loop with one corner is one curve)
            if at_corner != changes and not (len(at_corner) == 1 and not changes):
                problems.append("a loop with corners at its points %s has curves starting at %s"
                                % ([loop[i] for i in at_corner], [loop[i] for i in changes]))
            for i in range(n):
                c = curve[loop[i]]
                curves[c] = curves.get(c, 0) + 1
                if c <= 0:
                    problems.append("boundary point %d has curve %d" % (loop[i], c))
            for i in (changes or [0]):
                runs[curve[loop[i]]] = runs.get(curve[loop[i]], 0) + 1
        problems += ["curve %d is %d pieces" % (c, r) for c, r in sorted(runs.items()) if r != 1]
        if sorted(curves) != list(range(1, len(curves) + 1)):
            problems.append("the curves are not numbered 1 to %d: %s" % (len(curves), sorted(curves)))
    return (grid.GetNumberOfPoints(), grid.GetNumberOfCells(), types,
            [len(loop) for _, loop in loops], curves, problems)


def read_msh41(path):
    """Physical names, entity -> physical tags, node count and the element blocks of an ASCII
    MSH 4.1 file."""
    with open(path) as f:
        lines = [line.strip() for line in f]
    sections = {}
    i = 0
    while i < len(lines):
        if lines[i].startswith("$") and not lines[i].startswith("$End"):
            name = lines[i][1:]
            j = lines.index("$End" + name, i)
            sections[name] = lines[i + 1:j]
            i = j
        i += 1
    names = {}
    for row in sections.get("PhysicalNames", [])[1:]:
        dim, tag, name = row.split(None, 2)
        names[(int(dim), int(tag))] = name.strip('"')
    physicals = {}  # (dim, entity tag) -> physical tags
    entities = sections.get("Entities", [])
    if entities:
        counts = [int(v) for v in entities[0].split()]
        row = 1
        for dim, count in enumerate(counts):
            for _ in range(count):
                values = entities[row].split()
                row += 1
                first = 4 if dim == 0 else 7  # after tag and point / bounding box
                n = int(values[first])
                physicals[(dim, int(values[0]))] = [int(v) for v in values[first + 1:first + 1 + n]]
    nodes = int(sections["Nodes"][0].split()[1])
    blocks = []  # (dim, entity, type, count)
    elements = sections["Elements"]
    row = 1
    while row < len(elements):
        dim, entity, etype, count = (int(v) for v in elements[row].split())
        blocks.append((dim, entity, etype, count,
                       [[int(v) for v in r.split()] for r in elements[row + 1:row + 1 + count]]))
        row += 1 + count
    return names, physicals, nodes, blocks


def periodic_links(path):
    """The $Periodic section of an MSH 4.1 file: {(dim, tag, master): (its 16 affine numbers by
    rows, [(node, master node)], sorted)} (empty without the section)."""
    with open(path) as f:
        text = f.read()
    if "$Periodic\n" not in text:
        return {}
    values = text.split("$Periodic\n", 1)[1].split("$EndPeriodic", 1)[0].split()
    links, at = {}, 1
    for _ in range(int(values[0])):
        dim, tag, master, n = (int(v) for v in values[at:at + 4])
        affine = [float(v) for v in values[at + 4:at + 4 + n]]
        at += 4 + n
        count = int(values[at])
        pairs = [(int(values[at + 1 + 2 * k]), int(values[at + 2 + 2 * k])) for k in range(count)]
        at += 1 + 2 * count
        links[(dim, tag, master)] = (affine, sorted(pairs))
    return links


def vtu_periodic(path):
    """The .vtu's points and its PeriodicSource array (None without it)."""
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    source = grid.GetPointData().GetArray("PeriodicSource")
    points = [grid.GetPoint(i) for i in range(grid.GetNumberOfPoints())]
    return points, None if source is None else [int(source.GetValue(i)) for i in range(len(points))]


def main(argv):
    if len(argv) < 5:
        print(__doc__)
        return 2
    gmsh, aqmesh, data, out_dir = argv[1:5]
    options = argv[5:]
    os.makedirs(out_dir, exist_ok=True)
    msh = os.path.join(out_dir, "gmsh_readback.msh")
    vtu = os.path.join(out_dir, "gmsh_readback.vtu")
    back = os.path.join(out_dir, "gmsh_readback_back.msh")
    for f in (msh, vtu, back):
        if os.path.exists(f):
            os.remove(f)

    rc, text = run([aqmesh, data, msh, vtu] + options)
    if not check(rc == 0 and os.path.isfile(msh) and os.path.isfile(vtu),
                 "aqmesh wrote the .msh and the .vtu (exit %d) %s" % (rc, text.strip())):
        return 1
    corners, extent = input_corners(data)
    points, cells, types, loop_edges, curve_edges, problems = vtu_figures(vtu, corners, extent)
    region_cells, interface_edges = vtu_regions(vtu)
    all_lines = sum(loop_edges) + sum(interface_edges.values())
    if region_cells:
        print(".vtu: regions %s (cells), interfaces %s (edges)"
              % (sorted(region_cells.items()), sorted(interface_edges.items())))
    print(".vtu: %d points, %d cells (types %s), %d boundary loops with %s edges, %d curves with "
          "%s edges" % (points, cells, sorted(types), len(loop_edges), loop_edges,
                        len(curve_edges), [curve_edges[c] for c in sorted(curve_edges)]))
    # Linear quads, or second-order ones as --cells asks: Gmsh's quad and line types.
    asked = options[options.index("--cells") + 1] if "--cells" in options else "quad"
    vtk_type = {"quad": 9, "quad8": 23, "quad9": 28}[asked]
    check(types == {vtk_type}, "the .vtu holds the cells asked (%s, VTK type %d): %s"
          % (asked, vtk_type, sorted(types)))
    quad_type, line_type = {9: (3, 1), 23: (16, 8), 28: (10, 8)}[vtk_type]
    # Our .msh row by row: element c + 1 is cell c with its nodes in VTK's order (tag = index +
    # 1), and each boundary line's middle (3-node lines) the middle node of its cell's edge.
    grid_cells, middle_of = vtu_cells(vtu)
    _, _, _, own_blocks = read_msh41(msh)
    rows_right = rows = lines_right = lines_seen = 0
    for dim, _, etype, _, elems in own_blocks:
        for e in elems:
            if dim == 2 and etype == quad_type:
                rows += 1
                rows_right += e[1:] == [p + 1 for p in grid_cells[e[0] - 1]]
            elif dim == 1 and etype == line_type:
                lines_seen += 1
                lines_right += line_type == 1 or middle_of.get((e[1] - 1, e[2] - 1)) == e[3] - 1
    check(rows == cells and rows_right == cells,
          "the .msh's %d quads are the .vtu's cells, nodes in order (%d)" % (rows, rows_right))
    check(lines_seen == all_lines and lines_right == lines_seen,
          "the .msh's %d boundary and interface lines run along the cells' edges, the middle node "
          "last (%d)" % (lines_seen, lines_right))
    check(not problems, "the boundary curves chain from corner to corner%s"
          % ("" if not problems else ": " + "; ".join(problems)))

    for command in ([gmsh, "-check", msh], [gmsh, msh, "-0", "-format", "msh41", "-o", back]):
        rc, text = run(command)
        print("gmsh printed:\n" + "\n".join("  | " + line for line in text.splitlines()))
        errors = [line for line in text.splitlines() if re.search(r"\berror\b", line, re.I)]
        warnings = [line for line in text.splitlines() if line.startswith("Warning")]
        check(rc == 0, "gmsh exit status 0 (got %d)" % rc)
        check(not errors, "gmsh reports no error%s" % ("" if not errors else ": " + "; ".join(errors)))
        print("gmsh warnings: %s" % ("none" if not warnings else "; ".join(warnings)))
        reported = re.search(r"Info\s*:\s*(\d+) nodes", text)
        check(reported is not None and int(reported.group(1)) == points,
              "gmsh reads %s nodes, the .vtu has %d"
              % (reported.group(1) if reported else "no", points))
        reported = re.search(r"Info\s*:\s*(\d+) elements", text)
        expected = cells + all_lines
        check(reported is not None and int(reported.group(1)) == expected,
              "gmsh reads %s elements, the .vtu has %d cells + %d boundary and interface edges = %d"
              % (reported.group(1) if reported else "no", cells, all_lines, expected))

    if not check(os.path.isfile(back), "gmsh rewrote the mesh as %s" % back):
        return 1
    names, physicals, nodes, blocks = read_msh41(back)
    print("back.msh: physical groups %s, %d nodes, element blocks (dim, entity, type, count) %s"
          % (sorted(names.items()), nodes, [b[:4] for b in blocks]))
    check(nodes == points, "back.msh has %d nodes, the .vtu %d" % (nodes, points))
    by_group = {}
    for dim, entity, etype, count, _ in blocks:
        for tag in physicals.get((dim, entity), []):
            key = (dim, names.get((dim, tag), "?"), etype)
            by_group[key] = by_group.get(key, 0) + count
    surfaces = {"region_%d" % label: n for label, n in region_cells.items()} or {"domain": cells}
    for name, want in sorted(surfaces.items()):
        quads = by_group.get((2, name, quad_type), 0)
        check(quads == want, "%d quads (type %d) in '%s', the .vtu has %d such cells"
              % (quads, quad_type, name, want))
    other2d = sum(c for (d, n, t), c in by_group.items()
                  if d == 2 and (n not in surfaces or t != quad_type))
    check(other2d == 0, "no other 2D elements (%d)" % other2d)
    for (a, b), edges in sorted(interface_edges.items()):
        got = by_group.get((1, "interface_%d_%d" % (a, b), line_type), 0)
        check(got == edges, "interface_%d_%d: %d line elements, the .vtu has %d edges between "
              "regions %d and %d" % (a, b, got, edges, a, b))
    lines = sum(c for (d, n, t), c in by_group.items()
                if d == 1 and t == line_type and n.startswith("boundary_"))
    check(lines == sum(loop_edges), "%d line elements in the loops' groups, the .vtu has %d "
          "boundary edges" % (lines, sum(loop_edges)))
    for k, edges in enumerate(loop_edges, start=1):
        got = by_group.get((1, "boundary_%d" % k, line_type), 0)
        check(got == edges, "boundary_%d: %d line elements, loop %d of the .vtu has %d edges"
              % (k, got, k, edges))
    in_curves = sum(c for (d, n, t), c in by_group.items()
                    if d == 1 and t == line_type and n.startswith("curve_"))
    check(in_curves == sum(loop_edges), "%d line elements in the curves' groups, the .vtu has %d "
          "boundary edges" % (in_curves, sum(loop_edges)))
    for c, edges in sorted(curve_edges.items()):
        got = by_group.get((1, "curve_%d" % c, line_type), 0)
        check(got == edges, "curve_%d: %d line elements, curve %d of the .vtu has %d edges"
              % (c, got, c, edges))
    one_d = sorted(n for (d, _), n in names.items() if d == 1)
    wanted = sorted(["boundary_%d" % k for k in range(1, len(loop_edges) + 1)] +
                    ["curve_%d" % c for c in curve_edges] +
                    ["interface_%d_%d" % ab for ab in interface_edges])
    check(one_d == wanted, "one 1D physical group per loop, per curve and per interface: %s"
          % one_d)

    # Periodic boundaries (the .vtu's PeriodicSource): our $Periodic section pairs nodes that
    # their link's affine map takes one onto the other and names every image point, and gmsh
    # keeps it as it is.
    coords, source = vtu_periodic(vtu)
    ours, theirs = periodic_links(msh), periodic_links(back)
    if source is not None or ours:
        print("periodic: %d image points, %d links, back.msh %d links"
              % (sum(s >= 0 for s in (source or [])), len(ours), len(theirs)))
        check(source is not None and ours, "a PeriodicSource array and a $Periodic section")
        named, apart = set(), 0
        for (dim, tag, master), (m, pairs) in ours.items():
            for image, master_node in pairs:
                a, b = coords[image - 1], coords[master_node - 1]
                moved = [sum(m[4 * r + k] * b[k] for k in range(3)) + m[4 * r + 3]
                         for r in range(3)]
                apart += any(abs(a[k] - moved[k]) > 1e-9 for k in range(3))
                named.add(image - 1)
        check(apart == 0, "every pair of the $Periodic section taken one onto the other by its "
              "link's affine map (%d not)" % apart)
        images = {p for p, s in enumerate(source or []) if s >= 0}
        check(images <= named, "every image point of the .vtu in a link (%d missing)"
              % len(images - named))
        same = theirs.keys() == ours.keys() and all(
            theirs[k][1] == ours[k][1] and
            all(abs(a - b) <= 1e-9 * (1.0 + abs(b)) for a, b in zip(theirs[k][0], ours[k][0]))
            for k in ours)
        check(same, "gmsh's rewrite keeps the $Periodic section (its links, their translations "
              "to gmsh's digits, and node pairs)")

    return summary("CheckGmshReadBack")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
