#include "bench/angle_bench.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ios>
#include <memory>
#include <string>

#include "bench/common.hpp"
#include "bench/los_inputs.hpp"
#include "bench/mpfr_c.hpp"
#include "oracle/backends.hpp"
#include "oracle/real_vec.hpp"

namespace dpcheck::bench {
namespace {

namespace bmp = boost::multiprecision;
namespace orc = dpcheck::oracle;

/// Pairs per iteration: one evaluation takes microseconds, so a short batch suffices.
constexpr std::size_t kAngleBatch = 256;
/// Largest angle of a pair: twice the STS-1 acceptance limit acos(TOL12) ~ 2.29e-3 rad,
/// the regime the oracle judges (nearly parallel vectors, where |u×v| cancels).
constexpr double kMaxAngle = 2 * 2.2898e-3;

/// The same precision as MpfrReal<Digits10>, with Boost's stack storage instead of the
/// oracle's heap storage: shows what the allocation of each temporary costs.
template <unsigned Digits10>
using MpfrStack = bmp::number<bmp::mpfr_float_backend<Digits10, bmp::allocate_stack>, bmp::et_off>;

/// Boost's fixed mpfr_float_backend is sized in decimal digits; these are the smallest
/// digit counts that reach each nominal size (Boost gives ceil-ish 3.32·D + 1..2 bits:
/// 38 -> 128, 77 -> 257, 154 -> 513). The C reference runs at exactly the backend's bits.
template <unsigned Bits>
constexpr unsigned digits10_for() {
  return Bits == 128 ? 38 : Bits == 256 ? 77 : 154;
}

template <class R>
struct BoostBatch {
  std::vector<orc::RVec3<R>> u, v;
  std::vector<R> angle;
};

template <class R>
std::shared_ptr<BoostBatch<R>> make_boost(const std::vector<PairD>& pairs) {
  auto b = std::make_shared<BoostBatch<R>>();
  for (const PairD& p : pairs) {
    b->u.push_back({R(p.u[0]), R(p.u[1]), R(p.u[2])});
    b->v.push_back({R(p.v[0]), R(p.v[1]), R(p.v[2])});
  }
  b->angle.resize(pairs.size());
  return b;
}

template <class R>
[[gnu::noinline]] void boost_angles(BoostBatch<R>& b) {
  for (std::size_t i = 0; i < b.u.size(); ++i) b.angle[i] = orc::angle_between(b.u[i], b.v[i]);
}

/// |x − ref| / |ref| as a double; x is held exactly (set at 4x its precision).
double relative_error_mpfr(mpfr_srcptr x, mpfr_srcptr ref) {
  mpfr_t a;
  mpfr_init2(a, 4 * mpfr_get_prec(ref));
  mpfr_sub(a, x, ref, MPFR_RNDN);
  mpfr_div(a, a, ref, MPFR_RNDN);
  const double e = std::fabs(mpfr_get_d(a, MPFR_RNDN));
  mpfr_clear(a);
  return e;
}

/// The same for a Boost number, taken exactly through its full decimal expansion.
template <class R>
double relative_error(const R& x, mpfr_srcptr ref) {
  mpfr_t a;
  mpfr_init2(a, 4 * mpfr_get_prec(ref));
  mpfr_set_str(a, x.str(0, std::ios_base::scientific).c_str(), 10, MPFR_RNDN);
  const double e = relative_error_mpfr(a, ref);
  mpfr_clear(a);
  return e;
}

template <class F>
void register_member(const std::string& name, F loop) {
  auto* b = benchmark::RegisterBenchmark(name.c_str(), [loop](benchmark::State& s) {
    for (auto _ : s) {
      loop();
      benchmark::ClobberMemory();
    }
    s.SetItemsProcessed(s.iterations() * static_cast<std::int64_t>(kAngleBatch));
  });
  add_min_statistic(b);
}

template <unsigned Bits>
Comparison register_bits(const std::vector<PairD>& pairs) {
  constexpr unsigned D = digits10_for<Bits>();
  using Bin = orc::BinReal<Bits>;
  using Mpfr = orc::MpfrReal<D>;
  using Stack = MpfrStack<D>;
  const mpfr_prec_t prec = mpfr_get_prec(Mpfr(0).backend().data());
  if (prec < static_cast<mpfr_prec_t>(Bits))
    fail("mpfr_float_backend<" + std::to_string(D) + "> has only " + std::to_string(prec) +
         " bits");

  const auto bin = make_boost<Bin>(pairs);
  const auto mp = make_boost<Mpfr>(pairs);
  const auto st = make_boost<Stack>(pairs);
  const auto c = std::make_shared<mpfr_c::Batch>(pairs, prec);
  const auto cf = std::make_shared<mpfr_c::Batch>(pairs, prec);
  boost_angles(*bin);
  boost_angles(*mp);
  boost_angles(*st);
  mpfr_c::angles(*c);
  mpfr_c::angles_fused(*cf);
  const std::string group = "BM_Angle/" + std::to_string(Bits);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    // The same MPFR operations in the same order round identically: any difference means
    // the C loop no longer mirrors oracle::angle_between.
    if (!mpfr_equal_p(mp->angle[i].backend().data(), c->angle[i]) ||
        !mpfr_equal_p(st->angle[i].backend().data(), c->angle[i]))
      fail(group + " pair " + std::to_string(i) + ": mpfr_float_backend and MPFR C differ");
    // cpp_bin_float and the fused loop round differently, so only closeness is checked:
    // ~17 roundings of 2^-Bits each, amplified by the cancellation in |u×v| (relative
    // condition ~1/ρ, ρ >= 2^-30 for all but a vanishing share of the pairs), stay far
    // below 2^-(Bits/2); a wrong formula or a lost precision would not.
    const double tol = std::ldexp(1.0, -static_cast<int>(Bits / 2));
    if (relative_error(bin->angle[i], c->angle[i]) > tol ||
        relative_error_mpfr(cf->angle[i], c->angle[i]) > tol)
      fail(group + " pair " + std::to_string(i) + ": cpp_bin_float or fused MPFR C differs");
  }

  register_member(group + "/cpp_bin_float", [bin] { boost_angles(*bin); });
  register_member(group + "/mpfr_backend", [mp] { boost_angles(*mp); });
  register_member(group + "/mpfr_backend_stack", [st] { boost_angles(*st); });
  register_member(group + "/mpfr_c", [c] { mpfr_c::angles(*c); });
  register_member(group + "/mpfr_c_fused", [cf] { mpfr_c::angles_fused(*cf); });
  // Target from the issue: the oracle's MPFR backend at >= 0.8x the C API's speed, i.e.
  // at most 1/0.8 = 1.25x its time.
  return Comparison{
      group,
      "mpfr_c",
      {"cpp_bin_float", "mpfr_backend", "mpfr_backend_stack", "mpfr_c", "mpfr_c_fused"},
      double(kAngleBatch),
      {{"mpfr_backend", 1.25}}};
}

}  // namespace

std::vector<Comparison> register_angle_benchmarks(std::uint64_t seed) {
  // A different stream from the LOS batch's, so the two families are independent samples.
  const std::vector<PairD> pairs = make_pairs(seed + 1, kAngleBatch, kMaxAngle);
  return {register_bits<128>(pairs), register_bits<256>(pairs), register_bits<512>(pairs)};
}

}  // namespace dpcheck::bench
