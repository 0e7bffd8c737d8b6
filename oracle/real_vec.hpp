#pragma once
// A three-vector for the oracle's real types. Written apart from variants/ (which uses
// Eigen) on purpose: the judge must not share arithmetic code with what it judges.
#include <array>

namespace dpcheck::oracle {

template <class R>
struct RVec3 {
  R x, y, z;
};

template <class R>
R dot(const RVec3<R>& a, const RVec3<R>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

template <class R>
RVec3<R> cross(const RVec3<R>& a, const RVec3<R>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <class R>
R norm(const RVec3<R>& a) {
  using std::sqrt;
  return sqrt(dot(a, a));
}

template <class R>
RVec3<R> scaled(const RVec3<R>& a, const R& s) {
  return {a.x * s, a.y * s, a.z * s};
}

/// Angle between a and b without cancellation: atan2(|a×b|, a·b). acos(a·b/|a||b|) would
/// lose half the working digits for nearly parallel vectors (FACTS.md, numerical traps).
template <class R>
R angle_between(const RVec3<R>& a, const RVec3<R>& b) {
  using std::atan2;
  return atan2(norm(cross(a, b)), dot(a, b));
}

}  // namespace dpcheck::oracle
