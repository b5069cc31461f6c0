// Exact geometric predicates: orientation and incircle signs decided exactly for double inputs.
//
// A floating-point evaluation with a forward error bound decides most signs (Shewchuk 1997,
// "Adaptive precision floating-point arithmetic and fast robust geometric predicates"); when the
// bound does not separate the value from zero, the determinant is recomputed exactly with
// floating-point expansions (sums of non-overlapping doubles, built with error-free TwoSum and
// FMA-based TwoProduct).
#ifndef aqmPredicates_h
#define aqmPredicates_h

#include "aqmMetric.h"

namespace aqm
{
/// Sign of the signed area of (a, b, c): +1 counter-clockwise, -1 clockwise, 0 collinear.
int Orient2D(Vec2 a, Vec2 b, Vec2 c);
/// +1 when d lies strictly inside the circle through the counter-clockwise triangle (a, b, c), -1
/// strictly outside, 0 on it.
int InCircle(Vec2 a, Vec2 b, Vec2 c, Vec2 d);
}

#endif
