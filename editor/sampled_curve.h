#pragma once
// A curve known only by its samples: what the curve editor draws for a blend graph's
// evaluated output (editor/graph_output_preview.h), which has no keys to edit. Between two
// samples it is linear; before the first and after the last it holds the end value, as a
// keyed curve does. Plain data, no Qt.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace kinema::editor {

struct SampledCurve {
    std::vector<double> times;   // strictly increasing
    std::vector<double> values;  // one per time

    double at(double t) const
    {
        if (times.empty()) return 0;
        if (!(t > times.front())) return values.front();  // NaN too
        if (t >= times.back()) return values.back();
        const std::size_t i = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
        const double t0 = times[i - 1], t1 = times[i];
        const double s = (t - t0) / (t1 - t0);
        return values[i - 1] + (values[i] - values[i - 1]) * s;
    }
};

}  // namespace kinema::editor
