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
    std::vector<double> slope;            // dim slopes per time (Hermite models): the fallback slopes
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
    // Hermite models, dim per segment: the out slope at its first key and the in slope at
    // its last (zeros for kept segments and for Lerp and Slerp).
    std::vector<double> startSlope, endSlope;
};

FitResult fitGreedy(const FitInput& in);

// The Hermite model on samples a..b with slopes ma at a and mb at b (dim each), at index
// m, into out (dim values); Lerp and Slerp ignore the slopes.
void fitValue(const FitInput& in, std::size_t a, std::size_t b, const double* ma, const double* mb, std::size_t m, double* out);

}  // namespace kinema::detail
