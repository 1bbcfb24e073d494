#pragma once
// The greedy fit behind model/reduce.h, on measured samples of any dimension.
#include <cstddef>
#include <functional>
#include <vector>

namespace kinema::detail {

enum class FitModel { Hermite, NormalisedHermite, Lerp, Slerp };

struct FitInput {
    std::vector<double> t;                // measured times, ascending
    std::vector<double> v;                // dim values per time
    std::vector<double> slope;            // dim slopes per time (Hermite models)
    std::size_t dim = 1;
    std::vector<std::size_t> anchors;     // indices that may hold a key, ascending, first and last included
    FitModel model = FitModel::Hermite;
    double tolerance = 0;
    // The deviation between two values of `dim` components.
    std::function<double(const double*, const double*)> distance;
};

struct FitResult {
    std::vector<std::size_t> keys;  // indices into t, first and last included
    std::vector<char> kept;         // per segment: 1 where even two neighbouring anchors did not fit
};

FitResult fitGreedy(const FitInput& in);

// The model's value on samples a..b at index m, into out (dim values).
void fitValue(const FitInput& in, std::size_t a, std::size_t b, std::size_t m, double* out);

}  // namespace kinema::detail
