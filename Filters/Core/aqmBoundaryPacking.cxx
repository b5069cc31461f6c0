#include "aqmBoundaryPacking.h"

#include "aqmError.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace aqm
{
namespace
{
/// Sub-samples per segment so that each piece is at most a quarter of the local short size.
constexpr double PieceFraction = 0.25;
constexpr int MaxPieces = 256;
/// How many pieces a segment may gain by halving where the short size changes along it.
constexpr int MaxExtraPieces = 1 << 14;

struct ArcTable
{
  // For the chain's segments in order: cumulative metric length at every piece end.
  std::vector<int> Segment;
  std::vector<double> T0, T1, S0, S1;
  double Length = 0.0;
};

ArcTable Tabulate(const Loop& loop, int first, int count, const std::function<Metric(Vec2)>& metric)
{
  ArcTable t;
  const int n = static_cast<int>(loop.size());
  for (int k = 0; k < count; ++k)
  {
    const int s = (first + k) % n;
    const Vec2 a = loop[s], b = loop[(s + 1) % n];
    const Vec2 d = b - a;
    const Frame f = Decompose(metric(a));
    const int pieces = std::max(
      1, std::min(MaxPieces, static_cast<int>(std::ceil(Norm(d) / (PieceFraction * f.h2)))));
    // A piece longer than twice that, across which the short size changes by more than a tenth
    // (a long side of a wall-resolved layer), is halved until it is not: the metric length of a
    // piece is taken at its midpoint. Not where the size is merely small (a uniform metric is
    // integrated exactly by any pieces), and at most MaxExtraPieces times per segment.
    auto h2At = [&](double u) { return Decompose(metric(a + u * d)).h2; };
    int extra = MaxExtraPieces;
    auto piece = [&](double t0, double t1, double h0, double h1, auto& self) -> void
    {
      const double tm = 0.5 * (t0 + t1);
      const Metric m = metric(a + tm * d);
      const Frame fm = Decompose(m);
      const double hm = fm.h2;
      if (extra > 0 && (t1 - t0) * Norm(d) > 2.0 * PieceFraction * hm &&
        std::max(h0, h1) > 1.1 * std::min(h0, h1))
      {
        --extra;
        self(t0, tm, h0, hm, self);
        self(tm, t1, hm, h1, self);
        return;
      }
      t.Segment.push_back(s);
      t.T0.push_back(t0);
      t.T1.push_back(t1);
      t.S0.push_back(t.Length);
      t.Length += SpacingLength(m, fm, (t1 - t0) * d);
      t.S1.push_back(t.Length);
    };
    double hPrev = h2At(0.0);
    for (int p = 0; p < pieces; ++p)
    {
      const double hNext = h2At(double(p + 1) / pieces);
      piece(double(p) / pieces, double(p + 1) / pieces, hPrev, hNext, piece);
      hPrev = hNext;
    }
  }
  return t;
}

/// An interface's chain (between two corners, or a whole loop) as both regions beside it see it:
/// its points from its lexicographically smaller end, or, closed, from its start towards the
/// smaller of its start's two neighbours. The two regions run the chain in opposite directions;
/// taken this way, they compute its nodes with the same arithmetic on the same points, so the
/// nodes are the same to the last bit.
struct Chain
{
  Loop P; ///< the chain's count + 1 points (closed: the first repeated at the end)
  bool Reversed = false;
};

Chain CanonicalChain(const Loop& loop, int first, int count)
{
  const int n = static_cast<int>(loop.size());
  Chain c;
  for (int k = 0; k <= count; ++k)
  {
    c.P.push_back(loop[(first + k) % n]);
  }
  auto less = [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
  c.Reversed = count == n ? less(c.P[count - 1], c.P[1]) : less(c.P[count], c.P[0]);
  if (c.Reversed)
  {
    std::reverse(c.P.begin(), c.P.end());
  }
  return c;
}

/// The sum of the turning angles at the inner points of points[first .. first + count] (mod n).
double ChainTurn(const Loop& loop, int first, int count)
{
  const int n = static_cast<int>(loop.size());
  double turn = 0.0;
  for (int k = 1; k < count; ++k)
  {
    const int v = (first + k) % n;
    const Vec2 a = loop[v] - loop[(v + n - 1) % n], b = loop[(v + 1) % n] - loop[v];
    turn += TurningAngle(a, b);
  }
  return turn;
}

BoundaryNode NodeAt(const Loop& loop, int l, const ArcTable& t, double s)
{
  auto it = std::upper_bound(t.S1.begin(), t.S1.end(), s);
  size_t k = std::min(static_cast<size_t>(it - t.S1.begin()), t.S1.size() - 1);
  const double span = t.S1[k] - t.S0[k];
  const double f = span > 0.0 ? std::min(1.0, std::max(0.0, (s - t.S0[k]) / span)) : 0.0;
  BoundaryNode node;
  node.Loop = l;
  node.Segment = t.Segment[k];
  node.T = t.T0[k] + f * (t.T1[k] - t.T0[k]);
  const int n = static_cast<int>(loop.size());
  const Vec2 a = loop[node.Segment], b = loop[(node.Segment + 1) % n];
  if (node.T >= 1.0)
  {
    node.Segment = (node.Segment + 1) % n;
    node.T = 0.0;
    node.X = b;
  }
  else
  {
    node.X = a + node.T * (b - a);
  }
  return node;
}

/// A node placed on a chain's own count + 1 points (at its segment and parameter there), moved to
/// the segment and parameter of a loop of n points whose points first .. first + count the chain
/// runs, in the opposite order when `reversed`. Its position is left as it is.
void ToLoopSegment(BoundaryNode& node, int first, int count, bool reversed, int n)
{
  if (!reversed)
  {
    node.Segment = (first + node.Segment) % n;
    return;
  }
  node.Segment = (first + count - node.Segment - 1) % n;
  node.T = 1.0 - node.T;
  if (node.T >= 1.0)
  {
    node.Segment = (node.Segment + 1) % n;
    node.T = 0.0;
  }
}

/// Node k of the `cells` of a periodic image: where node k of its source is (node cells - k,
/// reversed), on the image's own segments at the same parameter. `table` is the source's.
BoundaryNode ImageNode(
  const Loop& loop, const PeriodicChain& image, const ArcTable& table, int cells, int k)
{
  const int n = static_cast<int>(loop.size());
  const int j = image.Reversed ? cells - k : k;
  BoundaryNode node = NodeAt(image.Source, image.Image.Loop, table, table.Length * j / cells);
  ToLoopSegment(node, image.Image.First, image.Image.Count, image.Reversed, n);
  const Vec2 a = loop[node.Segment], b = loop[(node.Segment + 1) % n];
  node.X = node.T == 0.0 ? a : a + node.T * (b - a);
  return node;
}
}

BoundaryPacking PackBoundary(const Domain& domain, const std::function<Metric(Vec2)>& packingMetric,
  double featureAngleDeg, double maxTurnDeg)
{
  const double maxTurn = std::max(1.0, maxTurnDeg) * M_PI / 180.0;
  BoundaryPacking out;
  const auto& loops = domain.GetLoops();
  out.LoopNodes.resize(loops.size());
  for (size_t l = 0; l < loops.size(); ++l)
  {
    const Loop& loop = loops[l];
    const int n = static_cast<int>(loop.size());
    std::vector<int> corners = domain.Corners(static_cast<int>(l), featureAngleDeg);
    const bool hasCorners = !corners.empty();
    if (!hasCorners)
    {
      // A smooth loop: start anywhere, the start is not a corner; an interface's at its
      // lexicographically smallest point, where the region beyond starts too.
      int start = 0;
      for (int k = 1; domain.Neighbour(static_cast<int>(l), 0) >= 0 && k < n; ++k)
      {
        const Vec2 a = loop[k], b = loop[start];
        start = a.x < b.x || (a.x == b.x && a.y < b.y) ? k : start;
      }
      corners.push_back(start);
    }
    // First pass: the cell count of every chain, so that the loop gets at least 3 nodes. An
    // interface's chain is measured along its canonical points (CanonicalChain), a periodic
    // image along its source (its nodes are the source's, translated).
    std::vector<ArcTable> tables;
    std::vector<Chain> chains(corners.size());
    std::vector<char> shared(corners.size(), 0), held(corners.size(), 0);
    std::vector<const PeriodicChain*> images(corners.size(), nullptr);
    std::vector<int> cells;
    for (size_t c = 0; c < corners.size(); ++c)
    {
      const int first = corners[c];
      const int last = corners[(c + 1) % corners.size()];
      const int count = ((last - first) % n + n) % n == 0 ? n : ((last - first) % n + n) % n;
      shared[c] = domain.Neighbour(static_cast<int>(l), first) >= 0;
      held[c] = domain.Held(static_cast<int>(l), first);
      images[c] = hasCorners ? domain.PeriodicImage(static_cast<int>(l), first) : nullptr;
      if (images[c] && images[c]->Image.Count != count)
      {
        throw InputError("a periodic chain does not run between two corners");
      }
      if (shared[c])
      {
        chains[c] = CanonicalChain(loop, first, count);
      }
      const Loop& points = images[c] ? images[c]->Source : (shared[c] ? chains[c].P : loop);
      const int from = images[c] || shared[c] ? 0 : first;
      tables.push_back(Tabulate(points, from, count, packingMetric));
      // Enough cells that no segment turns by more than MaxTurn along the curve, so that the chord
      // stays close to the curve (the conversion moves boundary midpoints onto the curve).
      const double turn = ChainTurn(points, from, count);
      const int byTurn = static_cast<int>(std::ceil(turn / maxTurn - 1e-9));
      // A closed interface gets its 3 nodes here, where both regions agree.
      const int least = shared[c] && count == n ? 3 : 1;
      cells.push_back(
        std::max({ least, byTurn, static_cast<int>(std::lround(tables.back().Length)) }));
    }
    int total = 0;
    for (int c : cells)
    {
      total += c;
    }
    while (total < 3)
    {
      // Give the extra cell to the chain with the longest cells, not to an interface's (the
      // region beyond would not know) or a periodic one's (its partner would not).
      int best = -1;
      for (size_t c = 0; c < cells.size(); ++c)
      {
        if (!held[c] &&
          (best < 0 || tables[c].Length / cells[c] > tables[best].Length / cells[best]))
        {
          best = static_cast<int>(c);
        }
      }
      if (best < 0)
      {
        throw InputError("a region bounded by interfaces or periodic boundaries only is too "
                         "small for the metric: its boundary takes " +
          std::to_string(total) + " cells, 3 are needed");
      }
      ++cells[best];
      ++total;
    }
    for (size_t c = 0; c < corners.size(); ++c)
    {
      BoundaryNode corner;
      corner.X = loop[corners[c]];
      corner.Loop = static_cast<int>(l);
      corner.Segment = corners[c];
      corner.T = 0.0;
      corner.Corner = hasCorners;
      out.LoopNodes[l].push_back(static_cast<int>(out.Nodes.size()));
      out.Nodes.push_back(corner);
      for (int k = 1; k < cells[c]; ++k)
      {
        out.LoopNodes[l].push_back(static_cast<int>(out.Nodes.size()));
        if (images[c])
        {
          out.Nodes.push_back(ImageNode(loop, *images[c], tables[c], cells[c], k));
          continue;
        }
        if (!shared[c])
        {
          out.Nodes.push_back(
            NodeAt(loop, static_cast<int>(l), tables[c], tables[c].Length * k / cells[c]));
          continue;
        }
        // On the canonical points, then back to the loop's segments.
        const Chain& chain = chains[c];
        const int j = chain.Reversed ? cells[c] - k : k;
        BoundaryNode node =
          NodeAt(chain.P, static_cast<int>(l), tables[c], tables[c].Length * j / cells[c]);
        ToLoopSegment(node, corners[c], static_cast<int>(chain.P.size()) - 1, chain.Reversed, n);
        out.Nodes.push_back(node);
      }
    }
  }
  return out;
}

double BoundaryMetricLength(const Domain& domain, const std::function<Metric(Vec2)>& packingMetric)
{
  double sum = 0.0;
  for (const Loop& loop : domain.GetLoops())
  {
    sum += Tabulate(loop, 0, static_cast<int>(loop.size()), packingMetric).Length;
  }
  return sum;
}
}
