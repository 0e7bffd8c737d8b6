#include "oracle/chain.hpp"

#include "oracle/ball.hpp"

namespace dpcheck::oracle {

std::array<std::array<ChainEnclosure, 3>, 3> certified_tnb_cl(double delta, double outer_roll,
                                                              double pitch, double inner_roll,
                                                              double azimuth, DpForm form,
                                                              long bits) {
  const BallPrecision working(bits);
  const ChainAngles<Ball> g{Ball(delta),      Ball(outer_roll), Ball(pitch),
                            Ball(inner_roll), Ball(azimuth),    form};
  std::array<std::array<ChainEnclosure, 3>, 3> out;
  for (int j = 0; j < 3; ++j) {
    const RVec3<Ball> e{Ball(j == 0 ? 1 : 0), Ball(j == 1 ? 1 : 0), Ball(j == 2 ? 1 : 0)};
    const RVec3<Ball> c = to_cluster(g, e);
    const Ball* col[3] = {&c.x, &c.y, &c.z};
    for (int i = 0; i < 3; ++i) {
      arf_t lo, hi;
      arf_init(lo);
      arf_init(hi);
      arb_get_lbound_arf(lo, col[i]->get(), bits);
      arb_get_ubound_arf(hi, col[i]->get(), bits);
      // CompareReal holds 700 decimal digits (> 2300 bits): both bounds convert exactly.
      arf_get_mpfr(out[i][j].lo.backend().data(), lo, MPFR_RNDD);
      arf_get_mpfr(out[i][j].hi.backend().data(), hi, MPFR_RNDU);
      arf_clear(lo);
      arf_clear(hi);
    }
  }
  return out;
}

}  // namespace dpcheck::oracle
