#pragma once
// Scalar and vector types shared by every variant. The variants are generic over the
// scalar so the same source runs in the flight computer's own arithmetic (hfp32 and hfp64,
// the AP-101's hexadecimal short and long formats, flight/hfp.hpp), in IEEE float, double,
// long double and a multiprecision type.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/eigen.hpp>
#include <cstddef>
#include <string_view>

#include "flight/hfp_eigen.hpp"

namespace dpcheck::variants {

/// 50 decimal digits, expression templates off so Eigen's fixed-size kernels accept it.
using Mp = boost::multiprecision::number<boost::multiprecision::cpp_bin_float<50>,
                                         boost::multiprecision::et_off>;

using flight::hfp32;
using flight::hfp64;

/// A list of types.
template <class... T>
struct TypeList {
  static constexpr std::size_t size = sizeof...(T);
};

/// Every scalar type a variant is instantiated in: the one list. The registry's Ops tuple
/// (variants/variant.hpp), properties::Scalar and its dispatch (properties/scalar.hpp, in
/// this order, checked at compile time) and the variant comparison derive from it.
using ScalarTypes = TypeList<float, double, long double, Mp, hfp32, hfp64>;

namespace detail {
template <std::size_t I, class L>
struct NthType;
template <std::size_t I, class T, class... R>
struct NthType<I, TypeList<T, R...>> : NthType<I - 1, TypeList<R...>> {};
template <class T, class... R>
struct NthType<0, TypeList<T, R...>> {
  using type = T;
};
}  // namespace detail
/// The I-th type of list L.
template <std::size_t I, class L>
using nth_type = typename detail::NthType<I, L>::type;

template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

/// Which trigonometric function of the LOS angle a variant's test computes.
enum class LosKind { cosine, sine };

constexpr std::string_view to_string(LosKind k) { return k == LosKind::cosine ? "cos" : "sin"; }

/// The LOS-rate test limits as flight software holds them, rounded to the scalar type.
/// sin_tol = sin(acos TOL12) is a premission constant computed on the ground (like SDP
/// and CDP), so it is correctly rounded rather than derived from TOL12 in T at run time.
template <class T>
struct Thresholds {
  T tol12;
  T sin_tol;
};

}  // namespace dpcheck::variants
