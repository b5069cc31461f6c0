// A bin grid over points for neighbour queries: uniform bins, each subdivided as a quadtree once
// it holds more than a few points, so that graded point sets (sizes varying by 1000 and more)
// keep queries short. Points are stored by index in per-cell linked lists (head/next arrays), so
// insertion is O(1) but for the splits, and a full rebuild O(n log n) at worst.
//
// A query visits every point whose cell overlaps the box, a superset of the points in the box;
// callers filter by their own distance. The visit order is fixed by the insertion order and the
// coordinates (deterministic), but callers must not depend on it: which points a query visits
// beyond the box, and in what order, changes with the subdivision.
//
// Measured on a unit square graded from a size of 1e-5 at a corner by 0.02 per unit of distance
// (25k final quads): 1125 points visited per query with uniform bins alone, packing 2.8 s; 0.87 s
// with the splits (BenchmarkGraded).
#ifndef aqmPointGrid_h
#define aqmPointGrid_h

#include "aqmMetric.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace aqm
{
class PointGrid
{
public:
  /// Bins of side `binSize` over the box [lo, hi] (points outside are clamped into border bins).
  void Reset(Vec2 lo, Vec2 hi, double binSize)
  {
    this->Lo = lo;
    const double w = std::max(hi.x - lo.x, 1e-300);
    const double h = std::max(hi.y - lo.y, 1e-300);
    // Keep the bin count bounded (memory) whatever binSize is asked for.
    const double minBin = std::sqrt(w * h / 4.0e6);
    this->Bin = std::max(binSize, minBin);
    this->Nx = std::max(1, static_cast<int>(std::ceil(w / this->Bin)));
    this->Ny = std::max(1, static_cast<int>(std::ceil(h / this->Bin)));
    this->Head.assign(static_cast<size_t>(this->Nx) * this->Ny, -1);
    this->Count.assign(this->Head.size(), 0);
    this->Next.clear();
  }

  /// Insert point `id` (ids must be inserted as 0, 1, 2, ... or with Next resized by the caller).
  void Insert(int id, Vec2 p)
  {
    if (static_cast<size_t>(id) >= this->Next.size())
    {
      this->Next.resize(static_cast<size_t>(id) + 1, -1);
    }
    if (this->Points.size() < this->Next.size())
    {
      this->Points.resize(this->Next.size());
    }
    this->Points[id] = p;
    const int i = this->BinX(p.x), j = this->BinY(p.y);
    Square s{ this->Lo.x + i * this->Bin, this->Lo.y + j * this->Bin, this->Bin };
    // The top bin is one of the first Nx * Ny cells; subcells follow, four at a time.
    int c = j * this->Nx + i;
    int depth = 0;
    while (this->Head[c] < -1)
    {
      c = ChildOf(this->Head[c]) + s.Quadrant(p);
      s = s.Sub(p);
      ++depth;
    }
    this->Push(c, id);
    if (this->Count[c] > SplitCount && depth < MaxDepth)
    {
      this->Split(c, s, depth);
    }
  }

  int BinX(double x) const
  {
    return std::min(
      this->Nx - 1, std::max(0, static_cast<int>(std::floor((x - this->Lo.x) / this->Bin))));
  }
  int BinY(double y) const
  {
    return std::min(
      this->Ny - 1, std::max(0, static_cast<int>(std::floor((y - this->Lo.y) / this->Bin))));
  }

  /// Index of the uniform bin that holds point `id` (row-major), as inserted.
  size_t BinOf(int id) const
  {
    const Vec2 p = this->Points[id];
    return static_cast<size_t>(this->BinY(p.y)) * this->Nx + this->BinX(p.x);
  }

  /// Call f(id) for every point in the cells overlapping the box [p - ext, p + ext].
  template <typename F>
  void ForEachInBox(Vec2 p, Vec2 ext, F&& f) const
  {
    // Widened by a rounding margin: the callers' filters measure points at the box's edge in
    // their own units, and a uniform bin, which holds such points too, visited them.
    const double m = 1e-12 * (ext.x + ext.y) + 1e-15 * (std::fabs(p.x) + std::fabs(p.y));
    const Vec2 qlo{ p.x - ext.x - m, p.y - ext.y - m }, qhi{ p.x + ext.x + m, p.y + ext.y + m };
    const int x0 = this->BinX(qlo.x), x1 = this->BinX(qhi.x);
    const int y0 = this->BinY(qlo.y), y1 = this->BinY(qhi.y);
    for (int j = y0; j <= y1; ++j)
    {
      for (int i = x0; i <= x1; ++i)
      {
        const int head = this->Head[static_cast<size_t>(j) * this->Nx + i];
        if (head >= -1) // most bins: a list
        {
          for (int id = head; id >= 0; id = this->Next[id])
          {
            f(id);
          }
          continue;
        }
        // The top bin's own sides are open: the clamping above chose it, and its points may lie
        // outside it (clamped, or an ulp across its side by the rounding of BinX).
        const Square s{ this->Lo.x + i * this->Bin, this->Lo.y + j * this->Bin, this->Bin };
        this->Visit(j * this->Nx + i, s, qlo, qhi, f);
      }
    }
  }

private:
  /// A leaf holds at most this many points unless MaxDepth levels below its top bin.
  static constexpr int SplitCount = 16;
  static constexpr int MaxDepth = 20;

  /// The first child of a split cell, from its Head.
  static int ChildOf(int head) { return -2 - head; }

  /// A cell's square: the midlines decide the quadrants.
  struct Square
  {
    double X0, Y0, Size;
    double MidX() const { return this->X0 + 0.5 * this->Size; }
    double MidY() const { return this->Y0 + 0.5 * this->Size; }
    int Quadrant(Vec2 p) const
    {
      return (p.x >= this->MidX() ? 1 : 0) + (p.y >= this->MidY() ? 2 : 0);
    }
    Square Sub(Vec2 p) const { return this->Child(this->Quadrant(p)); }
    Square Child(int q) const
    {
      const double h = 0.5 * this->Size;
      return { (q & 1) ? this->MidX() : this->X0, (q & 2) ? this->MidY() : this->Y0, h };
    }
  };

  void Push(int c, int id)
  {
    this->Next[id] = this->Head[c];
    this->Head[c] = id;
    ++this->Count[c];
  }

  /// Moves a leaf's points into four new subcells (splitting those again while needed).
  void Split(int c, const Square& s, int depth)
  {
    const int first = static_cast<int>(this->Head.size());
    this->Head.resize(this->Head.size() + 4, -1);
    this->Count.resize(this->Head.size(), 0);
    int id = this->Head[c];
    this->Head[c] = -2 - first;
    this->Count[c] = 0;
    // Pushed in reverse of the list's order, so that each subcell keeps the order of its parent.
    std::vector<int> ids;
    for (; id >= 0; id = this->Next[id])
    {
      ids.push_back(id);
    }
    for (auto it = ids.rbegin(); it != ids.rend(); ++it)
    {
      this->Push(first + s.Quadrant(this->Points[*it]), *it);
    }
    for (int q = 0; q < 4; ++q)
    {
      if (this->Count[first + q] > SplitCount && depth + 1 < MaxDepth)
      {
        this->Split(first + q, s.Child(q), depth + 1);
      }
    }
  }

  /// Visits the points of cell c (square s) and of its subcells that may lie in [qlo, qhi].
  template <typename F>
  void Visit(int c, const Square& s, Vec2 qlo, Vec2 qhi, F& f) const
  {
    const int head = this->Head[c];
    if (head >= -1)
    {
      for (int id = head; id >= 0; id = this->Next[id])
      {
        f(id);
      }
      return;
    }
    // Low children hold points below the midline, high children points at or above it: the
    // outer sides are those of c, already known to overlap.
    const bool lowX = qlo.x < s.MidX(), highX = qhi.x >= s.MidX();
    const bool lowY = qlo.y < s.MidY(), highY = qhi.y >= s.MidY();
    for (int q = 0; q < 4; ++q)
    {
      if (((q & 1) ? highX : lowX) && ((q & 2) ? highY : lowY))
      {
        this->Visit(ChildOf(head) + q, s.Child(q), qlo, qhi, f);
      }
    }
  }

  Vec2 Lo;
  double Bin = 1.0;
  int Nx = 1;
  int Ny = 1;
  /// Per cell: a leaf's first point (-1: none), or for a split cell -2 - its first child.
  std::vector<int> Head;
  std::vector<int> Count; ///< points in a leaf

  std::vector<int> Next;
  std::vector<Vec2> Points;
};
}

#endif
