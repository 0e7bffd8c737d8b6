#pragma once
// The reference for the oracle benchmarks: the LOS angle written directly on MPFR's C
// API, as a C programmer would: every variable initialised once at its precision and
// reused, so the loop does nothing but arithmetic.
#include <mpfr.h>

#include <cstddef>
#include <vector>

#include "bench/los_inputs.hpp"

namespace dpcheck::bench::mpfr_c {

/// Owns mpfr variables of one precision; element i is usable as an mpfr_ptr.
class Vars {
 public:
  Vars(std::size_t n, mpfr_prec_t prec);
  ~Vars();
  Vars(const Vars&) = delete;
  Vars& operator=(const Vars&) = delete;
  mpfr_ptr operator[](std::size_t i) { return &v_[i]; }
  mpfr_srcptr operator[](std::size_t i) const { return &v_[i]; }
  std::size_t size() const { return v_.size(); }

 private:
  std::vector<__mpfr_struct> v_;
};

/// The batch's end points at one precision, and room for its angles.
struct Batch {
  Batch(const std::vector<PairD>& pairs, mpfr_prec_t prec);
  std::size_t n;
  Vars u, v;  ///< pair i's components at 3i, 3i+1, 3i+2
  Vars angle;
  Vars scratch;  ///< temporaries of angle_between, reused for every pair
};

/// angle_i = atan2(|u×v|, u·v) with the operations of oracle::angle_between in its order:
/// each product rounded, then the sums and differences (bit-identical to the oracle's
/// mpfr_float_backend evaluation at the same precision).
void angles(Batch& b);

/// The same with the cross product's differences and the dot products' sums fused
/// (mpfr_fms, mpfr_fma): fewer roundings, so not bit-identical; what a C programmer
/// optimising for speed would write.
void angles_fused(Batch& b);

}  // namespace dpcheck::bench::mpfr_c
