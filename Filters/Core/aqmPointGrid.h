// A uniform bin grid over points, for neighbour queries in O(1) per query. Points are stored by
// index in per-bin linked lists (head/next arrays), so insertion is O(1) and a full rebuild O(n).
// Iteration order is fixed by the insertion order: queries are deterministic.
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
    this->Next.clear();
  }

  /// Insert point `id` (ids must be inserted as 0, 1, 2, ... or with Next resized by the caller).
  void Insert(int id, Vec2 p)
  {
    if (static_cast<size_t>(id) >= this->Next.size())
    {
      this->Next.resize(static_cast<size_t>(id) + 1, -1);
    }
    const size_t b = this->BinOf(p);
    this->Next[id] = this->Head[b];
    this->Head[b] = id;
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
  size_t BinOf(Vec2 p) const
  {
    return static_cast<size_t>(this->BinY(p.y)) * this->Nx + this->BinX(p.x);
  }

  /// Call f(id) for every point in the bins overlapping the box [p - ext, p + ext].
  template <typename F>
  void ForEachInBox(Vec2 p, Vec2 ext, F&& f) const
  {
    const int x0 = this->BinX(p.x - ext.x), x1 = this->BinX(p.x + ext.x);
    const int y0 = this->BinY(p.y - ext.y), y1 = this->BinY(p.y + ext.y);
    for (int j = y0; j <= y1; ++j)
    {
      for (int i = x0; i <= x1; ++i)
      {
        for (int id = this->Head[static_cast<size_t>(j) * this->Nx + i]; id >= 0;
             id = this->Next[id])
        {
          f(id);
        }
      }
    }
  }

private:
  Vec2 Lo;
  double Bin = 1.0;
  int Nx = 1;
  int Ny = 1;
  std::vector<int> Head;
  std::vector<int> Next;
};
}

#endif
