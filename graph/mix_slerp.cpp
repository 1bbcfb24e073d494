// The coefficients of graph/mix_slerp.h's polynomials.
#include "graph/mix_slerp.h"

namespace kinema::detail {

// atan(v) = v + v^3 R(v^2) on 0 <= v <= tan(pi/8): R is the degree-10 Chebyshev
// interpolant of (atan(sqrt z) - sqrt z) / z^(3/2) on z in [0, 1.0001 tan^2(pi/8)], fitted
// in 50-digit arithmetic (mpmath, Chebyshev nodes, coefficients rounded to double): its
// relative error before rounding is below 1e-17 (8e-18 measured on 2,001 points).
// R = r0 + r1 z + ... + r10 z^10, split into E (r0, r2, ..., r10) and O (r1, ..., r9)
// in w = z^2.
const MixDouble2 kAtanEven[6] = {k2(-0.019175404711104935), k2(-0.050854078345894844), k2(-0.06664510525508936),
                                 k2(-0.0909090457530649),   k2(-0.14285714284665682),  k2(-0.3333333333333333)};
const MixDouble2 kAtanOdd[5] = {k2(0.03923044778479309), k2(0.05858140904866328), k2(0.07692183125376892),
                                k2(0.11111111015187018), k2(0.19999999999995516)};

// sin(y) / y and cos(y) as Taylor series in z = y^2 to z^8, exact coefficients
// (-1)^k / (2k+1)! and (-1)^k / (2k)!: for |y| <= pi/4 the remainders are below 1e-19
// (sin, the y^19 term) and 3e-18 (cos, the y^18 term).
const MixDouble2 kSinSeries[9] = {k2(1.0 / 355687428096000), k2(-1.0 / 1307674368000), k2(1.0 / 6227020800),
                                  k2(-1.0 / 39916800),       k2(1.0 / 362880),          k2(-1.0 / 5040),
                                  k2(1.0 / 120),             k2(-1.0 / 6),              k2(1.0)};
const MixDouble2 kCosSeries[9] = {k2(1.0 / 20922789888000), k2(-1.0 / 87178291200), k2(1.0 / 479001600),
                                  k2(-1.0 / 3628800),       k2(1.0 / 40320),         k2(-1.0 / 720),
                                  k2(1.0 / 24),             k2(-1.0 / 2),            k2(1.0)};

}  // namespace kinema::detail
