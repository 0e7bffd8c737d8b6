#include "bench/mpfr_c.hpp"

namespace dpcheck::bench::mpfr_c {

Vars::Vars(std::size_t n, mpfr_prec_t prec) : v_(n) {
  for (__mpfr_struct& x : v_) mpfr_init2(&x, prec);
}

Vars::~Vars() {
  for (__mpfr_struct& x : v_) mpfr_clear(&x);
}

Batch::Batch(const std::vector<PairD>& pairs, mpfr_prec_t prec)
    : n(pairs.size()), u(3 * n, prec), v(3 * n, prec), angle(n, prec), scratch(8, prec) {
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      // Doubles are exact dyadic rationals: no rounding at 53 bits or more.
      mpfr_set_d(u[3 * i + k], pairs[i].u[k], MPFR_RNDN);
      mpfr_set_d(v[3 * i + k], pairs[i].v[k], MPFR_RNDN);
    }
}

namespace {

constexpr mpfr_rnd_t kRnd = MPFR_RNDN;

/// r = (a0 b0 + a1 b1) + a2 b2, as oracle::dot associates it; t, s are temporaries.
void dot(mpfr_ptr r, mpfr_srcptr a0, mpfr_srcptr a1, mpfr_srcptr a2, mpfr_srcptr b0, mpfr_srcptr b1,
         mpfr_srcptr b2, mpfr_ptr t, mpfr_ptr s) {
  mpfr_mul(t, a0, b0, kRnd);
  mpfr_mul(s, a1, b1, kRnd);
  mpfr_add(t, t, s, kRnd);
  mpfr_mul(s, a2, b2, kRnd);
  mpfr_add(r, t, s, kRnd);
}

/// r = a b − c d, both products rounded.
void diff_of_products(mpfr_ptr r, mpfr_srcptr a, mpfr_srcptr b, mpfr_srcptr c, mpfr_srcptr d,
                      mpfr_ptr t) {
  mpfr_mul(t, c, d, kRnd);
  mpfr_mul(r, a, b, kRnd);
  mpfr_sub(r, r, t, kRnd);
}

}  // namespace

void angles(Batch& b) {
  mpfr_ptr cx = b.scratch[0], cy = b.scratch[1], cz = b.scratch[2];
  mpfr_ptr n = b.scratch[3], d = b.scratch[4], t = b.scratch[5], s = b.scratch[6];
  for (std::size_t i = 0; i < b.n; ++i) {
    mpfr_srcptr ux = b.u[3 * i], uy = b.u[3 * i + 1], uz = b.u[3 * i + 2];
    mpfr_srcptr vx = b.v[3 * i], vy = b.v[3 * i + 1], vz = b.v[3 * i + 2];
    diff_of_products(cx, uy, vz, uz, vy, t);
    diff_of_products(cy, uz, vx, ux, vz, t);
    diff_of_products(cz, ux, vy, uy, vx, t);
    dot(n, cx, cy, cz, cx, cy, cz, t, s);
    mpfr_sqrt(n, n, kRnd);
    dot(d, ux, uy, uz, vx, vy, vz, t, s);
    mpfr_atan2(b.angle[i], n, d, kRnd);
  }
}

void angles_fused(Batch& b) {
  mpfr_ptr cx = b.scratch[0], cy = b.scratch[1], cz = b.scratch[2];
  mpfr_ptr n = b.scratch[3], d = b.scratch[4], t = b.scratch[5];
  for (std::size_t i = 0; i < b.n; ++i) {
    mpfr_srcptr ux = b.u[3 * i], uy = b.u[3 * i + 1], uz = b.u[3 * i + 2];
    mpfr_srcptr vx = b.v[3 * i], vy = b.v[3 * i + 1], vz = b.v[3 * i + 2];
    mpfr_mul(t, uz, vy, kRnd);
    mpfr_fms(cx, uy, vz, t, kRnd);
    mpfr_mul(t, ux, vz, kRnd);
    mpfr_fms(cy, uz, vx, t, kRnd);
    mpfr_mul(t, uy, vx, kRnd);
    mpfr_fms(cz, ux, vy, t, kRnd);
    mpfr_sqr(n, cx, kRnd);
    mpfr_fma(n, cy, cy, n, kRnd);
    mpfr_fma(n, cz, cz, n, kRnd);
    mpfr_sqrt(n, n, kRnd);
    mpfr_mul(d, ux, vx, kRnd);
    mpfr_fma(d, uy, vy, d, kRnd);
    mpfr_fma(d, uz, vz, d, kRnd);
    mpfr_atan2(b.angle[i], n, d, kRnd);
  }
}

}  // namespace dpcheck::bench::mpfr_c
