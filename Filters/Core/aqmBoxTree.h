// A static quadtree of items with bounding boxes (segments, triangles), for the bins of a uniform
// raster that hold too many: graded input (a finely drawn wall in a large domain, a background
// mesh graded by 100 and more) crowds a few bins with hundreds of items.
//
// A tree splits one bin's rectangle at its midlines; an item goes to every quarter its box,
// widened by a rounding margin, overlaps (closed): a query an ulp outside an item's box (a point
// that a sliver's rounded barycentric coordinates put inside it) finds it in its leaf. The bin's
// own sides are open: its items were binned by rounded indices, so their boxes may end an ulp
// short of it. Each node's Bounds bound its items' boxes, for searches that skip nodes farther
// than what they found. Items larger than their node are copied into several quarters (stacked
// slivers spanning a bin would be copied about N 2^depth times): a node stays a leaf when the
// tree would hold more than 16 times the bin's items. (A node kept a leaf when its quarters hold
// more than 1.5 times its items: the airfoil took 2.6 s instead of 2.44 s.)
#ifndef aqmBoxTree_h
#define aqmBoxTree_h

#include "aqmMetric.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace aqm
{
class BoxTree
{
public:
  /// An item's box: lo x, lo y, hi x, hi y.
  using Box = std::array<double, 4>;
  struct Node
  {
    int Child = -1; ///< first of the four children (bit 0: the high x half, bit 1: high y)
    int Start = 0;  ///< a leaf's items: Items[Start, Start + Count)
    int Count = 0;
    Box Bounds{ 0.0, 0.0, 0.0, 0.0 }; ///< of the items below
  };

  /// Builds the tree of `items` (boxes[item]) over the rectangle at lo of size (w, h): nodes
  /// with more than leafSize items are split, down to maxDepth, unless a quarter would keep them
  /// all. Returns its root. Leaves list their items in the order given.
  int Add(std::vector<int> items, const std::vector<Box>& boxes, Vec2 lo, double w, double h,
    int leafSize, int maxDepth)
  {
    const double inf = std::numeric_limits<double>::infinity();
    const int root = static_cast<int>(this->Nodes.size());
    size_t budget = 16 * items.size();
    auto widened = [&](int i)
    {
      const Box& c = boxes[i];
      const double m = 1e-9 * std::max(c[2] - c[0], c[3] - c[1]) +
        1e-15 * (std::fabs(c[0]) + std::fabs(c[1]) + std::fabs(c[2]) + std::fabs(c[3]));
      return Box{ c[0] - m, c[1] - m, c[2] + m, c[3] + m };
    };
    this->Nodes.emplace_back();
    std::function<void(int, std::vector<int>&, Vec2, double, double, Box, int)> build =
      [&](int k, std::vector<int>& list, Vec2 at, double cw, double ch, Box open, int depth)
    {
      Box b{ inf, inf, -inf, -inf };
      for (int i : list)
      {
        b = { std::min(b[0], boxes[i][0]), std::min(b[1], boxes[i][1]), std::max(b[2], boxes[i][2]),
          std::max(b[3], boxes[i][3]) };
      }
      this->Nodes[k].Bounds = b;
      const double mx = at.x + 0.5 * cw, my = at.y + 0.5 * ch;
      std::array<std::vector<int>, 4> sub;
      std::array<Box, 4> quarter;
      size_t largest = 0, total = 0;
      const bool split = static_cast<int>(list.size()) > leafSize && depth < maxDepth;
      for (int q = 0; split && q < 4; ++q)
      {
        quarter[q] = { (q & 1) ? mx : open[0], (q & 2) ? my : open[1], (q & 1) ? open[2] : mx,
          (q & 2) ? open[3] : my };
        for (int i : list)
        {
          const Box c = widened(i);
          if (c[0] <= quarter[q][2] && c[2] >= quarter[q][0] && c[1] <= quarter[q][3] &&
            c[3] >= quarter[q][1])
          {
            sub[q].push_back(i);
          }
        }
        largest = std::max(largest, sub[q].size());
        total += sub[q].size();
      }
      if (!split || largest == list.size() || total > budget)
      {
        this->Nodes[k].Start = static_cast<int>(this->Items.size());
        this->Nodes[k].Count = static_cast<int>(list.size());
        this->Items.insert(this->Items.end(), list.begin(), list.end());
        return;
      }
      budget -= total;
      std::vector<int>().swap(list);
      const int first = static_cast<int>(this->Nodes.size());
      this->Nodes[k].Child = first;
      this->Nodes.resize(this->Nodes.size() + 4);
      for (int q = 0; q < 4; ++q)
      {
        build(first + q, sub[q], { (q & 1) ? mx : at.x, (q & 2) ? my : at.y }, 0.5 * cw, 0.5 * ch,
          quarter[q], depth + 1);
      }
    };
    build(root, items, lo, w, h, { -inf, -inf, inf, inf }, 0);
    return root;
  }

  /// A tree for every bin of an nx x ny raster (bin (i, j) at lo + (i dx, j dy), its items
  /// items[start[b], start[b + 1]) for b = j nx + i) that holds more than leafSize items.
  /// Returns each bin's root, or -1 for a bin left as it is.
  std::vector<int> AddBins(const std::vector<int>& start, const std::vector<int>& items, int nx,
    int ny, Vec2 lo, double dx, double dy, const std::vector<Box>& boxes, int leafSize,
    int maxDepth)
  {
    std::vector<int> roots(static_cast<size_t>(nx) * ny, -1);
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        const size_t b = static_cast<size_t>(j) * nx + i;
        if (start[b + 1] - start[b] > leafSize)
        {
          roots[b] =
            this->Add(std::vector<int>(items.begin() + start[b], items.begin() + start[b + 1]),
              boxes, { lo.x + i * dx, lo.y + j * dy }, dx, dy, leafSize, maxDepth);
        }
      }
    }
    return roots;
  }

  /// The leaf of the tree at root (over the rectangle at lo of size (w, h)) that holds p.
  const Node& Locate(int root, Vec2 lo, double w, double h, Vec2 p) const
  {
    int k = root;
    while (this->Nodes[k].Child >= 0)
    {
      w *= 0.5;
      h *= 0.5;
      const int q = (p.x >= lo.x + w ? 1 : 0) + (p.y >= lo.y + h ? 2 : 0);
      lo = { (q & 1) ? lo.x + w : lo.x, (q & 2) ? lo.y + h : lo.y };
      k = this->Nodes[k].Child + q;
    }
    return this->Nodes[k];
  }

  std::vector<Node> Nodes;
  std::vector<int> Items;
};
}

#endif
