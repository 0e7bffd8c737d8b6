#pragma once
// The pieces the memo's variants are assembled from. A variant is a struct naming one
// matrix form, one end-point treatment and one LOS test, so a new variant (or a test-only
// mutant) reuses the exact arithmetic of the others except where it differs on purpose.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <type_traits>

#include "flight/halsrt.hpp"
#include "flight/hfp_lanes.hpp"
#include "flight/hfp_long_lanes.hpp"
#include "variants/types.hpp"
#include "variants/variant.hpp"

namespace dpcheck::variants::blocks {

using std::cos;
using std::sin;
using std::sqrt;

// HAL/S's UNIT(V), ABVAL(V) and U*V in every scalar but hfp32, where argument-dependent
// lookup finds flight/halsrt.hpp's run-time routines (VV10S3, VV9S3, VX6S3 as coded, or
// their idealized alternatives by flight::Policy). For the IEEE and multiprecision scalars
// and hfp64 these are the forms the variants have always used.
template <class T>
Vec3<T> hal_unit(const Vec3<T>& r) {
  return r / sqrt(r.dot(r));
}
/// |V|² as three scalars, x, y, z left to right: Eigen's packet dot() would load a
/// just-stored vector as one packet, which stalls on store forwarding (1.6× slower in double).
template <class T>
T hal_abval(const Vec3<T>& c) {
  return sqrt((c(0) * c(0) + c(1) * c(1)) + c(2) * c(2));
}
template <class T>
Vec3<T> hal_cross(const Vec3<T>& u, const Vec3<T>& v) {
  return u.cross(v);
}

/// Flight software as built: the small-angle form, which is not orthogonal.
struct SmallAngleMatrix {
  static constexpr MatrixForm form = MatrixForm::small_angle;
  template <class T>
  static Mat3<T> dp(const T& delta) {
    Mat3<T> m;
    m << T(1), -delta, T(0), delta, T(1), T(0), T(0), T(0), T(1);
    return m;
  }
};

/// The memo's recommendation: the exact rotation, with SDP and CDP as supplied by the
/// ground calibration software (here: the scalar type's own sin and cos).
struct ExactMatrix {
  static constexpr MatrixForm form = MatrixForm::exact;
  template <class T>
  static Mat3<T> dp(const T& delta) {
    const T c = cos(delta);
    const T s = sin(delta);
    Mat3<T> m;
    m << c, -s, T(0), s, c, T(0), T(0), T(0), T(1);
    return m;
  }
};

/// End points used as rotated, un-unitized: what the STS-1 LOS rate test does.
struct RawEndpoints {
  static constexpr EndpointForm treatment = EndpointForm::raw;
  template <class T>
  static Vec3<T> endpoint(const Mat3<T>& dp, const Vec3<T>& v) {
    return dp * v;
  }
  /// The batched form of endpoint (Assembled::decide): in hfp32, eight products at a time in
  /// lanes (flight/hfp_lanes.hpp, held to this very product), with one matrix or one a vector.
  using batched_form = RawEndpoints;
  static void endpoints(std::span<const Mat3<hfp32>> dp, std::span<const Vec3<hfp32>> in,
                        flight::lanes::Columns out) {
    if (dp.size() == 1)
      flight::lanes::matvec(dp[0], in, out);
    else
      flight::lanes::matvec_each(dp, in, out);
  }
  /// In hfp64, the products enclosed in binary64 (flight/hfp_long_lanes.hpp).
  static void endpoints(std::span<const Mat3<hfp64>> dp, std::span<const Vec3<hfp64>> in,
                        const flight::lanes::Enclosures& out) {
    flight::lanes::enclose_matvec(dp, in, out);
  }
};

/// End points unitized after rotation, before the LOS test (memo fix 2), as HAL/S UNIT.
struct UnitizedEndpoints {
  static constexpr EndpointForm treatment = EndpointForm::unitized;
  template <class T>
  static Vec3<T> endpoint(const Mat3<T>& dp, const Vec3<T>& v) {
    const Vec3<T> r = dp * v;
    return hal_unit(r);
  }
  /// The batched form of endpoint (Assembled::decide): in hfp32 the products and UNIT in
  /// lanes (flight/hfp_lanes.hpp: matvec, unit, each held to the scalar routine).
  using batched_form = UnitizedEndpoints;
  static void endpoints(std::span<const Mat3<hfp32>> dp, std::span<const Vec3<hfp32>> in,
                        flight::lanes::Columns out) {
    RawEndpoints::endpoints(dp, in, out);
    flight::lanes::unit(out, in.size());
  }
  /// In hfp64, the products and UNIT (VV10D3) enclosed in binary64.
  static void endpoints(std::span<const Mat3<hfp64>> dp, std::span<const Vec3<hfp64>> in,
                        const flight::lanes::Enclosures& out) {
    RawEndpoints::endpoints(dp, in, out);
    flight::lanes::enclose_unit(out, in.size());
  }
};

/// Alignment vector: every variant unitizes it in the aberration correction (memo 2.1).
struct UnitizedAlignment {
  template <class T>
  static Vec3<T> alignment(const Mat3<T>& dp, const Vec3<T>& v) {
    const Vec3<T> r = dp * v;
    return r / sqrt(r.dot(r));
  }
};

/// cos ρ = U·V, accepted when above TOL12.
struct InnerProductTest {
  static constexpr LosKind kind = LosKind::cosine;
  template <class T>
  static T los_value(const Vec3<T>& u, const Vec3<T>& v) {
    return u.dot(v);
  }
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return u.dot(v) > th.tol12;
  }
  /// The batched form of accepts (Assembled::decide): in hfp32, the VV6S3 dot products
  /// against TOL12 in lanes (flight/hfp_lanes.hpp, held to this very comparison).
  using batched_form = InnerProductTest;
  static void decide(flight::lanes::Columns u, flight::lanes::Columns v,
                     const Thresholds<hfp32>& th, std::span<std::uint8_t> out) {
    flight::lanes::dot_exceeds(u, v, th.tol12, out);
  }
  /// In hfp64, decided on the end points' enclosures; a pair they cannot settle is marked open.
  static void decide(const flight::lanes::Enclosures& u, const flight::lanes::Enclosures& v,
                     const Thresholds<hfp64>& th, std::span<std::uint8_t> out, std::uint8_t* events,
                     std::uint8_t* open) {
    flight::lanes::decide_dot(u, v, th.tol12, out, events, open);
  }
};

/// sin ρ = |U×V| (memo fix 3), accepted when below sin(acos TOL12); U·V > 0 rejects the
/// antiparallel half-space where a small sine also occurs.
struct CrossProductTest {
  static constexpr LosKind kind = LosKind::sine;
  template <class T>
  static T los_value(const Vec3<T>& u, const Vec3<T>& v) {
    return hal_abval(hal_cross(u, v));  // HAL/S ABVAL(U*V)
  }
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return los_value(u, v) < th.sin_tol && u.dot(v) > T(0);
  }
  /// The batched form of accepts (Assembled::decide): in hfp32 the test's routines in lanes
  /// (flight/hfp_lanes.hpp, cross_test: VX6S3, VV9S3, then U.V > 0 only where the sine
  /// passed, as && takes it; held to this very expression).
  using batched_form = CrossProductTest;
  static void decide(flight::lanes::Columns u, flight::lanes::Columns v,
                     const Thresholds<hfp32>& th, std::span<std::uint8_t> out) {
    flight::lanes::cross_test(u, v, th.sin_tol, out);
  }
  /// In hfp64, decided on the end points' enclosures; a pair they cannot settle is marked open.
  static void decide(const flight::lanes::Enclosures& u, const flight::lanes::Enclosures& v,
                     const Thresholds<hfp64>& th, std::span<std::uint8_t> out, std::uint8_t* events,
                     std::uint8_t* open) {
    flight::lanes::decide_cross(u, v, th.sin_tol, out, events, open);
  }
};

/// Ops::decide in hfp64 through a variant's pieces' enclosures (variants/building_blocks.cpp):
/// chunks of 256 pairs, the end points of U and of V enclosed in binary64, the test decided on
/// them (flight/hfp_long_lanes.hpp), and a pair they leave open decided by `loop` (the variant's
/// decide_pairs) alone. The settled pairs' decisions are stored and their events, certain,
/// counted in pair order; a chunk in which an open pair takes a program interrupt is done again
/// by `loop` from the chunk's events (settled pairs never take one), so the interrupt comes at
/// the same pair as the loop's, with nothing stored after it. Not a template: each variant
/// passes its pieces' functions.
using LongEndpoints = void (*)(std::span<const Mat3<hfp64>>, std::span<const Vec3<hfp64>>,
                               const flight::lanes::Enclosures&);
using LongTest = void (*)(const flight::lanes::Enclosures&, const flight::lanes::Enclosures&,
                          const Thresholds<hfp64>&, std::span<std::uint8_t>, std::uint8_t*,
                          std::uint8_t*);
using LongLoop = void (*)(std::span<const Mat3<hfp64>>, std::span<const Vec3<hfp64>>,
                          std::span<const Vec3<hfp64>>, const Thresholds<hfp64>&,
                          std::span<std::uint8_t>);
void decide_enclosed(std::span<const Mat3<hfp64>> dp, std::span<const Vec3<hfp64>> u,
                     std::span<const Vec3<hfp64>> v, const Thresholds<hfp64>& th,
                     std::span<std::uint8_t> out, LongEndpoints endpoints, LongTest test,
                     LongLoop loop);

/// Whether a piece's batched form is its own: it declares one (batched_form) and is that
/// piece itself. A piece derived from it (a mutant's test that changes accepts, say)
/// inherits the declaration but not the form: it runs the loop. (A type check, not a
/// comparison of function addresses, which is no constant expression where functions may be
/// interposed, as under the sanitizers' code generation.)
template <class Piece>
constexpr bool batched() {
  if constexpr (requires { typename Piece::batched_form; })
    return std::is_same_v<Piece, typename Piece::batched_form>;
  else
    return false;
}

/// Whether a batched end-point piece and test have the long format's forms as well (enclosures,
/// flight/hfp_long_lanes.hpp): the four production pieces do; a piece of yours that declares a
/// batched form for hfp32 alone runs the loop in hfp64.
template <class Endpoints, class Test>
constexpr bool batched_long() {
  using flight::lanes::Enclosures;
  return batched<Endpoints>() && batched<Test>() &&
         requires(std::span<const Mat3<hfp64>> m, std::span<const Vec3<hfp64>> in,
                  const Enclosures& e, const Thresholds<hfp64>& th, std::span<std::uint8_t> out,
                  std::uint8_t* bytes) {
    Endpoints::endpoints(m, in, e);
    Test::decide(e, e, th, out, bytes, bytes);
  };
}

template <class Matrix>
constexpr MatrixForm form_of() {
  if constexpr (requires { Matrix::form; })
    return Matrix::form;
  else
    return MatrixForm::other;
}
template <class Endpoints>
constexpr EndpointForm treatment_of() {
  if constexpr (requires { Endpoints::treatment; })
    return Endpoints::treatment;
  else
    return EndpointForm::other;
}

/// A variant assembled from one matrix form, one end-point treatment and one LOS test; its
/// traits are the pieces' own (a piece that declares none is "other").
/// The end points are samples 1 and 21 of the 21-sample pass (0-based 0 and 20).
template <class Matrix, class Endpoints, class Test, class Alignment = UnitizedAlignment>
struct Assembled : Matrix, Endpoints, Test, Alignment {
  static constexpr Traits traits{form_of<Matrix>(), treatment_of<Endpoints>(), Test::kind};
  using Alignment::alignment;
  using Endpoints::endpoint;
  using Matrix::dp;
  using Test::accepts;
  using Test::kind;
  using Test::los_value;
  static constexpr int first_sample = 0;
  static constexpr int last_sample = 20;

  /// Ops::decide for variant Self (this assembly, or a struct derived from it). Where the
  /// flight arithmetic has lanes for a piece (hfp32: the four production pieces) and
  /// Self's end point and test are the pieces' own, the pairs go in chunks of 256 through the
  /// pieces' batched forms (end points of U, of V, into columns, then the test); a chunk that takes
  /// a program interrupt is done again by the loop over pairs from the chunk's events, so the
  /// interrupt comes at the same pair with the same decisions and events before it.
  /// Otherwise: the loop over pairs (decide_pairs), which is what the chunks are held to.
  template <class Self, class T>
  static void decide(std::span<const Mat3<T>> dp, std::span<const Vec3<T>> u,
                     std::span<const Vec3<T>> v, const Thresholds<T>& th,
                     std::span<std::uint8_t> out) {
    if constexpr (std::is_same_v<T, hfp32> && (batched<Endpoints>() || batched<Test>())) {
      // Self's end point and test are the pieces' own unless Self declares others: compared
      // at run time (function addresses are no constant expression everywhere).
      const bool own = &Self::template endpoint<T> == &Endpoints::template endpoint<T> &&
                       &Self::template accepts<T> == &Test::template accepts<T>;
      if (!own) return decide_pairs<Self, T>(dp, u, v, th, out);
      check_decide(dp, u.size(), v.size(), out.size());
      constexpr std::size_t kChunk = 256;
      // The end points in columns: the stages pass them on without interleaving them again.
      std::array<T, kChunk> ux, uy, uz, vx, vy, vz;
      const flight::lanes::Columns cu{ux.data(), uy.data(), uz.data()};
      const flight::lanes::Columns cv{vx.data(), vy.data(), vz.data()};
      for (std::size_t at = 0; at < out.size(); at += kChunk) {
        const std::size_t n = std::min(kChunk, out.size() - at);
        const auto m = dp.size() == 1 ? dp : dp.subspan(at, n);  // the chunk's matrices
        const flight::Events before = flight::events();
        try {
          if constexpr (batched<Endpoints>()) {
            Endpoints::endpoints(m, u.subspan(at, n), cu);
            Endpoints::endpoints(m, v.subspan(at, n), cv);
          } else {
            for (std::size_t i = 0; i < n; ++i) {
              const Vec3<T> a = Endpoints::template endpoint<T>(matrix_of(m, i), u[at + i]);
              const Vec3<T> b = Endpoints::template endpoint<T>(matrix_of(m, i), v[at + i]);
              ux[i] = a(0), uy[i] = a(1), uz[i] = a(2);
              vx[i] = b(0), vy[i] = b(1), vz[i] = b(2);
            }
          }
          if constexpr (batched<Test>()) {
            Test::decide(cu, cv, th, out.subspan(at, n));
          } else {
            for (std::size_t i = 0; i < n; ++i)
              out[at + i] = Test::template accepts<T>(Vec3<T>(ux[i], uy[i], uz[i]),
                                                      Vec3<T>(vx[i], vy[i], vz[i]), th)
                                ? 1
                                : 0;
          }
        } catch (...) {
          flight::events() = before;
          decide_pairs<Self, T>(m, u.subspan(at, n), v.subspan(at, n), th, out.subspan(at, n));
        }
      }
    } else if constexpr (std::is_same_v<T, hfp64> && batched_long<Endpoints, Test>()) {
      const bool own = &Self::template endpoint<T> == &Endpoints::template endpoint<T> &&
                       &Self::template accepts<T> == &Test::template accepts<T>;
      if (!own) return decide_pairs<Self, T>(dp, u, v, th, out);
      check_decide(dp, u.size(), v.size(), out.size());
      decide_enclosed(dp, u, v, th, out, &Endpoints::endpoints, &Test::decide,
                      &decide_pairs<Self, T>);
    } else {
      decide_pairs<Self, T>(dp, u, v, th, out);
    }
  }
};

}  // namespace dpcheck::variants::blocks
