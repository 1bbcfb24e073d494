#pragma once
// Collects |kinema - three| over many numbers and turns it into one GoogleTest verdict
// that names the worst input and the first few over the tolerance, instead of thousands
// of EXPECT lines for one systematic error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace kinema::conformance {

class DiffTracker {
public:
    explicit DiffTracker(std::string name, double tolerance)
        : name_(std::move(name))
        , tolerance_(tolerance)
    {
    }

    // `describe()` names the input (called only when the case is worth reporting).
    template <class Describe> void add(double kinema, double three, Describe&& describe)
    {
        record(std::abs(kinema - three), kinema, three, describe);
    }

    // Angles: the difference is taken modulo 2*pi, so pi and -pi agree.
    template <class Describe> void addAngle(double kinema, double three, Describe&& describe)
    {
        record(std::abs(std::remainder(kinema - three, 2 * std::numbers::pi)), kinema, three, describe);
    }

    double max() const { return max_; }
    std::size_t count() const { return count_; }

    // Passes when at least one number was compared and all are within the tolerance.
    // Prints the maximum either way, for the record in docs and reports.
    ::testing::AssertionResult verdict() const
    {
        std::printf("[conformance] %s: %zu numbers, max |kinema - three| = %.3g (tolerance %.1g)\n", name_.c_str(),
                count_, max_, tolerance_);
        if (count_ == 0) return ::testing::AssertionFailure() << name_ << ": nothing was compared";
        if (over_ == 0) return ::testing::AssertionSuccess();
        auto failure = ::testing::AssertionFailure();
        failure << name_ << ": " << over_ << " of " << count_ << " numbers differ from three.js by more than "
                << tolerance_ << "\nworst: " << worst_;
        for (const std::string& example : examples_) failure << "\n  " << example;
        return failure;
    }

private:
    template <class Describe> void record(double diff, double kinema, double three, Describe& describe)
    {
        ++count_;
        const bool bad = !(diff <= tolerance_);  // NaN counts as bad
        if (bad) ++over_;
        if (bad && examples_.size() < kMaxExamples) examples_.push_back(line(diff, kinema, three, describe));
        if (diff > max_ || (bad && std::isnan(diff) && !std::isnan(max_))) {
            max_ = diff;
            worst_ = line(diff, kinema, three, describe);
        }
    }

    template <class Describe> static std::string line(double diff, double kinema, double three, Describe& describe)
    {
        std::ostringstream out;
        out.precision(17);
        out << describe() << ": kinema " << kinema << ", three " << three << " (diff " << diff << ")";
        return out.str();
    }

    static constexpr std::size_t kMaxExamples = 5;
    std::string name_;
    double tolerance_;
    double max_ = 0;
    std::size_t count_ = 0, over_ = 0;
    std::string worst_;
    std::vector<std::string> examples_;
};

}  // namespace kinema::conformance
