#pragma once
// The point of a triangle nearest to a query point: one implementation for the Embree point
// queries and for the deviation's own candidate search, so both give the same answer to the bit.

#include "desktop/model/Model.h"

namespace plumb {

/// Ericson, Real-Time Collision Detection, 5.1.5, in double: the region tests subtract products
/// of edge lengths, and in float they pick the wrong region of a long wall triangle (a few
/// millimetres off, always too far).
inline Vec3f closestPointOnTriangle(const Vec3f& pf, const Vec3f& af, const Vec3f& bf,
                                    const Vec3f& cf) {
  using V = Eigen::Vector3d;
  const V p = pf.cast<double>(), a = af.cast<double>(), b = bf.cast<double>(),
          c = cf.cast<double>();
  const auto out = [](const V& v) { return Vec3f(v.cast<float>()); };
  const V ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return af;
  const V bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bf;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return out(a + ab * (d1 / (d1 - d3)));
  const V cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cf;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return out(a + ac * (d2 / (d2 - d6)));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return out(b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
  const double denom = 1.0 / (va + vb + vc);
  return out(a + ab * (vb * denom) + ac * (vc * denom));
}

/// Triangles this much farther than the nearest still count as as near (coincident faces).
constexpr float kTieM = 1e-4f;

}  // namespace plumb
