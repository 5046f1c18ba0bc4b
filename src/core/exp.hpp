// exp(x) without glibc's errno wrapper: the same kernel, so the same bits as std::exp.
// glibc's exp (exp@@GLIBC_2.29, math/w_exp_template.c) calls __ieee754_exp and then only sets
// errno (ERANGE) when the result overflows or underflows, returning the kernel's value as it is;
// __exp_finite, kept for binaries linked before glibc 2.31, is an alias of that same
// __ieee754_exp (an ifunc: __ieee754_exp_fma on a CPU with FMA, as the wrapper's call resolves).
// Nothing in the project reads errno. The wrapper was ~16 of an exp's ~84 instructions, and an
// update of BM_NavUpdateSteady/10 calls exp ~150 times (the bumps, the prediction's kernels, the
// matches). Off glibc or x86_64 this is std::exp. Test Exp.WithoutTheWrapperIsStdExpBitForBit.
#pragma once
#include <cmath>

#if defined(__GLIBC__) && defined(__x86_64__)
extern "C" double animat_exp_finite(double) noexcept;
__asm__(".symver animat_exp_finite,__exp_finite@GLIBC_2.15");
#endif

namespace animat {

inline double exp_kernel(double x) {
#if defined(__GLIBC__) && defined(__x86_64__)
  return animat_exp_finite(x);
#else
  return std::exp(x);
#endif
}

}  // namespace animat
