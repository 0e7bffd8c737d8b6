#pragma once
// Short add, subtract and multiply over arrays, eight of them an instruction where the
// machine has AVX2: the first piece of a batched emulation (issue 23). Not yet used by the
// variants, whose tests take one pair at a time (README, "Performance").
//
// The contract is the scalar loop's: add(x, y, out) leaves out[i] == x[i] + y[i] for every i,
// bit for bit as hfp32's own operator gives it, counts the same underflow and significance
// events, and takes the same program interrupt (ExponentOverflow) at the same element, with
// the elements before it written and their events counted. How: blocks of eight in lanes;
// a block in which any lane underflows, overflows or has an operand that is neither
// normalized nor a true zero is done again by the scalar operator, from its start, before
// anything of it is stored or counted; so is the tail after the last whole block, and every
// element under AddPolicy::wide. out may be x or y (each block is read before it is
// written), not a partial overlap of them.
//
// Held to the scalar operators over 10^6 (10^7, label flight-long) operand pairs an
// operation and every directed case, on both paths (tests/flight/test_hfp_lanes.cpp).
#include <span>

#include "flight/hfp.hpp"

namespace dpcheck::flight::lanes {

/// automatic: AVX2 lanes when the processor has them, the scalar operator otherwise;
/// scalar: the scalar operator always (the reference the lanes are held to).
enum class Path { automatic, scalar };

/// Whether this processor runs the lanes (AVX2).
bool avx2_available();

/// This thread's blocks of eight: done in lanes, and redone by the scalar operator because
/// a lane was special. (The tail and Path::scalar are not blocks.)
struct Counts {
  std::uint64_t lane_blocks = 0, scalar_blocks = 0;
};
Counts& counts();

/// out[i] = x[i] + y[i] for i < out.size(); x and y at least as long as out.
void add(std::span<const hfp32> x, std::span<const hfp32> y, std::span<hfp32> out,
         Path path = Path::automatic);
/// out[i] = x[i] - y[i].
void sub(std::span<const hfp32> x, std::span<const hfp32> y, std::span<hfp32> out,
         Path path = Path::automatic);
/// out[i] = x[i] * y[i].
void mul(std::span<const hfp32> x, std::span<const hfp32> y, std::span<hfp32> out,
         Path path = Path::automatic);

}  // namespace dpcheck::flight::lanes
