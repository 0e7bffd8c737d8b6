#pragma once
// The two independent arithmetic implementations behind the oracle and the precision
// ladders used to certify a result. MPFR (C, correctly rounded) is the primary backend;
// Boost's header-only cpp_bin_float is a second implementation that must agree with it.
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/mpfr.hpp>

namespace dpcheck::oracle {

namespace bmp = boost::multiprecision;

/// MPFR at a fixed precision of Digits10 decimal digits (MPFR rounds each operation).
template <unsigned Digits10>
using MpfrReal = bmp::number<bmp::mpfr_float_backend<Digits10>, bmp::et_off>;

/// cpp_bin_float at a fixed precision of Bits binary digits.
template <unsigned Bits>
using BinReal = bmp::number<bmp::cpp_bin_float<Bits, bmp::digit_base_2>, bmp::et_off>;

/// The certification ladder: each rung doubles the precision. Rung k of either backend
/// carries about the same number of bits (Boost maps D decimal digits to 3.32·D + 2 bits).
inline constexpr unsigned kRungDigits10[] = {40, 80, 160, 320, 640};
inline constexpr unsigned kRungBits[] = {135, 268, 534, 1065, 2128};
inline constexpr int kRungs = 5;

template <int K>
using MpfrRung = MpfrReal<kRungDigits10[K]>;
template <int K>
using BinRung = BinReal<kRungBits[K]>;

/// The type results are compared in: wide enough to hold every rung exactly.
using CompareReal = MpfrReal<700>;

}  // namespace dpcheck::oracle
