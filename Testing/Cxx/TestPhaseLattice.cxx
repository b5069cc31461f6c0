// The phase lattice (aqmPhaseLattice.h): that its points lie on the lattice a field asks for where
// that lattice exists, whatever signs the field's axes come with; when it declines; and that it
// does not depend on the thread count.
#include "Core/aqmPhaseLattice.h"
#include "aqmTest.h"

#include "vtkSMPTools.h"

#include <cmath>

using namespace aqm;

namespace
{
/// Distance of x to the nearest integer.
double OffInteger(double x)
{
  return std::fabs(x - std::round(x));
}

/// Points that the packer would insert: each clear (unit L-infinity distance 0.8) of those kept.
std::vector<Vec2> Clear(const std::vector<Vec2>& points, const std::function<Frame(Vec2)>& frameAt)
{
  std::vector<Vec2> kept;
  for (const Vec2& p : points)
  {
    const Frame f = frameAt(p);
    bool clear = true;
    for (const Vec2& q : kept)
    {
      const Vec2 u = f.ToUnit(q - p);
      clear = clear && std::max(std::fabs(u.x), std::fabs(u.y)) >= 0.8;
    }
    if (clear)
    {
      kept.push_back(p);
    }
  }
  return kept;
}

/// A field whose lattice exists exactly: the long side along x with its length graded along x,
/// h1 = 0.2 (1 + x) on [0, 2] x [0, 1], h2 = 0.05, so that the lattice's columns are the integers
/// of U(x) = ln(1 + x) / 0.2 and its rows those of y / 0.05 (both up to a common shift). The
/// axes' signs flip on a checkerboard of 0.3-wide squares, as an eigen-decomposition's may.
void GradedField()
{
  const Domain square({ { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 0, 1 } } });
  auto frameAt = [](Vec2 p)
  {
    Frame f;
    f.h1 = 0.2 * (1.0 + p.x);
    f.h2 = 0.05;
    const bool flip =
      (static_cast<int>(std::floor(p.x / 0.3)) + static_cast<int>(std::floor(p.y / 0.3))) % 2;
    f.e1 = flip ? Vec2{ -1, 0 } : Vec2{ 1, 0 };
    f.e2 = flip ? Vec2{ 0, -1 } : Vec2{ 0, 1 };
    return f;
  };
  const PhaseLattice pl = ComputePhaseLattice(square, frameAt, PhaseLatticeOptions());
  AQM_CHECK(std::string(pl.Status) == "used" && pl.GridNodes > 0,
    "graded field: status " << pl.Status << ", " << pl.GridNodes << " grid nodes");
  const std::vector<Vec2> kept = Clear(pl.Points, frameAt);
  // About (ln 3 / 0.2) x 20 = 110 lattice points; those at least one cell from the sides, where
  // the phases are not bent by the boundary.
  // The lattice's shift from the point nearest the centre, where the boundary does not bend it.
  Vec2 ref = kept.front();
  for (const Vec2& p : kept)
  {
    ref = Norm(p - Vec2{ 1.0, 0.5 }) < Norm(ref - Vec2{ 1.0, 0.5 }) ? p : ref;
  }
  int inner = 0, onLattice = 0;
  const double u0 = std::log(1.0 + ref.x) / 0.2, v0 = ref.y / 0.05;
  for (const Vec2& p : kept)
  {
    if (p.x < 0.4 || p.x > 1.4 || p.y < 0.1 || p.y > 0.9)
    {
      continue;
    }
    ++inner;
    onLattice +=
      OffInteger(std::log(1.0 + p.x) / 0.2 - u0) < 0.1 && OffInteger(p.y / 0.05 - v0) < 0.1;
  }
  AQM_CHECK(kept.size() >= 100 && kept.size() <= 170, "graded field: " << kept.size() << " points");
  std::cout << "graded field: " << kept.size() << " points, " << onLattice << " of " << inner
            << " inner on the lattice\n";
  AQM_CHECK(inner > 20 && onLattice >= 0.9 * inner,
    "graded field: " << onLattice << " of " << inner
                     << " inner points within 0.1 of the lattice's columns and rows");
}

/// When it declines: an isotropic metric somewhere, a uniform metric, a grid beyond the limit.
void Declines()
{
  const Domain square({ { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } } });
  auto graded = [](double iso)
  {
    return [iso](Vec2 p)
    {
      Frame f;
      f.h2 = 0.05;
      f.h1 = p.x < iso ? 0.05 : 0.1 * (1.0 + p.x);
      return f;
    };
  };
  const PhaseLattice iso = ComputePhaseLattice(square, graded(0.2), PhaseLatticeOptions());
  AQM_CHECK(std::string(iso.Status) == "isotropic metric" && iso.Points.empty(),
    "isotropic on a strip: status " << iso.Status);
  auto uniform = [](Vec2)
  {
    Frame f;
    f.h1 = 0.2;
    f.h2 = 0.05;
    return f;
  };
  const PhaseLattice uni = ComputePhaseLattice(square, uniform, PhaseLatticeOptions());
  AQM_CHECK(std::string(uni.Status) == "uniform metric" && uni.Points.empty(),
    "uniform metric: status " << uni.Status);
  PhaseLatticeOptions small;
  small.MaxGridNodes = 100; // the bounding box's grid beyond 8 x 100 nodes
  const PhaseLattice big = ComputePhaseLattice(square, graded(-1.0), small);
  AQM_CHECK(std::string(big.Status) == "grid too large" && big.Points.empty(),
    "grid beyond the limit: status " << big.Status);
  // A disk fills 79% of its box: 961 nodes in the box, about 700 inside, for a limit of 600.
  Loop circle;
  for (int k = 0; k < 64; ++k)
  {
    const double a = 2.0 * M_PI * k / 64;
    circle.push_back({ 0.5 + 0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a) });
  }
  const Domain disk({ circle });
  small.MaxGridNodes = 600;
  const PhaseLattice inside = ComputePhaseLattice(disk, graded(-1.0), small);
  AQM_CHECK(std::string(inside.Status) == "grid too large" && inside.Points.empty(),
    "grid inside beyond the limit: status " << inside.Status);
  // Cells finer than the 48 x 48 samples see (they fall either side of x = 0.5, at 0.4896 and
  // 0.5104): a strip 0.018 wide of cells 0.005 across, on the grid's middle column.
  auto strip = [](Vec2 p)
  {
    Frame f;
    f.h1 = 0.1;
    f.h2 = std::fabs(p.x - 0.5) < 0.009 ? 0.005 : 0.05;
    return f;
  };
  const PhaseLattice fine = ComputePhaseLattice(square, strip, PhaseLatticeOptions());
  AQM_CHECK(std::string(fine.Status) == "cells finer than the grid" && fine.Points.empty(),
    "cells finer than the samples: status " << fine.Status);
}

/// A curved field (fig10's: the long side along the hyperbolas (x + 80)(y + 80) = c, scaled to a
/// disk of radius 1): the points the same for one thread and two (the two coordinates are solved
/// in parallel), and most of them with a neighbour one cell away along each axis.
void CurvedFieldAndThreads()
{
  Loop circle;
  for (int k = 0; k < 120; ++k)
  {
    const double a = 2.0 * M_PI * k / 120;
    circle.push_back({ std::cos(a), std::sin(a) });
  }
  const Domain disk({ circle });
  auto frameAt = [](Vec2 p)
  {
    Frame f;
    const Vec2 d{ p.y + 1.6, p.x + 1.6 };
    f.e2 = (1.0 / Norm(d)) * d;
    f.e1 = { f.e2.y, -f.e2.x };
    f.h2 = 0.05;
    f.h1 = 0.05 * (3.0 + p.x);
    return f;
  };
  vtkSMPTools::Initialize(1);
  const PhaseLattice one = ComputePhaseLattice(disk, frameAt, PhaseLatticeOptions());
  vtkSMPTools::Initialize(2);
  const PhaseLattice two = ComputePhaseLattice(disk, frameAt, PhaseLatticeOptions());
  bool same = one.Points.size() == two.Points.size() && !one.Points.empty();
  for (size_t k = 0; same && k < one.Points.size(); ++k)
  {
    same = one.Points[k].x == two.Points[k].x && one.Points[k].y == two.Points[k].y;
  }
  AQM_CHECK(same, "curved field: the points differ between one thread and two");
  const std::vector<Vec2> kept = Clear(one.Points, frameAt);
  int inner = 0, paired = 0;
  for (const Vec2& p : kept)
  {
    if (Norm(p) > 0.7)
    {
      continue;
    }
    ++inner;
    const Frame f = frameAt(p);
    bool along = false, across = false;
    for (const Vec2& q : kept)
    {
      const Vec2 u = f.ToUnit(q - p);
      along = along || (std::fabs(std::fabs(u.x) - 1.0) < 0.15 && std::fabs(u.y) < 0.15);
      across = across || (std::fabs(std::fabs(u.y) - 1.0) < 0.15 && std::fabs(u.x) < 0.15);
    }
    paired += along && across;
  }
  std::cout << "curved field: " << paired << " of " << inner << " inner points paired\n";
  AQM_CHECK(inner > 50 && paired >= 0.85 * inner,
    "curved field: " << paired << " of " << inner
                     << " inner points with a lattice neighbour along each axis");
}
}

int main()
{
  GradedField();
  Declines();
  CurvedFieldAndThreads();
  return aqmtest::Failures() == 0 ? 0 : 1;
}
