// The coefficients of graph/mix_slerp.h's polynomials.
#include "graph/mix_slerp.h"

namespace kinema::detail {

// atan(v) = v + v^3 R(v^2) on 0 <= v <= tan(pi/8): R is the degree-10 Chebyshev
// interpolant of (atan(sqrt z) - sqrt z) / z^(3/2) on z in [0, 1.0001 tan^2(pi/8)], fitted
// in 50-digit arithmetic (mpmath, Chebyshev nodes, coefficients rounded to double): its
// relative error before rounding is below 1e-17 (8e-18 measured on 2,001 points).
// R = r0 + r1 z + ... + r10 z^10, split into E (r0, r2, ..., r10) and O (r1, ..., r9)
// in w = z^2, lowest power first.
const MixDouble2 kAtanEven[6] = {k2(-0.3333333333333333),   k2(-0.14285714284665682),  k2(-0.0909090457530649),
                                 k2(-0.06664510525508936),  k2(-0.050854078345894844), k2(-0.019175404711104935)};
const MixDouble2 kAtanOdd[5] = {k2(0.19999999999995516), k2(0.11111111015187018), k2(0.07692183125376892),
                                k2(0.05858140904866328), k2(0.03923044778479309)};

// sin(y) / y and cos(y) for |y| <= pi/4 as polynomials in z = y^2, lowest power first:
// the Chebyshev interpolants of degree 6 and 7 on z in [0, 1.0001 (pi/4)^2], fitted as R
// above. With the coefficients rounded to double, the relative error measured exactly on
// 2,001 points is 1.3e-17 (sin y / y) and 7.2e-18 (cos y), below a tenth of a double's
// rounding step. (The Taylor series to z^8 that they replace took two and one more terms
// for less than that gain.)
const MixDouble2 kSinSeries[7] = {k2(1.0),
                                  k2(-0.16666666666666616),
                                  k2(0.008333333333320356),
                                  k2(-0.0001984126982864526),
                                  k2(2.7557313374649857e-06),
                                  k2(-2.5050716696695676e-08),
                                  k2(1.5894720300223109e-10)};
const MixDouble2 kCosSeries[8] = {k2(1.0),
                                  k2(-0.5),
                                  k2(0.04166666666666645),
                                  k2(-0.0013888888888861082),
                                  k2(2.4801587283874084e-05),
                                  k2(-2.755731309595641e-07),
                                  k2(2.0875582146477433e-09),
                                  k2(-1.1353367957830792e-11)};

}  // namespace kinema::detail
