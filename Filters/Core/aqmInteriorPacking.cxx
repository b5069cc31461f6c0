#include "aqmInteriorPacking.h"

#include "aqmError.h"
#include "aqmPhaseLattice.h"
#include "aqmPointGrid.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <deque>
#include <random>
#include <sstream>

namespace aqm
{
namespace
{
// --- Constants of the force field and the dynamics (see the header for their meaning) ------------
/// The bubble-mesh cubic is used up to its rest length 1 only: with its attractive part (up to 1.5)
/// the nearest-neighbour median on the bundled cases was 0.85 to 0.90 instead of 0.96 to 1.0.
constexpr double AttractionEnd = 1.0;
constexpr double AttractionEnd4 = AttractionEnd * AttractionEnd * AttractionEnd * AttractionEnd;
/// Neighbour lists keep every node within this distance (the lattice pull's range, 1.5, plus a
/// skin), in the node's own units. The repulsion, on the harmonic mean of the distances in both
/// cells' units, reaches a node whose cells are r times smaller out to (1 + r) / 2 in those units:
/// the lists hold it up to r = 2.4 (a neighbour with cells more than 2.4 times larger than its
/// own feels i, i does not feel it); the bundled cases grade by at most 2 from one cell to the
/// next.
constexpr double ListRadius = 1.7;
constexpr double ListRadius4 = ListRadius * ListRadius * ListRadius * ListRadius;
constexpr int MaxNeighbours = 16;
/// Mass, damping and time step, in unit coordinates. With f'(1) = -1 per neighbour the lattice
/// stiffness along an axis is about 2, so c = 2.4 is slightly under critical (2 sqrt(2)) and
/// RK4 with dt = 0.6 is well inside its stability bound.
constexpr double Mass = 1.0;
constexpr double Damping = 2.4;
constexpr double TimeStep = 0.6;
/// A single step never moves a node more than this (unit coordinates).
constexpr double MaxStep = 0.25;
/// Population control thresholds (L^p distance, unit coordinates).
constexpr double RemoveDistance = 0.72;
constexpr double InsertClearance = 0.80;
/// A boundary node inserts (population control) only into space this clear: it fills what the
/// seed's lattice could not reach without starting, in every gap along the boundary, nodes off
/// that lattice (holes_reentrant, packing alignment median: 10.1 degrees with InsertClearance,
/// 7.5 with 1.0).
constexpr double BoundaryInsertClearance = 1.0;
/// Two nodes this far apart (or more) have a gap between them worth a node half way.
constexpr double GapDistance = 1.56;
constexpr int PopulationInterval = 5;
/// A population control that changes at most this share of the nodes counts as quiet.
constexpr double QuietChanges = 1e-3;
/// The final clean-up's thresholds and its relaxation steps.
constexpr double FinalRemoveDistance = 0.78;
constexpr double FinalInsertClearance = 0.9;
constexpr int FinalRelaxation = 20;
/// Population control stops after this share of the iteration budget, so the end is pure
/// relaxation.
constexpr double PopulationShare = 0.7;
constexpr double ConvergedMove = 4e-3;
/// The share of the free nodes whose move must be below ConvergedMove.
constexpr double MovePercentile = 0.99;
/// Quadtree leaves have a metric area at most this.
constexpr double QuadtreeSplitArea = 1.5;
/// A boundary node starts the initial lattice (a boundary layer's wall) where its metric's aspect
/// ratio is at least LayerAspect and its long axis within LayerAngle degrees of the wall.
constexpr double LayerAspect = 4.0;
constexpr double LayerAngle = 10.0;
/// Lattice force: stiffness, and the L-infinity range over which it fades out to zero.
constexpr double LatticeStiffness = 0.02;
constexpr double LatticeFade = 1.25;
constexpr double LatticeRange = 1.5;
/// No free node is inserted, nor kept at the end of the packing, closer than this to the input
/// boundary (its unit coordinates, L^4): the triangulation cannot recover a boundary segment
/// through a node. Seen when the boundary nodes along a side were too far apart (the boundary
/// packing under-resolved a size shrinking along a long segment, since fixed): the boundary nodes'
/// own insertions along the side put 25 nodes exactly on it in a wall-resolved layer, and meshing
/// stopped with "the boundary segment ... passes through node". Nodes next to the boundary cells
/// are about one unit from it.
constexpr double BoundaryClearance = 0.25;
/// Amplitude of the seeded jitter of the initial configuration (unit coordinates).
constexpr double Jitter = 0.02;

/// The four axis directions of a cell, in unit coordinates.
constexpr Vec2 Directions[4] = { { 1, 0 }, { 0, 1 }, { -1, 0 }, { 0, -1 } };

inline double Bubble(double w)
{
  return w >= AttractionEnd ? 0.0 : (1.25 * w - 2.375) * w * w + 1.125;
}

struct Node
{
  Vec2 X;
  Frame F;
  bool Fixed;
  int Kind;
};

/// Frame::ToUnit as a 2x2 matrix, for the inner loops (no division per neighbour).
struct UnitMap
{
  UnitMap() = default;
  explicit UnitMap(const Frame& f)
    : A(f.e1.x / f.h1)
    , B(f.e1.y / f.h1)
    , C(f.e2.x / f.h2)
    , D(f.e2.y / f.h2)
  {
  }
  Vec2 operator()(Vec2 d) const { return { A * d.x + B * d.y, C * d.x + D * d.y }; }
  double A = 0.0, B = 0.0, C = 0.0, D = 0.0;
};

/// Half extents of the physical box holding the unit square of half-width r in frame f.
inline Vec2 Extent(const Frame& f, double r)
{
  return { r * (f.h1 * std::fabs(f.e1.x) + f.h2 * std::fabs(f.e2.x)),
    r * (f.h1 * std::fabs(f.e1.y) + f.h2 * std::fabs(f.e2.y)) };
}

class Packer
{
public:
  Packer(const Domain& d, const std::function<Metric(Vec2)>& m, const PackingOptions& o)
    : Dom(d)
    , MetricAt(m)
    , Opt(o)
    , Random(static_cast<unsigned>(o.Seed))
  {
  }

  Frame FrameAt(Vec2 p) const { return Decompose(this->MetricAt(p)); }

  /// Appends an interior node at c, or throws InputError once the live nodes reach NodeCap: where
  /// the metric's sizes change far faster than the integral that predicted the count samples them
  /// (a tensor 1e10 times larger, sizes 1e5 times smaller, at one point of a loop, found by
  /// TestFuzzInputs), the insertion would go on filling that spot for as long as anyone waits.
  void AddInterior(Vec2 c, const Frame& f)
  {
    if (static_cast<double>(this->Nodes.size() - this->RemovedCount) >= this->NodeCap)
    {
      std::ostringstream msg;
      msg << "the packing exceeded " << std::llround(this->NodeCap)
          << " nodes, far more than the about " << std::llround(this->Predicted)
          << " that the metric's integral predicts: its sizes change far faster somewhere than "
             "the prediction sees (at the last node, cells of "
          << std::sqrt(f.h1 * f.h2) / this->TypicalSize
          << " times the typical size; look for outliers in the metric)";
      throw InputError(msg.str());
    }
    this->Nodes.push_back({ c, f, false, Interior });
  }

  void AddFixed(const BoundaryNode& b)
  {
    this->Nodes.push_back({ b.X, this->FrameAt(b.X), true, b.Corner ? Corner : Boundary });
    const Loop& l = this->Dom.GetLoops()[b.Loop];
    const Vec2 t = l[(b.Segment + 1) % l.size()] - l[b.Segment];
    this->WallTangents.push_back((1.0 / Norm(t)) * t);
  }

  /// Whether boundary node b lies in a boundary layer: its metric anisotropic (aspect ratio at
  /// least LayerAspect) with its long axis along the wall (within LayerAngle).
  bool InLayer(int b) const
  {
    const Node& n = this->Nodes[b];
    return n.Kind == Boundary && n.F.Aspect() >= LayerAspect &&
      std::fabs(Cross(n.F.e1, this->WallTangents[b])) <= std::sin(LayerAngle * M_PI / 180.0);
  }

  /// How the population control measures the distance between two nodes: in the frame of the
  /// candidate it inserts or of the node it tests for removal, each of its axes with the mean of
  /// both nodes' cell sizes along it (Pair), or with its own sizes (Own, the initial
  /// configuration's frontal insertion). Where the frames agree and the sizes grade in proportion
  /// (j's k times i's along both axes), Pair is the forces' measure, the harmonic mean of the L^p
  /// distances in both nodes' units (2 w / (1 + k) either way). j's size along an axis is the one
  /// of its own axes nearer to it: it jumps by the aspect ratio where two frames differ by 45
  /// degrees, which only a metric turning far faster than its cells can follow has between
  /// neighbours. Its extent along the axis instead, 1 / sqrt(e^T M_j e), would be short along a
  /// turning long axis and overfill as the harmonic mean below does.
  ///
  /// With Own, where the sizes grade fast a node inserted clear of its neighbours in its own units
  /// was, once the forces had moved it, closer than RemoveDistance in its own units to a neighbour
  /// whose cells are smaller, removed, and its gap filled again five steps later: on the thin band
  /// 25 to 45 nodes of 230 were removed and inserted in every population control, 2 to 6 cells
  /// from the band's core where its size grows 3.4 times over 10, and the packing never converged
  /// (its 200-step cap on every seed). Over eight seeds, Pair against Own (BenchmarkMesher's
  /// spread; fig10/fig11/holes_reentrant/shock_band; rect30 and the boundary layer, a uniform or
  /// a one-dimensional metric, the same): edges in the metric band 0.970/0.969/0.932/0.948 to
  /// 0.967/0.971/0.930/0.983, alignment median 1.13/1.03/2.21/1.77 to 1.1/1.0/2.2/0.8 degrees,
  /// 90th percentile 25.1/19.8/27.0/30.3 to 25.1/19.8/27.3/25.7, metric scaled Jacobian min
  /// 0.42/0.50/0.52/0.54 to 0.42/0.51/0.54/0.62, irregular vertices 4.87/6.61/6.69/5.79 to
  /// 4.9/6.5/6.8/4.2%, the band's elements over the metric area 0.951 to 1.000 and its packing
  /// about 72 steps instead of 198. The cylinder and the airfoil: the same within 0.4 degrees of
  /// alignment (the airfoil's 90th percentile 5.7 to 6.1) and 0.05 of the metric scaled
  /// Jacobian's minimum (the airfoil's 0.46 to 0.50).
  ///
  /// Measured and not kept: the harmonic mean of the distances in both nodes' own frames. The
  /// same on the band, but where the frames turn it overfills: at aspect ratio 40 and a turn of
  /// 0.2 radians per cell, a neighbour one unit along a node's long axis is 8 units away across
  /// the other's, so the population control saw gaps there and filled them (TestRandomInputs 300
  /// 1: elements over the metric area 1.73 instead of 1.14 on seed 209, 1.68 instead of 1.18 on
  /// seed 160, and on seed 115 1.33 instead of 0.91 with a quad of metric scaled Jacobian 1e-14).
  /// The smaller of the two distances lost the band's gain (irregular vertices 6.6%). The harmonic
  /// mean in the initial lattice too gave the band 4.7% irregular vertices, the others within their
  /// seed spread. With the harmonic mean, RemoveDistance 0.68 to 0.76 changed nothing on these
  /// cases, and InsertClearance 0.76 packed denser (irregular vertices 4.7/6.4/6.7/4.2%, elements
  /// over the metric area up to 1.05) but the cylinder's packing then inserted a few nodes every 5
  /// steps up to the population control's last step (0.60 s instead of 0.26 s).
  enum class Measure
  {
    Own,
    Pair
  };

  /// The distance of node j from p with frame f, by `measure`.
  double DistanceTo(Vec2 p, const Frame& f, int j, Measure measure) const
  {
    const Vec2 d = this->Nodes[j].X - p;
    if (measure == Measure::Own)
    {
      return SquareDistance(f.ToUnit(d));
    }
    // f's axes, each with the mean of both cells' sizes along it (j's axis nearer to it).
    const Frame& fj = this->Nodes[j].F;
    const bool same = std::fabs(Dot(f.e1, fj.e1)) >= M_SQRT1_2;
    Frame pair = f;
    pair.h1 = 0.5 * (f.h1 + (same ? fj.h1 : fj.h2));
    pair.h2 = 0.5 * (f.h2 + (same ? fj.h2 : fj.h1));
    return SquareDistance(pair.ToUnit(d));
  }

  /// Smallest distance, by `measure`, from p with frame f to a node (ignoring `self`); 1e300 if
  /// none near. Pair searches a box 1.5 times as wide, which holds every neighbour closer than a
  /// clearance T whose cells are up to 3 / T - 1 times larger (2.75 at InsertClearance, 2.33 at
  /// FinalInsertClearance, 2 at BoundaryInsertClearance; the bundled cases grade by at most 2
  /// from one cell to the next). Boxes of 2 here and 3 in the gap search below (which holds pair
  /// distances up to 1.8 for neighbours up to 1.22 times larger) changed 52 of the 300 random
  /// inputs' meshes, as many for the better as for the worse, and on the bundled cases one of
  /// fig11's eight seeds.
  double Clearance(Vec2 p, const Frame& f, int self = -1, Measure measure = Measure::Own) const
  {
    double best = 1e300;
    this->Grid.ForEachInBox(p, Extent(f, measure == Measure::Own ? 1.0 : 1.5),
      [&](int j)
      {
        if (j != self && this->Alive(j))
        {
          best = std::min(best, this->DistanceTo(p, f, j, measure));
        }
      });
    return best;
  }

  bool Alive(int j) const { return this->Removed.empty() || !this->Removed[j]; }

  /// Try to add a free node at unit offset `dir` from node i; returns its index or -1.
  int TryInsert(int i, Vec2 dir, double clearance = InsertClearance, Measure measure = Measure::Own)
  {
    const Node& n = this->Nodes[i];
    // Midpoint rule: the step uses the frame half way, which follows a graded field better.
    const Vec2 guess = n.X + n.F.FromUnit(dir);
    // An eigenvector's sign is arbitrary: a frame met on the way is turned to agree with n's, so
    // that the step keeps the direction it has in n's frame across a line where the sign flips.
    Frame mid = this->FrameAt(0.5 * (n.X + guess));
    if (Dot(mid.e1, n.F.e1) < 0.0)
    {
      mid.e1 = -1.0 * mid.e1;
      mid.e2 = -1.0 * mid.e2;
    }
    const Vec2 c = n.X + mid.FromUnit(dir);
    if (!this->Dom.Inside(c) || this->Dom.Crosses(n.X, c))
    {
      return -1;
    }
    // Clear of every node but i, which lies at unit distance in the frame half way (the packing's
    // forces measure a pair half in each node's units, aqmInteriorPacking.h). Measured in c's own
    // frame instead, i was closer wherever the frames turn or the sizes grade: at 5 degrees of
    // turning 0.996 in L^4, which refused every boundary insertion (clearance exactly 1) wherever
    // the frames turn along the boundary, and below InsertClearance for insertions outwards from
    // a thin band. On the band with its isotropic far field oriented (aqmCrossField.h) a tenth of
    // that far field was then left unfilled (elements over metric area 0.85, in band 0.93 over
    // eight seeds; 0.96 and 0.97 now). Measured on the other cases, over eight seeds: fig10,
    // rect30 and the boundary layer the same; fig11 metric SJ min 0.541 -> 0.520 (one seed 0.42),
    // alignment median 3.66 -> 3.91 deg, irregular vertices 7.11 -> 7.41%; holes median 8.74 ->
    // 8.97 deg, irregular 8.63 -> 8.67%.
    const Frame fc = this->FrameAt(c);
    if (this->Clearance(c, fc, i, measure) < clearance || this->OnBoundary(c, fc))
    {
      return -1;
    }
    const int id = static_cast<int>(this->Nodes.size());
    this->AddInterior(c, fc);
    if (!this->Removed.empty())
    {
      this->Removed.push_back(0);
    }
    this->Grid.Insert(id, c);
    return id;
  }

  /// Frontal insertion from the queue until it is empty.
  void Grow(std::deque<int>& queue)
  {
    static const Vec2 dirs[4] = { { 1, 0 }, { 0, 1 }, { -1, 0 }, { 0, -1 } };
    while (!queue.empty())
    {
      const int i = queue.front();
      queue.pop_front();
      for (const Vec2& d : dirs)
      {
        const int id = this->TryInsert(i, d);
        if (id >= 0)
        {
          queue.push_back(id);
        }
      }
    }
  }

  /// `phase`: the seed's lattice from the phase lattice (aqmPhaseLattice.h) where it applies.
  void InitialLattice(int nFixed, bool phase)
  {
    // Seed: among sample points inside, the one farthest (in its own unit coordinates, L^p) from
    // every boundary node.
    const Vec2 lo = this->Dom.GetLo(), hi = this->Dom.GetHi();
    constexpr int samples = 48;
    double bestClear = -1.0;
    Vec2 seed{};
    for (int j = 0; j < samples; ++j)
    {
      for (int i = 0; i < samples; ++i)
      {
        const Vec2 p{ lo.x + (i + 0.5) / samples * (hi.x - lo.x),
          lo.y + (j + 0.5) / samples * (hi.y - lo.y) };
        if (!this->Dom.Inside(p))
        {
          continue;
        }
        const Frame f = this->FrameAt(p);
        double c = 1e300;
        for (int b = 0; b < nFixed; ++b)
        {
          c = std::min(c, SquareDistance(f.ToUnit(this->Nodes[b].X - p)));
        }
        if (c > bestClear)
        {
          bestClear = c;
          seed = p;
        }
      }
    }
    // Boundary layers grow first, from their wall: where the metric is anisotropic along the wall
    // its nodes lie on one row of the lattice the metric asks for, so the rows grown from them
    // agree, and the columns start with the wall's count instead of the one the seed's lattice
    // brings from farther out (on the cylinder 122 columns 0.01 from the wall for the wall's 144:
    // 22 of them ended within 0.01 of it, in cells of aspect ratio 20). Measured: the boundary
    // layer's alignment 0.7 / 8.4 to 0.0 / 0.1 degrees, its metric scaled Jacobian min 0.75 to
    // 1.00, no irregular vertex; the cylinder's 0.6 / 17.8 to 0.2 / 4.3 degrees (docs/packing.md).
    // Growing from every wall was measured worse: lattices of the boundary's own frames that meet
    // the seed's with seams where the metric is at an angle to the wall (holes_reentrant: metric
    // scaled Jacobian minimum 0.63 to 0.35; fig10: irregular vertices 6.1 to 7.3%; rect30, aspect
    // 4 at 30 degrees to its sides: alignment median 2.9 to 4.9 degrees). The gaps left (along
    // the boundary, and parts the lattice cannot climb into across a steep size gradient) are
    // filled by the population control, which inserts from every node, the boundary ones
    // included.
    {
      std::deque<int> queue;
      for (int b = 0; b < nFixed; ++b)
      {
        if (this->InLayer(b))
        {
          queue.push_back(b);
        }
      }
      this->Grow(queue);
      // Not jittered: in cells of aspect ratio 2000 the jitter's 0.02 units across are 40 times
      // their height, and the relaxation does not bring such columns back straight (the
      // wall-resolved square's alignment p90 16.8 degrees with it, 0.7 without; 2.6 before the
      // layers grew from their walls). The seed then starts only if it is still clear (what the
      // layers' lattice left empty the population control fills).
      this->Unjittered = static_cast<int>(this->Nodes.size());
    }
    if (phase)
    {
      PhaseLatticeOptions po;
      po.Seed = static_cast<unsigned>(this->Opt.Seed);
      const PhaseLattice pl = ComputePhaseLattice(
        this->Dom, [this](Vec2 x) { return this->FrameAt(x); }, po);
      this->PhaseStatus = pl.Status;
      std::deque<int> queue;
      for (const Vec2& c : pl.Points)
      {
        if (!this->Dom.Inside(c))
        {
          continue;
        }
        const Frame fc = this->FrameAt(c);
        if (this->Clearance(c, fc) < InsertClearance || this->OnBoundary(c, fc))
        {
          continue;
        }
        const int id = static_cast<int>(this->Nodes.size());
        this->AddInterior(c, fc);
        this->Grid.Insert(id, c);
        queue.push_back(id);
      }
      if (queue.empty() && pl.GridNodes > 0)
      {
        this->PhaseStatus = "no point clear";
      }
      if (!queue.empty())
      {
        this->PhaseGridNodes = pl.GridNodes;
        // What the points left empty (near the phases' singularities, where no grid node
        // proposes one) fills from them, on their lattice.
        this->Grow(queue);
        return;
      }
    }
    if (bestClear >= InsertClearance &&
      this->Clearance(seed, this->FrameAt(seed)) >= InsertClearance)
    {
      std::deque<int> queue;
      this->AddInterior(seed, this->FrameAt(seed));
      this->Grid.Insert(static_cast<int>(this->Nodes.size()) - 1, seed);
      queue.push_back(static_cast<int>(this->Nodes.size()) - 1);
      this->Grow(queue);
    }
  }

  void InitialQuadtree()
  {
    const Vec2 lo = this->Dom.GetLo(), hi = this->Dom.GetHi();
    const double side = std::max(hi.x - lo.x, hi.y - lo.y);
    struct Box
    {
      Vec2 Lo;
      double S;
    };
    std::vector<Box> stack{ { lo, side } };
    while (!stack.empty())
    {
      const Box b = stack.back();
      stack.pop_back();
      const Vec2 c{ b.Lo.x + 0.5 * b.S, b.Lo.y + 0.5 * b.S };
      const Frame f = this->FrameAt(c);
      if (b.S * b.S / (f.h1 * f.h2) > QuadtreeSplitArea && b.S > 1e-9 * side)
      {
        const double h = 0.5 * b.S;
        for (int k = 3; k >= 0; --k)
        {
          stack.push_back({ { b.Lo.x + (k % 2) * h, b.Lo.y + (k / 2) * h }, h });
        }
        continue;
      }
      if (c.x > hi.x || c.y > hi.y || !this->Dom.Inside(c))
      {
        continue;
      }
      // The grid holds only the fixed nodes at this point: keep leaves clear of the boundary.
      if (this->Clearance(c, f) < RemoveDistance)
      {
        continue;
      }
      this->AddInterior(c, f);
    }
  }

  void ApplyJitter()
  {
    std::uniform_real_distribution<double> u(-Jitter, Jitter);
    for (size_t i = static_cast<size_t>(this->Unjittered); i < this->Nodes.size(); ++i)
    {
      Node& n = this->Nodes[i];
      if (!n.Fixed)
      {
        const Vec2 d = n.F.FromUnit({ u(this->Random), u(this->Random) });
        if (this->Dom.Inside(n.X + d))
        {
          n.X = n.X + d;
        }
      }
    }
  }

  /// Orders the free nodes along a Z-order curve of the bins, so that neighbours are close in
  /// memory (the force loop then reads cached positions). Fixed nodes keep their indices.
  void SortFreeNodes(int nFixed)
  {
    auto spread = [](uint32_t v)
    {
      uint64_t x = v & 0xffffu;
      x = (x | (x << 8)) & 0x00ff00ffu;
      x = (x | (x << 4)) & 0x0f0f0f0fu;
      x = (x | (x << 2)) & 0x33333333u;
      x = (x | (x << 1)) & 0x55555555u;
      return x;
    };
    std::vector<std::pair<uint64_t, int>> keys;
    for (int i = nFixed; i < static_cast<int>(this->Nodes.size()); ++i)
    {
      const Vec2 x = this->Nodes[i].X;
      const uint64_t key = spread(static_cast<uint32_t>(this->Grid.BinX(x.x))) |
        (spread(static_cast<uint32_t>(this->Grid.BinY(x.y))) << 1);
      keys.emplace_back(key, i);
    }
    std::sort(keys.begin(), keys.end());
    std::vector<Node> sorted(this->Nodes.begin(), this->Nodes.begin() + nFixed);
    for (const auto& k : keys)
    {
      sorted.push_back(this->Nodes[k.second]);
    }
    this->Nodes.swap(sorted);
    this->ListsValid = false;
  }

  void RebuildGrid()
  {
    this->Grid.Reset(this->Dom.GetLo(), this->Dom.GetHi(), this->BinSize);
    for (size_t i = 0; i < this->Nodes.size(); ++i)
    {
      this->Grid.Insert(static_cast<int>(i), this->Nodes[i].X);
    }
  }

  /// Frames at the nodes and neighbour lists; rebuilt only when some node has moved by more than
  /// half the lists' skin since they were built (or the population changed).
  void UpdateFramesAndNeighbours()
  {
    const int n = static_cast<int>(this->Nodes.size());
    if (this->ListsValid && static_cast<int>(this->BuiltAt.size()) == n)
    {
      double moved = 0.0;
      for (int i = 0; i < n; ++i)
      {
        const Vec2 u = this->Nodes[i].F.ToUnit(this->Nodes[i].X - this->BuiltAt[i]);
        moved = std::max(moved, std::max(std::fabs(u.x), std::fabs(u.y)));
      }
      if (moved < 0.5 * (ListRadius - LatticeRange))
      {
        return;
      }
    }
    this->ListsValid = true;
    ++this->Rebuilds;
    this->BuiltAt.resize(n);
    for (int i = 0; i < n; ++i)
    {
      this->BuiltAt[i] = this->Nodes[i].X;
    }
    this->Neighbours.assign(static_cast<size_t>(n) * MaxNeighbours, -1);
    vtkSMPTools::For(0, n,
      [&](vtkIdType b, vtkIdType e)
      {
        std::vector<std::pair<double, int>> cand;
        for (vtkIdType i = b; i < e; ++i)
        {
          Node& node = this->Nodes[i];
          if (node.Fixed)
          {
            continue;
          }
          node.F = this->FrameAt(node.X);
          const UnitMap q(node.F);
          cand.clear();
          this->Grid.ForEachInBox(node.X, Extent(node.F, ListRadius),
            [&](int j)
            {
              if (j != i)
              {
                const Vec2 u = q(this->Nodes[j].X - node.X);
                const double a2 = u.x * u.x, b2 = u.y * u.y;
                const double s = a2 * a2 + b2 * b2; // w^4
                if (s < ListRadius4)
                {
                  cand.emplace_back(s, j);
                }
              }
            });
          if (cand.size() > MaxNeighbours)
          {
            std::nth_element(cand.begin(), cand.begin() + MaxNeighbours, cand.end());
            cand.resize(MaxNeighbours);
          }
          std::sort(cand.begin(), cand.end(),
            [](const auto& p, const auto& q) { return p.second < q.second; });
          for (size_t k = 0; k < cand.size(); ++k)
          {
            this->Neighbours[static_cast<size_t>(i) * MaxNeighbours + k] = cand[k].second;
          }
        }
      });
    // Every node's unit map, for the forces' distance in the neighbour's units.
    this->Maps.resize(n);
    vtkSMPTools::For(0, n,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          this->Maps[i] = UnitMap(this->Nodes[i].F);
        }
      });
  }

  /// Force on free node i with positions p (physical units: unit-space force mapped back).
  Vec2 Force(int i, const std::vector<Vec2>& p) const
  {
    const Frame& f = this->Nodes[i].F;
    const UnitMap& q = this->Maps[i]; // UnitMap(f), built with the neighbour lists
    const bool lattice = this->Opt.Force == ForceModel::Lattice;
    Vec2 sum{ 0.0, 0.0 };
    const int* nb = &this->Neighbours[static_cast<size_t>(i) * MaxNeighbours];
    for (int k = 0; k < MaxNeighbours && nb[k] >= 0; ++k)
    {
      const Vec2 d = p[i] - p[nb[k]];
      const Vec2 u{ q.A * d.x + q.B * d.y, q.C * d.x + q.D * d.y };
      if (lattice)
      {
        // The nearest of the eight lattice sites around j pulls i towards it.
        const double m = std::max(std::fabs(u.x), std::fabs(u.y));
        if (m >= LatticeRange)
        {
          continue;
        }
        const Vec2 site{ u.x > 0.5 ? 1.0 : (u.x < -0.5 ? -1.0 : 0.0),
          u.y > 0.5 ? 1.0 : (u.y < -0.5 ? -1.0 : 0.0) };
        if (site.x != 0.0 || site.y != 0.0)
        {
          const double weight =
            m < LatticeFade ? 1.0 : (LatticeRange - m) / (LatticeRange - LatticeFade);
          // Only the part across the site's direction: it aligns the lattice with the frame and
          // leaves the spacing to the repulsion (sizes vary, so the ideal distance is not 1).
          const double n2 = Dot(site, site);
          const Vec2 pull = site - u;
          const Vec2 across = pull - (Dot(pull, site) / n2) * site;
          sum = sum + (LatticeStiffness * weight) * across;
        }
      }
      // The bubble repulsion keeps cells apart (in both models).
      const double a2 = u.x * u.x, b2 = u.y * u.y;
      const double s = a2 * a2 + b2 * b2; // w^4
      if (s <= 0.0)
      {
        continue;
      }
      // The distance in both cells' units: as the bubble mesh's rest length is the sum of both
      // radii, the rest distance here is the mean of both cells' extents along the direction, so
      // w is the harmonic mean of the distances in i's and in j's units (aqmInteriorPacking.h).
      const UnitMap& qj = this->Maps[nb[k]];
      const Vec2 uj{ qj.A * d.x + qj.B * d.y, qj.C * d.x + qj.D * d.y };
      const double c2 = uj.x * uj.x, e2 = uj.y * uj.y;
      const double t = c2 * c2 + e2 * e2; // wj^4
      if (s >= AttractionEnd4 && t >= AttractionEnd4)
      {
        continue; // both distances at rest length or beyond: so is their harmonic mean
      }
      const double wi = std::sqrt(std::sqrt(s)), wj = std::sqrt(std::sqrt(t));
      const double w = 2.0 * wi * wj / (wi + wj);
      if (w >= AttractionEnd)
      {
        continue;
      }
      const double mag = Bubble(w);
      // Along i's own L^4 gradient, grad_u wi = (u1^3, u2^3) / wi^3, with the magnitude of the
      // harmonic mean (the direction of j's gradient, mapped to i's units, differs only where the
      // frames differ, and little there).
      const double inv = mag * wi / s;
      sum.x += inv * a2 * u.x;
      sum.y += inv * b2 * u.y;
    }
    return f.FromUnit(sum);
  }

  /// One RK4 step of m x'' + c x' = f for the free nodes; returns the largest unit move.
  double Step()
  {
    const int n = static_cast<int>(this->Nodes.size());
    // Work arrays kept between steps (no allocation in the loop).
    std::vector<Vec2>&x0 = this->X0, &xs = this->Xs, &dx = this->Dx, &dv = this->Dv, &vs = this->Vs;
    std::vector<Vec2>&next = this->NextX, &nextV = this->NextV;
    x0.resize(n);
    xs.resize(n);
    next.resize(n);
    nextV.assign(n, Vec2{ 0.0, 0.0 });
    dx.assign(n, Vec2{ 0.0, 0.0 });
    dv.assign(n, Vec2{ 0.0, 0.0 });
    for (int i = 0; i < n; ++i)
    {
      x0[i] = xs[i] = this->Nodes[i].X;
    }
    this->Velocity.resize(n, Vec2{ 0.0, 0.0 });
    std::vector<Vec2>& v0 = this->Velocity;
    vs = v0;
    const double w[4] = { 1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6 };
    const double h[4] = { 0.5, 0.5, 1.0, 0.0 };
    for (int stage = 0; stage < 4; ++stage)
    {
      vtkSMPTools::For(0, n,
        [&](vtkIdType b, vtkIdType e)
        {
          for (vtkIdType i = b; i < e; ++i)
          {
            if (this->Nodes[i].Fixed)
            {
              next[i] = x0[i];
              continue;
            }
            // Velocity is kept in unit-free physical units; the force is in physical units already.
            const Vec2 kx = vs[i];
            const Vec2 kv = (1.0 / Mass) * (this->Force(static_cast<int>(i), xs) - Damping * vs[i]);
            dx[i] = dx[i] + (w[stage] * TimeStep) * kx;
            dv[i] = dv[i] + (w[stage] * TimeStep) * kv;
            next[i] = x0[i] + (h[stage] * TimeStep) * kx;
            nextV[i] = v0[i] + (h[stage] * TimeStep) * kv;
          }
        });
      xs.swap(next);
      vs.swap(nextV);
    }
    std::vector<double> moves(n, 0.0);
    vtkSMPTools::For(0, n,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          Node& node = this->Nodes[i];
          if (node.Fixed)
          {
            continue;
          }
          Vec2 d = dx[i];
          Vec2 u = node.F.ToUnit(d);
          const double len = std::max(std::fabs(u.x), std::fabs(u.y));
          if (len > MaxStep)
          {
            d = (MaxStep / len) * d;
            u = (MaxStep / len) * u;
          }
          const Vec2 target = x0[i] + d;
          if (!this->Dom.Inside(target) || this->Dom.Crosses(x0[i], target))
          {
            v0[i] = { 0.0, 0.0 };
            continue;
          }
          node.X = target;
          v0[i] = v0[i] + dv[i];
          moves[i] = std::max(std::fabs(u.x), std::fabs(u.y));
        }
      });
    // A few nodes at defects never settle; the step's move is the 99th percentile.
    if (moves.empty())
    {
      return 0.0;
    }
    const size_t k = static_cast<size_t>(MovePercentile * (moves.size() - 1));
    std::nth_element(moves.begin(), moves.begin() + k, moves.end());
    return moves[k];
  }

  /// Adaptive population control; returns the number of nodes removed plus added.
  int ControlPopulation(
    double removeDistance = RemoveDistance, double insertClearance = InsertClearance)
  {
    // The pre-check reads the neighbour lists: make sure they describe the current nodes (a
    // previous population control may have renumbered them).
    this->UpdateFramesAndNeighbours();
    const int n = static_cast<int>(this->Nodes.size());
    this->Removed.assign(n, 0);
    this->RemovedCount = 0;
    int changes = 0;
    // In parallel, from the neighbour lists: for every free node, its overlapping partners (earlier
    // or fixed nodes), which of its four axis sites are already taken, and whether a node lies
    // across a gap. The sequential passes below then only test what may change something.
    constexpr unsigned char GapBit = 16;
    std::vector<unsigned char> flags(n, 0);
    std::vector<int> partner(n, -1);
    vtkSMPTools::For(0, n,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          const Node& node = this->Nodes[i];
          if (node.Fixed)
          {
            continue;
          }
          const int* nb = &this->Neighbours[static_cast<size_t>(i) * MaxNeighbours];
          for (int k = 0; k < MaxNeighbours && nb[k] >= 0; ++k)
          {
            const int j = nb[k];
            const Vec2 u = node.F.ToUnit(this->Nodes[j].X - node.X);
            const double w = this->DistanceTo(node.X, node.F, j, Measure::Pair);
            if (w < removeDistance && (j < i || this->Nodes[j].Fixed) && partner[i] < 0)
            {
              partner[i] = j;
            }
            if (w > GapDistance)
            {
              flags[i] |= GapBit;
            }
            for (int d = 0; d < 4; ++d)
            {
              if (std::max(std::fabs(u.x - Directions[d].x), std::fabs(u.y - Directions[d].y)) <
                0.5)
              {
                flags[i] |= static_cast<unsigned char>(1u << d);
              }
            }
          }
        }
      });
    // Overlaps: remove a free node too close to an earlier or a fixed one still present.
    for (int i = 0; i < n; ++i)
    {
      const Node& node = this->Nodes[i];
      if (node.Fixed || partner[i] < 0)
      {
        continue;
      }
      bool overlap = false;
      const int* nb = &this->Neighbours[static_cast<size_t>(i) * MaxNeighbours];
      for (int k = 0; k < MaxNeighbours && nb[k] >= 0 && !overlap; ++k)
      {
        const int j = nb[k];
        overlap = !this->Removed[j] && (j < i || this->Nodes[j].Fixed) &&
          this->DistanceTo(node.X, node.F, j, Measure::Pair) < removeDistance;
      }
      if (overlap)
      {
        this->Removed[i] = 1;
        ++this->RemovedCount;
        ++changes;
      }
    }
    // Gaps: candidates along the axes of every node, and half way to a node across a gap (one too
    // narrow for a candidate at distance 1 but wider than GapDistance).
    std::vector<int> across;
    for (int i = 0; i < n; ++i)
    {
      if (this->Removed[i])
      {
        continue;
      }
      const bool fixed = this->Nodes[i].Fixed;
      for (int d = 0; d < 4; ++d)
      {
        if ((fixed || !(flags[i] & (1u << d))) &&
          this->TryInsert(i, Directions[d],
            fixed ? std::max(insertClearance, BoundaryInsertClearance) : insertClearance,
            Measure::Pair) >= 0)
        {
          ++changes;
        }
      }
      if (!fixed && !(flags[i] & GapBit))
      {
        continue;
      }
      // A copy: the insertions below grow Nodes, which may move it (a reference held here read
      // freed memory after the first insertion that reallocated: a crash on a 24-gon hole in a
      // wall-resolved layer).
      const Node node = this->Nodes[i];
      across.clear();
      this->Grid.ForEachInBox(node.X, Extent(node.F, 2.0),
        [&](int j)
        {
          if (j < n && j != i && this->Alive(j))
          {
            const double w = this->DistanceTo(node.X, node.F, j, Measure::Pair);
            if (w > GapDistance && w < 2.0 * insertClearance + 0.2)
            {
              across.push_back(j);
            }
          }
        });
      // The insertions below depend on this order; every other query's result is a set or a
      // minimum. The order is the one a uniform grid visits them in (bins row-major, the later
      // inserted first), which the grid's subdivision of crowded bins does not change.
      std::sort(across.begin(), across.end(),
        [&](int a, int b)
        {
          const size_t ba = this->Grid.BinOf(a), bb = this->Grid.BinOf(b);
          return ba != bb ? ba < bb : a > b;
        });
      for (int j : across)
      {
        const Vec2 c = 0.5 * (node.X + this->Nodes[j].X);
        if (this->Dom.Inside(c) && !this->Dom.Crosses(node.X, c))
        {
          const Frame fc = this->FrameAt(c);
          if (this->Clearance(c, fc, -1, Measure::Pair) >= insertClearance &&
            !this->OnBoundary(c, fc))
          {
            const int id = static_cast<int>(this->Nodes.size());
            this->AddInterior(c, fc);
            this->Removed.push_back(0);
            this->Grid.Insert(id, c);
            ++changes;
          }
        }
      }
    }
    this->Compact();
    return changes;
  }

  /// Whether p, with frame f, is within BoundaryClearance of the input boundary (its units, L^4),
  /// measured to the boundary point nearest in physical distance (near a corner of anisotropic
  /// cells another point may be nearer in units; a node on the boundary is always caught). The
  /// search radius holds the L^4 ball: 2^(1/4) < 1.2 times its radius in units.
  bool OnBoundary(Vec2 p, const Frame& f) const
  {
    const Domain::BoundaryPoint q =
      this->Dom.Nearest(p, 1.2 * BoundaryClearance * std::max(f.h1, f.h2), false);
    if (q.Loop < 0)
    {
      return false;
    }
    const Loop& loop = this->Dom.GetLoops()[q.Loop];
    const Vec2 a = loop[q.Index], c = loop[(q.Index + 1) % loop.size()];
    return SquareDistance(f.ToUnit(p - (a + q.T * (c - a)))) < BoundaryClearance;
  }

  /// Removes the free nodes within BoundaryClearance of the input boundary.
  void RemoveNodesOnBoundary()
  {
    const int n = static_cast<int>(this->Nodes.size());
    this->Removed.assign(n, 0);
    vtkSMPTools::For(0, n,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          const Node& node = this->Nodes[i];
          if (node.Fixed)
          {
            continue;
          }
          this->Removed[i] = this->OnBoundary(node.X, this->FrameAt(node.X));
        }
      });
    if (std::find(this->Removed.begin(), this->Removed.end(), 1) != this->Removed.end())
    {
      this->Compact();
    }
    else
    {
      this->Removed.clear();
    }
  }

  void Compact()
  {
    size_t k = 0;
    this->Velocity.resize(this->Nodes.size(), Vec2{ 0.0, 0.0 });
    for (size_t i = 0; i < this->Nodes.size(); ++i)
    {
      if (!this->Removed[i])
      {
        this->Nodes[k] = this->Nodes[i];
        this->Velocity[k] = this->Velocity[i];
        ++k;
      }
    }
    this->Nodes.resize(k);
    this->Velocity.resize(k);
    this->ListsValid = false;
    this->Removed.clear();
    this->RemovedCount = 0;
    this->RebuildGrid();
  }

  const Domain& Dom;
  const std::function<Metric(Vec2)>& MetricAt;
  const PackingOptions& Opt;
  std::mt19937 Random;
  std::vector<Node> Nodes;
  std::vector<Vec2> WallTangents; // per boundary node (they come first), its segment's direction
  int Unjittered = 0;             ///< nodes before this index keep their places (the layers')
  int PhaseGridNodes = 0;         ///< the phase lattice's grid nodes (0: not used)
  const char* PhaseStatus = "not asked for";
  std::vector<Vec2> Velocity;
  std::vector<char> Removed;
  std::vector<int> Neighbours;
  std::vector<UnitMap> Maps; ///< UnitMap of each node's frame, with the neighbour lists
  std::vector<Vec2> BuiltAt;
  bool ListsValid = false;
  int Rebuilds = 0;
  std::vector<Vec2> X0, Xs, Dx, Dv, Vs, NextX, NextV;
  PointGrid Grid;
  double BinSize = 1.0;
  double NodeCap = 1e300;   ///< AddInterior throws past this many live nodes
  size_t RemovedCount = 0;  ///< nodes flagged in Removed, not yet compacted away
  double Predicted = 0.0;   ///< nodes the metric's integral predicts, for its message
  double TypicalSize = 1.0; ///< for its message: sqrt(area / predicted count)
};
}

PackedNodes PackInterior(const Domain& domain, const std::function<Metric(Vec2)>& packingMetric,
  const BoundaryPacking& boundary, const PackingOptions& options)
{
  Packer p(domain, packingMetric, options);
  for (const BoundaryNode& b : boundary.Nodes)
  {
    p.AddFixed(b);
  }
  const int nFixed = static_cast<int>(p.Nodes.size());
  auto progress = [&](double f)
  {
    if (options.Progress && !options.Progress(f))
    {
      throw Aborted();
    }
  };

  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t0)
  { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  PackedNodes out;
  auto t0 = Clock::now();

  // Bins of the point grid: about two nodes per bin, from the metric area.
  const double expected =
    domain.Integrate([&](Vec2 x) { return std::sqrt(std::max(0.0, packingMetric(x).Det())); });
  {
    const Vec2 lo = domain.GetLo(), hi = domain.GetHi();
    p.BinSize = std::sqrt(2.0 * (hi.x - lo.x) * (hi.y - lo.y) / std::max(1.0, expected + nFixed));
  }
  // Final packings hold 0.9 to 1.1 times the prediction (docs/packing.md, nodes / predicted); the
  // quadtree start 0.67 to 2.67 times (its leaves end with S^2 / (h1 h2) in [0.375, 1.5]), and
  // the population control moves from there. Three times the prediction, and 1000 nodes past it,
  // during the start, then also 1.5 times the start's count, is a metric the prediction does not
  // see.
  p.Predicted = expected + nFixed;
  p.NodeCap = std::max(3.0 * p.Predicted, p.Predicted + 1000.0);
  p.TypicalSize = std::sqrt(domain.GetArea() / std::max(1.0, expected));
  p.RebuildGrid();
  if (options.Initial != InitialConfiguration::Quadtree)
  {
    p.InitialLattice(nFixed, options.Initial == InitialConfiguration::Phase);
  }
  else
  {
    p.InitialQuadtree();
  }
  p.ApplyJitter();
  p.SortFreeNodes(nFixed);
  p.RebuildGrid();
  p.NodeCap = std::max(p.NodeCap, 1.5 * static_cast<double>(p.Nodes.size()));
  out.InitialCount = static_cast<int>(p.Nodes.size()) - nFixed;
  out.PhaseGridNodes = p.PhaseGridNodes;
  out.PhaseStatus = p.PhaseStatus;
  out.InitialSeconds = since(t0);
  progress(0.05);

  // The dynamic simulation with adaptive population control.
  const int popUntil = static_cast<int>(PopulationShare * options.MaximumIterations);
  int quietPopulation = 0;
  int it = 0;
  double move = 0.0;
  for (; it < options.MaximumIterations; ++it)
  {
    t0 = Clock::now();
    p.UpdateFramesAndNeighbours();
    move = p.Step();
    p.RebuildGrid();
    out.DynamicsSeconds += since(t0);
    bool populationStable = quietPopulation > 0 || it >= popUntil;
    if ((it + 1) % PopulationInterval == 0 && it < popUntil)
    {
      t0 = Clock::now();
      const int changes = p.ControlPopulation();
      const bool quiet = changes <= QuietChanges * static_cast<double>(p.Nodes.size());
      quietPopulation = quiet ? quietPopulation + 1 : 0;
      populationStable = quiet;
      out.PopulationSeconds += since(t0);
    }
    if (move < ConvergedMove && populationStable)
    {
      ++it;
      break;
    }
    progress(0.05 + 0.9 * (it + 1) / std::max(1, options.MaximumIterations));
  }
  // Final clean-up: remove the nodes still overlapping a neighbour, fill only the clear gaps, and
  // relax once more without population control.
  t0 = Clock::now();
  if (options.MaximumIterations > 0)
  {
    p.ControlPopulation(FinalRemoveDistance, FinalInsertClearance);
    for (int k = 0; k < FinalRelaxation; ++k, ++it)
    {
      p.UpdateFramesAndNeighbours();
      move = p.Step();
      p.RebuildGrid();
      if (move < ConvergedMove)
      {
        ++it;
        break;
      }
    }
  }
  p.RemoveNodesOnBoundary();
  out.FinalSeconds = since(t0);
  out.Iterations = it;
  out.LastMove = move;
  for (const auto& n : p.Nodes)
  {
    out.X.push_back(n.X);
    out.Frames.push_back(n.Fixed ? n.F : p.FrameAt(n.X));
    out.Kind.push_back(n.Kind);
  }
  return out;
}
}
