#pragma once
// The two star trackers on the navigation base (conventions.hpp, kTrackerAssumption):
// boresights exactly along NB −Y and −Z, a 10° × 10° field, and measurement vectors as unit
// vectors at tangent-plane field positions.
#include <array>
#include <cmath>
#include <numbers>
#include <string_view>

namespace dpcheck::geometry {

enum class Tracker { minus_y, minus_z };
inline constexpr std::array<Tracker, 2> kTrackers{Tracker::minus_y, Tracker::minus_z};

constexpr std::string_view name(Tracker t) { return t == Tracker::minus_y ? "-Y" : "-Z"; }

/// Half the field's side: the field is 10° × 10° (assumption, labelled).
inline constexpr double kHalfFieldRad = 5.0 * std::numbers::pi / 180.0;

/// The tracker's frame in NB: boresight b and the field's axes h, v with b = h × v, each
/// along an NB axis (kTrackerAssumption).
struct TrackerFrame {
  std::array<double, 3> boresight, h, v;
};

constexpr TrackerFrame frame(Tracker t) {
  if (t == Tracker::minus_y) return {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}};
  return {{0, 0, -1}, {1, 0, 0}, {0, -1, 0}};
}

/// The unit measurement vector at field position (h, v), tangent-plane angles in rad:
/// unit(b + tan(h)·ĥ + tan(v)·v̂), in double (the tracker's own output precision is not
/// modelled; a case's vectors enter every scalar rounded from this double).
inline std::array<double, 3> measurement(Tracker t, double h, double v) {
  const TrackerFrame f = frame(t);
  const double th = std::tan(h), tv = std::tan(v);
  std::array<double, 3> m{};
  for (int i = 0; i < 3; ++i) m[i] = f.boresight[i] + th * f.h[i] + tv * f.v[i];
  const double n = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
  for (double& x : m) x /= n;
  return m;
}

/// Whether (h, v) lies in the field.
inline bool in_field(double h, double v) {
  return std::abs(h) <= kHalfFieldRad && std::abs(v) <= kHalfFieldRad;
}

}  // namespace dpcheck::geometry
