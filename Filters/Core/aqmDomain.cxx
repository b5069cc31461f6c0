#include "aqmDomain.h"

#include "aqmError.h"
#include "aqmPredicates.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>

namespace aqm
{
namespace
{
// Orientation sign with zero counted as positive: a consistent symbolic tie-break, so that a ray
// through a shared vertex crosses exactly one of the two segments that meet there.
inline bool LeftOrOn(Vec2 a, Vec2 b, Vec2 c)
{
  return Cross(b - a, c - a) >= 0.0;
}

inline bool ProperCross(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
{
  return LeftOrOn(a, b, c) != LeftOrOn(a, b, d) && LeftOrOn(c, d, a) != LeftOrOn(c, d, b);
}

inline double Orient(Vec2 a, Vec2 b, Vec2 c)
{
  return Cross(b - a, c - a);
}

/// Crosses() treats a start within 1e-12 of a segment as lying on it: in internal units (the
/// domain's bounding box has a unit diagonal) that is far above the rounding of a point
/// interpolated on a segment and far below any cell.
constexpr double StartOnSegment = 1e-12;

// Closed-segment intersection (touching counts), for validating the input.
bool SegmentsTouch(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
{
  const double o1 = Orient(a, b, c), o2 = Orient(a, b, d), o3 = Orient(c, d, a),
               o4 = Orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
  {
    return true;
  }
  auto onSeg = [](Vec2 p, Vec2 q, Vec2 r)
  {
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
      r.y <= std::max(p.y, q.y);
  };
  return (o1 == 0 && onSeg(a, b, c)) || (o2 == 0 && onSeg(a, b, d)) ||
    (o3 == 0 && onSeg(c, d, a)) || (o4 == 0 && onSeg(c, d, b));
}

bool SegmentTouchesBox(Vec2 a, Vec2 b, Vec2 lo, Vec2 hi)
{
  if (std::max(a.x, b.x) < lo.x || std::min(a.x, b.x) > hi.x || std::max(a.y, b.y) < lo.y ||
    std::min(a.y, b.y) > hi.y)
  {
    return false;
  }
  // The box corners must not all lie strictly on one side of the line.
  const Vec2 c[4] = { lo, { hi.x, lo.y }, hi, { lo.x, hi.y } };
  int pos = 0, neg = 0;
  for (const Vec2& p : c)
  {
    const double o = Orient(a, b, p);
    pos += o > 0;
    neg += o < 0;
  }
  return !(pos == 4 || neg == 4);
}

bool InsideLoop(const Loop& l, Vec2 p)
{
  bool in = false;
  for (size_t i = 0, j = l.size() - 1; i < l.size(); j = i++)
  {
    const Vec2 a = l[j], b = l[i];
    if ((a.y >= p.y) != (b.y >= p.y))
    {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (x < p.x)
      {
        in = !in;
      }
    }
  }
  return in;
}
}

double SignedArea(const Loop& l)
{
  double a = 0.0;
  for (size_t i = 0; i < l.size(); ++i)
  {
    a += Cross(l[i], l[(i + 1) % l.size()]);
  }
  return 0.5 * a;
}

Domain::Domain(std::vector<Loop> loops)
{
  if (loops.empty())
  {
    throw InputError("the domain has no boundary loop");
  }
  for (size_t l = 0; l < loops.size(); ++l)
  {
    Loop clean;
    for (const Vec2& p : loops[l])
    {
      if (!std::isfinite(p.x) || !std::isfinite(p.y))
      {
        throw InputError(
          "boundary loop " + std::to_string(l) + " has a NaN or infinite coordinate");
      }
      if (clean.empty() || p.x != clean.back().x || p.y != clean.back().y)
      {
        clean.push_back(p);
      }
    }
    while (
      clean.size() > 1 && clean.front().x == clean.back().x && clean.front().y == clean.back().y)
    {
      clean.pop_back();
    }
    if (clean.size() < 3)
    {
      throw InputError("boundary loop " + std::to_string(l) + " has fewer than 3 distinct points");
    }
    if (SignedArea(clean) == 0.0)
    {
      throw InputError("boundary loop " + std::to_string(l) + " encloses zero area");
    }
    this->Loops.push_back(std::move(clean));
  }
  this->Lo = this->Hi = this->Loops[0][0];
  for (const Loop& l : this->Loops)
  {
    for (size_t i = 0; i < l.size(); ++i)
    {
      this->Lo.x = std::min(this->Lo.x, l[i].x);
      this->Lo.y = std::min(this->Lo.y, l[i].y);
      this->Hi.x = std::max(this->Hi.x, l[i].x);
      this->Hi.y = std::max(this->Hi.y, l[i].y);
      this->Segments.push_back({ static_cast<int>(&l - this->Loops.data()), static_cast<int>(i) });
    }
  }
  this->BuildRaster();
  this->CheckIntersections();

  // Nesting depths and the even-odd area.
  this->Depths.assign(this->Loops.size(), 0);
  for (size_t l = 0; l < this->Loops.size(); ++l)
  {
    for (size_t m = 0; m < this->Loops.size(); ++m)
    {
      if (m != l && InsideLoop(this->Loops[m], this->Loops[l][0]))
      {
        ++this->Depths[l];
      }
    }
    const double a = std::fabs(SignedArea(this->Loops[l]));
    this->Area += (this->Depths[l] % 2 == 0) ? a : -a;
  }
  const double scale = (this->Hi.x - this->Lo.x) * (this->Hi.y - this->Lo.y);
  if (!(this->Area > 1e-12 * scale))
  {
    throw InputError("the domain has zero area");
  }
}

Domain::BoundaryPoint Domain::Nearest(
  Vec2 p, double near, bool wholeBoundary, int* considered) const
{
  BoundaryPoint best;
  int bestSegment = -1;
  auto consider = [&](int s)
  {
    if (considered)
    {
      ++*considered;
    }
    const Vec2 a = this->A(this->Segments[s]), d = this->B(this->Segments[s]) - a;
    const double l2 = Dot(d, d);
    // As DistanceToSegment measures it.
    const double t = l2 > 0.0 ? std::min(1.0, std::max(0.0, Dot(p - a, d) / l2)) : 0.0;
    const double distance = Norm(p - (a + t * d));
    if (distance < best.Distance || (distance == best.Distance && s < bestSegment))
    {
      best = { this->Segments[s].Loop, this->Segments[s].Index, t, distance };
      bestSegment = s;
    }
  };
  if (!(std::isfinite(p.x) && std::isfinite(p.y) && near >= 0.0 && near < 1e300))
  {
    if (!wholeBoundary)
    {
      return best;
    }
    for (size_t s = 0; s < this->Segments.size(); ++s)
    {
      consider(static_cast<int>(s));
    }
    return best;
  }
  // The nearest found, with a margin for the rounding of distances (a tie, with a lower segment
  // index, must still be seen): relative to it, and to the coordinates' size where it is 0.
  const double ulps = 1e-15 *
    (std::fabs(p.x) + std::fabs(p.y) + std::fabs(this->Lo.x) + std::fabs(this->Lo.y) +
      std::fabs(this->Hi.x) + std::fabs(this->Hi.y));
  auto reach = [&] { return best.Distance * (1.0 + 1e-12) + ulps; };
  // A quadtree node is skipped when its segments' box is farther than that.
  auto boxDistance = [&](const BoxTree::Node& n)
  {
    const double dx = std::max({ n.Bounds[0] - p.x, 0.0, p.x - n.Bounds[2] });
    const double dy = std::max({ n.Bounds[1] - p.y, 0.0, p.y - n.Bounds[3] });
    return std::sqrt(dx * dx + dy * dy);
  };
  auto visitTree = [&](int root)
  {
    // Each node taken off adds its four children: 1 + 3 per level at most.
    int stack[1 + 3 * SegmentTreeDepth + 1];
    static_assert(SegmentTreeDepth <= 40, "the stack lives on the call stack");
    int top = 0;
    stack[top++] = root;
    while (top > 0)
    {
      const BoxTree::Node& n = this->SegmentTree.Nodes[stack[--top]];
      if (boxDistance(n) > reach())
      {
        continue;
      }
      if (n.Child < 0)
      {
        for (int k = n.Start; k < n.Start + n.Count; ++k)
        {
          consider(this->SegmentTree.Items[k]);
        }
        continue;
      }
      // The nearest child on top, so that the nearest segment is found early and prunes.
      std::array<std::pair<double, int>, 4> children;
      for (int q = 0; q < 4; ++q)
      {
        children[q] = { boxDistance(this->SegmentTree.Nodes[n.Child + q]), n.Child + q };
      }
      std::sort(children.begin(), children.end(), std::greater<>());
      for (const auto& c : children)
      {
        stack[top++] = c.second;
      }
    }
  };
  auto visitCell = [&](int i, int j)
  {
    const size_t c = this->Cell(i, j);
    if (this->CellTree[c] >= 0)
    {
      visitTree(this->CellTree[c]);
      return;
    }
    for (int k = this->CellStart[c]; k < this->CellStart[c + 1]; ++k)
    {
      consider(this->CellSegments[k]);
    }
  };
  // Rings of cells around p's cell, within the cells [u0, u1] x [v0, v1] (indices unclipped).
  // A segment is stored in every cell it passes through or, grazing a cell's side, in its
  // neighbour: once ring r is searched, a segment not yet seen passes through none of the cells
  // within ring r - 1 and one cell inside the bounds, and is at least as far as that box's side
  // (the raster's own sides excepted: no segment lies beyond them).
  auto clampX = [&](double x) { return std::min(this->Hi.x, std::max(this->Lo.x, x)); };
  auto clampY = [&](double y) { return std::min(this->Hi.y, std::max(this->Lo.y, y)); };
  const int ci = this->CellX(clampX(p.x)), cj = this->CellY(clampY(p.y));
  auto search = [&](int u0, int u1, int v0, int v1)
  {
    const int i0 = std::max(0, u0), i1 = std::min(this->Nx - 1, u1);
    const int j0 = std::max(0, v0), j1 = std::min(this->Ny - 1, v1);
    const double inf = std::numeric_limits<double>::infinity();
    for (int r = 0;; ++r)
    {
      for (int j = std::max(j0, cj - r); j <= std::min(j1, cj + r); ++j)
      {
        if (j == cj - r || j == cj + r)
        {
          for (int i = std::max(i0, ci - r); i <= std::min(i1, ci + r); ++i)
          {
            visitCell(i, j);
          }
          continue;
        }
        if (ci - r >= i0)
        {
          visitCell(ci - r, j);
        }
        if (ci + r <= i1)
        {
          visitCell(ci + r, j);
        }
      }
      if (ci - r <= i0 && ci + r >= i1 && cj - r <= j0 && cj + r >= j1)
      {
        return;
      }
      const int l = std::max(ci - r + 1, u0 + 1), h = std::min(ci + r - 1, u1 - 1);
      const int b = std::max(cj - r + 1, v0 + 1), t = std::min(cj + r - 1, v1 - 1);
      if (r >= 1 && l <= h && b <= t)
      {
        const double gap = std::min({ l <= 0 ? inf : p.x - (this->Lo.x + l * this->Dx),
          h >= this->Nx - 1 ? inf : this->Lo.x + (h + 1) * this->Dx - p.x,
          b <= 0 ? inf : p.y - (this->Lo.y + b * this->Dy),
          t >= this->Ny - 1 ? inf : this->Lo.y + (t + 1) * this->Dy - p.y });
        if (reach() < gap)
        {
          return;
        }
      }
    }
  };
  // The cells within `near` of p, and one more ring; the box clamped to the raster's, so that no
  // cell index overflows.
  search(this->CellX(clampX(p.x - near)) - 1, this->CellX(clampX(p.x + near)) + 1,
    this->CellY(clampY(p.y - near)) - 1, this->CellY(clampY(p.y + near)) + 1);
  // None within `near`: the whole raster.
  if (!(best.Distance <= near))
  {
    if (!wholeBoundary)
    {
      return BoundaryPoint();
    }
    search(-1, this->Nx, -1, this->Ny);
  }
  return best;
}

int Domain::CellX(double x) const
{
  return std::min(this->Nx - 1, std::max(0, static_cast<int>((x - this->Lo.x) / this->Dx)));
}

int Domain::CellY(double y) const
{
  return std::min(this->Ny - 1, std::max(0, static_cast<int>((y - this->Lo.y) / this->Dy)));
}

Vec2 Domain::CellCentre(int i, int j) const
{
  return { this->Lo.x + (i + 0.5) * this->Dx, this->Lo.y + (j + 0.5) * this->Dy };
}

void Domain::BuildRaster()
{
  const double w = this->Hi.x - this->Lo.x, h = this->Hi.y - this->Lo.y;
  const double target = std::max(64.0, 2.0 * static_cast<double>(this->Segments.size()));
  const double aspect = std::max(1e-3, std::min(1e3, w / std::max(h, 1e-300)));
  this->Nx = std::max(4, std::min(2048, static_cast<int>(std::ceil(std::sqrt(target * aspect)))));
  this->Ny = std::max(4, std::min(2048, static_cast<int>(std::ceil(std::sqrt(target / aspect)))));
  this->Dx = std::max(w, 1e-300) / this->Nx;
  this->Dy = std::max(h, 1e-300) / this->Ny;

  std::vector<std::vector<int>> cells(static_cast<size_t>(this->Nx) * this->Ny);
  for (size_t s = 0; s < this->Segments.size(); ++s)
  {
    const Vec2 a = this->A(this->Segments[s]), b = this->B(this->Segments[s]);
    const int i0 = this->CellX(std::min(a.x, b.x)), i1 = this->CellX(std::max(a.x, b.x));
    const int j0 = this->CellY(std::min(a.y, b.y)), j1 = this->CellY(std::max(a.y, b.y));
    for (int j = j0; j <= j1; ++j)
    {
      for (int i = i0; i <= i1; ++i)
      {
        const Vec2 lo{ this->Lo.x + i * this->Dx, this->Lo.y + j * this->Dy };
        const Vec2 hi{ lo.x + this->Dx, lo.y + this->Dy };
        if (i0 == i1 || j0 == j1 || SegmentTouchesBox(a, b, lo, hi))
        {
          cells[this->Cell(i, j)].push_back(static_cast<int>(s));
        }
      }
    }
  }
  this->CellStart.assign(cells.size() + 1, 0);
  for (size_t c = 0; c < cells.size(); ++c)
  {
    this->CellStart[c + 1] = this->CellStart[c] + static_cast<int>(cells[c].size());
  }
  this->CellSegments.clear();
  this->CellSegments.reserve(this->CellStart.back());
  for (const auto& c : cells)
  {
    this->CellSegments.insert(this->CellSegments.end(), c.begin(), c.end());
  }

  this->BuildSegmentTrees();

  // Inside status of every cell centre, by a scanline along each row's centre line.
  this->CentreInside.assign(cells.size(), 0);
  std::vector<int> stamp(this->Segments.size(), -1);
  std::vector<double> xs;
  for (int j = 0; j < this->Ny; ++j)
  {
    const double y = this->CellCentre(0, j).y;
    xs.clear();
    for (int i = 0; i < this->Nx; ++i)
    {
      const size_t c = this->Cell(i, j);
      for (int k = this->CellStart[c]; k < this->CellStart[c + 1]; ++k)
      {
        const int s = this->CellSegments[k];
        if (stamp[s] == j)
        {
          continue;
        }
        stamp[s] = j;
        const Vec2 a = this->A(this->Segments[s]), b = this->B(this->Segments[s]);
        if ((a.y - y >= 0.0) != (b.y - y >= 0.0))
        {
          xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
        }
      }
    }
    std::sort(xs.begin(), xs.end());
    size_t k = 0;
    for (int i = 0; i < this->Nx; ++i)
    {
      const double x = this->CellCentre(i, j).x;
      while (k < xs.size() && xs[k] < x)
      {
        ++k;
      }
      this->CentreInside[this->Cell(i, j)] = static_cast<char>(k % 2);
    }
  }

  // A centre on a segment (a wall through a row of centres: a channel's floor at the middle of
  // an odd number of rows) is classified by the scanline's half-open rule as lying just below the
  // wall, but Inside's crossing test counts it on the wall's left: the two disagree, and every
  // point of the cell on the other side came out wrong (on the backward-facing step, a strip of
  // the solid under its inlet's floor half a cell high was inside, and the packing put 98 nodes
  // there). Such a cell starts from another of its points, the first of a sub-grid that lies off
  // every segment, classified by an exact ray across its row.
  this->OffCentre.clear();
  const double tolerance = 1e-9 * std::min(this->Dx, this->Dy);
  auto nearSegment = [&](size_t c, Vec2 q)
  {
    for (int k = this->CellStart[c]; k < this->CellStart[c + 1]; ++k)
    {
      const Segment& s = this->Segments[this->CellSegments[k]];
      if (DistanceToSegment(q, this->A(s), this->B(s)) <= tolerance)
      {
        return true;
      }
    }
    return false;
  };
  // The first point of sub-grids of the cell (7, 31 and 127 a side) off its segments.
  auto offSegments = [&](size_t c, int i, int j, Vec2& r)
  {
    for (int n = 7; n <= 127; n = 4 * n + 3)
    {
      for (int b = 0; b < n; ++b)
      {
        for (int a = 0; a < n; ++a)
        {
          r = { this->Lo.x + (i + (a + 0.5) / n) * this->Dx,
            this->Lo.y + (j + (b + 0.5) / n) * this->Dy };
          if (!nearSegment(c, r))
          {
            return true;
          }
        }
      }
    }
    return false;
  };
  std::vector<int> row;
  for (int j = 0; j < this->Ny; ++j)
  {
    row.clear(); // the row's segments, each once, gathered at its first such cell
    for (int i = 0; i < this->Nx; ++i)
    {
      const size_t c = this->Cell(i, j);
      if (!nearSegment(c, this->CellCentre(i, j)))
      {
        continue;
      }
      Vec2 r;
      if (!offSegments(c, i, j, r))
      {
        continue; // a cell covered by its segments to rounding: the centre, as before
      }
      // The crossing number of the ray from r towards +x, with the half-open rule at vertices and
      // the exact orientation deciding the side: each segment of the row once.
      if (row.empty())
      {
        for (int ii = 0; ii < this->Nx; ++ii)
        {
          const size_t cc = this->Cell(ii, j);
          row.insert(row.end(), this->CellSegments.begin() + this->CellStart[cc],
            this->CellSegments.begin() + this->CellStart[cc + 1]);
        }
        std::sort(row.begin(), row.end());
        row.erase(std::unique(row.begin(), row.end()), row.end());
      }
      bool in = false;
      for (int k : row)
      {
        const Vec2 a = this->A(this->Segments[k]), b = this->B(this->Segments[k]);
        if ((a.y > r.y) != (b.y > r.y))
        {
          const int side = Orient2D(a, b, r);
          in = (b.y > a.y ? side > 0 : side < 0) ? !in : in;
        }
      }
      this->CentreInside[c] = static_cast<char>(in);
      this->OffCentre.emplace_back(c, r);
    }
  }
}

Vec2 Domain::Reference(size_t c, int i, int j) const
{
  const auto it = std::lower_bound(this->OffCentre.begin(), this->OffCentre.end(), c,
    [](const std::pair<size_t, Vec2>& e, size_t key) { return e.first < key; });
  return it != this->OffCentre.end() && it->first == c ? it->second : this->CellCentre(i, j);
}

void Domain::BuildSegmentTrees()
{
  this->SegmentTree = BoxTree();
  std::vector<BoxTree::Box> boxes(this->Segments.size());
  for (size_t s = 0; s < this->Segments.size(); ++s)
  {
    const Vec2 a = this->A(this->Segments[s]), b = this->B(this->Segments[s]);
    boxes[s] = { std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y) };
  }
  this->CellTree = this->SegmentTree.AddBins(this->CellStart, this->CellSegments, this->Nx,
    this->Ny, this->Lo, this->Dx, this->Dy, boxes, 16, SegmentTreeDepth);
}

void Domain::CheckIntersections() const
{
  for (size_t c = 0; c + 1 < this->CellStart.size(); ++c)
  {
    for (int p = this->CellStart[c]; p < this->CellStart[c + 1]; ++p)
    {
      for (int q = p + 1; q < this->CellStart[c + 1]; ++q)
      {
        const Segment& s = this->Segments[this->CellSegments[p]];
        const Segment& t = this->Segments[this->CellSegments[q]];
        const Vec2 a = this->A(s), b = this->B(s), cc = this->A(t), d = this->B(t);
        const int n = static_cast<int>(this->Loops[s.Loop].size());
        const bool sameLoop = s.Loop == t.Loop;
        const bool next = sameLoop && (t.Index == (s.Index + 1) % n);
        const bool prev = sameLoop && (s.Index == (t.Index + 1) % n);
        if (next || prev)
        {
          // Adjacent segments share one end; they are bad only when they fold back on each other.
          const Vec2 shared = next ? b : a;
          const Vec2 u = (next ? a : b) - shared, v = (next ? d : cc) - shared;
          if (Cross(u, v) == 0.0 && Dot(u, v) > 0.0)
          {
            throw InputError("boundary loop " + std::to_string(s.Loop) +
              " folds back on itself at point " + std::to_string(next ? t.Index : s.Index));
          }
          continue;
        }
        if (SegmentsTouch(a, b, cc, d))
        {
          std::ostringstream msg;
          msg << (sameLoop ? "boundary loop " + std::to_string(s.Loop) + " intersects itself"
                           : "boundary loops " + std::to_string(s.Loop) + " and " +
                       std::to_string(t.Loop) + " cross")
              << " near (" << a.x << ", " << a.y << ")";
          throw InputError(msg.str());
        }
      }
    }
  }
}

bool Domain::Inside(Vec2 p) const
{
  const int i = this->CellX(p.x), j = this->CellY(p.y);
  const size_t c = this->Cell(i, j);
  bool in = this->CentreInside[c] != 0;
  if (p.x < this->Lo.x || p.x > this->Hi.x || p.y < this->Lo.y || p.y > this->Hi.y)
  {
    return false;
  }
  const Vec2 o = this->OffCentre.empty() ? this->CellCentre(i, j) : this->Reference(c, i, j);
  for (int k = this->CellStart[c]; k < this->CellStart[c + 1]; ++k)
  {
    const Segment& s = this->Segments[this->CellSegments[k]];
    if (ProperCross(o, p, this->A(s), this->B(s)))
    {
      in = !in;
    }
  }
  return in;
}

bool Domain::Crosses(Vec2 a, Vec2 b) const
{
  const int i0 = this->CellX(std::min(a.x, b.x)), i1 = this->CellX(std::max(a.x, b.x));
  const int j0 = this->CellY(std::min(a.y, b.y)), j1 = this->CellY(std::max(a.y, b.y));
  for (int j = j0; j <= j1; ++j)
  {
    for (int i = i0; i <= i1; ++i)
    {
      const size_t c = this->Cell(i, j);
      for (int k = this->CellStart[c]; k < this->CellStart[c + 1]; ++k)
      {
        const Segment& s = this->Segments[this->CellSegments[k]];
        const Vec2 c = this->A(s), d = this->B(s);
        // A segment through the start (a boundary node's own) is not crossed by leaving it: with
        // the start exactly on an axis-aligned side every segment would touch, and on a slanted
        // one the start's rounding would make half of them cross.
        if (SegmentsTouch(a, b, c, d) && DistanceToSegment(a, c, d) > StartOnSegment)
        {
          return true;
        }
      }
    }
  }
  return false;
}

double Domain::Integrate(const std::function<double(Vec2)>& f) const
{
  const double g = 0.5 / std::sqrt(3.0);
  double sum = 0.0;
  for (int j = 0; j < this->Ny; ++j)
  {
    for (int i = 0; i < this->Nx; ++i)
    {
      const size_t c = this->Cell(i, j);
      const Vec2 o = this->CellCentre(i, j);
      if (this->CellStart[c] == this->CellStart[c + 1])
      {
        if (this->CentreInside[c])
        {
          double s = 0.0;
          for (double a : { -g, g })
          {
            for (double b : { -g, g })
            {
              s += f({ o.x + a * this->Dx, o.y + b * this->Dy });
            }
          }
          sum += 0.25 * s * this->Dx * this->Dy;
        }
        continue;
      }
      constexpr int n = 8;
      double s = 0.0;
      for (int b = 0; b < n; ++b)
      {
        for (int a = 0; a < n; ++a)
        {
          const Vec2 p{ o.x + ((a + 0.5) / n - 0.5) * this->Dx,
            o.y + ((b + 0.5) / n - 0.5) * this->Dy };
          if (this->Inside(p))
          {
            s += f(p);
          }
        }
      }
      sum += s * this->Dx * this->Dy / (n * n);
    }
  }
  return sum;
}

LoopArc::LoopArc(const Loop& loop)
  : L(loop)
  , S(loop.size() + 1, 0.0)
{
  const size_t n = loop.size();
  for (size_t k = 0; k < n; ++k)
  {
    this->S[k + 1] = this->S[k] + Norm(loop[(k + 1) % n] - loop[k]);
  }
}

Vec2 LoopArc::Point(double t) const
{
  const size_t n = this->L.size();
  const double length = this->Length();
  t = std::fmod(t, length);
  if (t < 0.0)
  {
    t += length;
  }
  size_t k =
    static_cast<size_t>(std::upper_bound(this->S.begin(), this->S.end(), t) - this->S.begin());
  k = std::min(std::max<size_t>(k, 1), n) - 1;
  const double span = this->S[k + 1] - this->S[k];
  const double f = span > 0.0 ? (t - this->S[k]) / span : 0.0;
  return this->L[k] + f * (this->L[(k + 1) % n] - this->L[k]);
}

std::vector<int> Domain::Corners(int l, double featureAngleDeg) const
{
  const Loop& loop = this->Loops[l];
  // A vertex turning by the angle itself, to within 1e-6 degrees (every vertex of a regular
  // 12-gon at 30), is not a corner: left to rounding, some would be and some not.
  const double cosLimit = std::cos(std::min(featureAngleDeg + 1e-6, 180.0) * M_PI / 180.0);
  std::vector<int> corners;
  const int n = static_cast<int>(loop.size());
  for (int k = 0; k < n; ++k)
  {
    const Vec2 u = loop[k] - loop[(k + n - 1) % n], v = loop[(k + 1) % n] - loop[k];
    const double c = Dot(u, v) / (Norm(u) * Norm(v));
    if (c < cosLimit || this->Neighbour(l, (k + n - 1) % n) != this->Neighbour(l, k))
    {
      corners.push_back(k);
    }
  }
  return corners;
}

void Domain::SetNeighbours(std::vector<std::vector<int>> neighbours)
{
  if (neighbours.size() != this->Loops.size())
  {
    throw InputError("the interfaces name " + std::to_string(neighbours.size()) +
      " loops; the domain has " + std::to_string(this->Loops.size()));
  }
  for (size_t l = 0; l < neighbours.size(); ++l)
  {
    if (neighbours[l].size() != this->Loops[l].size())
    {
      throw InputError("the interfaces of loop " + std::to_string(l) + " name " +
        std::to_string(neighbours[l].size()) + " segments; it has " +
        std::to_string(this->Loops[l].size()));
    }
  }
  this->Neighbours = std::move(neighbours);
}

void Domain::SetPeriodic(PeriodicSet periodic)
{
  std::vector<std::vector<char>> segments;
  for (const Loop& loop : this->Loops)
  {
    segments.emplace_back(loop.size(), 0);
  }
  auto mark = [&](const ChainRange& c)
  {
    if (c.Loop < 0 || c.Loop >= static_cast<int>(this->Loops.size()) || c.First < 0 ||
      c.First >= static_cast<int>(this->Loops[c.Loop].size()) || c.Count < 1 ||
      c.Count >= static_cast<int>(this->Loops[c.Loop].size()))
    {
      throw InputError("a periodic chain is not in the domain's loops");
    }
    const int n = static_cast<int>(this->Loops[c.Loop].size());
    for (int k = 0; k < c.Count; ++k)
    {
      segments[c.Loop][(c.First + k) % n] = 1;
    }
  };
  for (const PeriodicChain& c : periodic.Images)
  {
    mark(c.Image);
    if (c.Source.size() != static_cast<size_t>(c.Image.Count) + 1)
    {
      throw InputError("a periodic image and its source have different point counts");
    }
  }
  for (const ChainRange& c : periodic.Sources)
  {
    mark(c);
  }
  const bool any = !periodic.Images.empty() || !periodic.Sources.empty();
  this->Periodic = std::move(periodic);
  this->PeriodicSegments = any ? std::move(segments) : std::vector<std::vector<char>>();
}

const PeriodicChain* Domain::PeriodicImage(int l, int first) const
{
  for (const PeriodicChain& c : this->Periodic.Images)
  {
    if (c.Image.Loop == l && c.Image.First == first)
    {
      return &c;
    }
  }
  return nullptr;
}
}
