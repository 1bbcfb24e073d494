#include "io/detail/matrix_decompose.h"

#include <cmath>

#include "model/rotation.h"

namespace kinema::detail {

bool decomposeMatrix(const std::vector<double>& te, Node& node)
{
    auto len = [&](int c) { return std::sqrt(te[c * 4] * te[c * 4] + te[c * 4 + 1] * te[c * 4 + 1] + te[c * 4 + 2] * te[c * 4 + 2]); };
    double sx = len(0);
    const double sy = len(1), sz = len(2);
    const double det = te[0] * (te[5] * te[10] - te[9] * te[6]) - te[4] * (te[1] * te[10] - te[9] * te[2]) +
                       te[8] * (te[1] * te[6] - te[5] * te[2]);
    if (det < 0) sx = -sx;
    node.translation = {te[12], te[13], te[14]};
    node.scale = {sx, sy, sz};
    const double inv[3] = {1 / sx, 1 / sy, 1 / sz};
    Mat3 m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m.m[r][c] = te[c * 4 + r] * inv[c];
    const Quat q = quatFromMatrix(m);
    const bool defined = std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
    node.rotation = defined ? q : Quat{};
    return defined;
}

}  // namespace kinema::detail
