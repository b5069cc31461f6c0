// A 2x2 symmetric positive definite metric tensor and the operations the mesher needs on it.
//
// Convention (MMG, BAMG, Gmsh): M = sum_i e_i e_i^T / h_i^2, with h_i the desired edge length along
// the unit eigenvector e_i. The metric length of a vector v is sqrt(v^T M v); a perfect edge has 1.
#ifndef aqmMetric_h
#define aqmMetric_h

#include <algorithm>
#include <array>
#include <cmath>

namespace aqm
{
struct Vec2
{
  double x = 0.0;
  double y = 0.0;
};
inline Vec2 operator+(Vec2 a, Vec2 b)
{
  return { a.x + b.x, a.y + b.y };
}
inline Vec2 operator-(Vec2 a, Vec2 b)
{
  return { a.x - b.x, a.y - b.y };
}
inline Vec2 operator*(double s, Vec2 a)
{
  return { s * a.x, s * a.y };
}
inline double Dot(Vec2 a, Vec2 b)
{
  return a.x * b.x + a.y * b.y;
}
inline double Cross(Vec2 a, Vec2 b)
{
  return a.x * b.y - a.y * b.x;
}
inline double Norm(Vec2 a)
{
  return std::sqrt(Dot(a, a));
}

/// Absolute turning angle (radians, in [0, pi]) from direction u to direction v: at a polyline
/// vertex, u the incoming and v the outgoing segment.
inline double TurningAngle(Vec2 u, Vec2 v)
{
  return std::fabs(std::atan2(Cross(u, v), Dot(u, v)));
}

/// Euclidean distance from p to the segment a-b.
inline double DistanceToSegment(Vec2 p, Vec2 a, Vec2 b)
{
  const Vec2 d = b - a;
  const double l2 = Dot(d, d);
  const double t = l2 > 0.0 ? std::min(1.0, std::max(0.0, Dot(p - a, d) / l2)) : 0.0;
  return Norm(p - (a + t * d));
}

/// The smallest sine of the corners of the counter-clockwise polygon x[0..n-1], n <= 4 (negative
/// at a reflex corner; -1 when an edge has zero length): the scaled Jacobian's core. Each side's
/// length once (the smoothing's hottest function).
inline double MinCornerSine(const Vec2* x, int n)
{
  double length[4];
  for (int j = 0; j < n; ++j)
  {
    length[j] = Norm(x[j + 1 < n ? j + 1 : 0] - x[j]);
    if (length[j] == 0.0)
    {
      return -1.0;
    }
  }
  double q = 1.0;
  for (int j = 0, p = n - 1; j < n; p = j++)
  {
    // Counter-clockwise corner j: b turns to a counter-clockwise, Cross(b, a) > 0.
    const Vec2 a = x[p] - x[j], b = x[j + 1 < n ? j + 1 : 0] - x[j];
    q = std::min(q, Cross(b, a) / (length[p] * length[j]));
  }
  return q;
}

/// Symmetric 2x2 matrix [[xx, xy], [xy, yy]].
struct Metric
{
  double xx = 1.0;
  double xy = 0.0;
  double yy = 1.0;

  double Det() const { return xx * yy - xy * xy; }
  /// Metric length squared of v.
  double Length2(Vec2 v) const { return xx * v.x * v.x + 2.0 * xy * v.x * v.y + yy * v.y * v.y; }
  double Length(Vec2 v) const { return std::sqrt(Length2(v)); }
  Metric operator*(double s) const { return { s * xx, s * xy, s * yy }; }
  Metric operator+(const Metric& o) const { return { xx + o.xx, xy + o.xy, yy + o.yy }; }
  /// True when finite, symmetric by construction, and positive definite.
  bool IsSPD() const;
};

/// Principal frame of a metric: unit eigenvectors e1 (long side, the larger size h1) and e2 = e1
/// rotated by +90 degrees, with sizes h1 >= h2 > 0 (h_i = 1 / sqrt(lambda_i)).
struct Frame
{
  Vec2 e1{ 1.0, 0.0 };
  Vec2 e2{ 0.0, 1.0 };
  double h1 = 1.0;
  double h2 = 1.0;

  /// Components of v in the frame, in units of the sizes: (v.e1/h1, v.e2/h2).
  Vec2 ToUnit(Vec2 v) const { return { Dot(v, e1) / h1, Dot(v, e2) / h2 }; }
  /// Inverse of ToUnit.
  Vec2 FromUnit(Vec2 u) const { return (u.x * h1) * e1 + (u.y * h2) * e2; }
  double Aspect() const { return h1 / h2; }
  /// No principal axes: the sizes agree to IsotropyTolerance (every direction is an eigenvector;
  /// the decomposition's e1 is then an artefact of rounding).
  bool Isotropic() const;
};

/// Relative difference of the two sizes up to which a metric counts as isotropic: far above the
/// rounding of a composed or interpolated isotropic tensor (1e-15), far below any anisotropy a
/// user asks for.
constexpr double IsotropyTolerance = 1e-6;
inline bool Frame::Isotropic() const
{
  return this->h1 <= this->h2 * (1.0 + IsotropyTolerance);
}

/// The packing's distance of unit coordinates u (Frame::ToUnit): their L^4 norm, whose level sets
/// are rounded squares (Levy and Liu's L^p "square bubbles"; diagonal neighbours at 2^(1/4)), at a
/// cost of two square roots. The forces measure with it (aqmInteriorPacking.h), and the boundary's
/// cells are spaced by it (aqmBoundaryPacking.h), so that both ask for the same lattice.
inline double SquareDistance(Vec2 u)
{
  const double a2 = u.x * u.x, b2 = u.y * u.y;
  return std::sqrt(std::sqrt(a2 * a2 + b2 * b2));
}

/// The length of v as the packing spaces the boundary's cells (aqmBoundaryPacking.h; the curvature
/// limit bounds that spacing, aqmCurvatureLimit.h): the SquareDistance of its unit coordinates in
/// f, the frame of m; the metric length where m is isotropic (no axes: the cross field,
/// aqmCrossField.h, gives them later, along the walls).
inline double SpacingLength(const Metric& m, const Frame& f, Vec2 v)
{
  return f.Isotropic() ? m.Length(v) : SquareDistance(f.ToUnit(v));
}

/// The eigensystem of a symmetric 2x2 matrix, definite or not: eigenvalues l1 <= l2, unit
/// eigenvectors v1 and v2 = v1 rotated by +90 degrees.
struct Eigensystem
{
  double l1, l2;
  Vec2 v1, v2;
};
/// Closed form (see aqmMetric.cxx), v1 at an angle in (-45, 135] degrees.
Eigensystem SymmetricEigen(const Metric& m);
/// l1 v1 v1^T + l2 v2 v2^T.
Metric FromEigen(double l1, Vec2 v1, double l2, Vec2 v2);

/// Eigen-decomposition of an SPD metric (SymmetricEigen).
Frame Decompose(const Metric& m);
/// M from a frame: e1 e1^T / h1^2 + e2 e2^T / h2^2.
Metric Compose(const Frame& f);
/// M from the paper's specification: unit direction x2 of the short side, base size h along it,
/// aspect ratio a >= 1 (size h*a across).
Metric FromDirectionSizeAspect(Vec2 x2, double h, double a);
/// Matrix logarithm and exponential of symmetric matrices (for log-Euclidean interpolation).
Metric Log(const Metric& m);
Metric Exp(const Metric& m);
}

#endif
