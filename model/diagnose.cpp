#include "model/diagnose.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "model/evaluate.h"
#include "model/repair_util.h"
#include "model/rotation_fit.h"

namespace kinema {

using namespace repair_detail;

std::string_view toString(Severity severity)
{
    switch (severity) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Info: return "info";
    }
    return "info";
}

const std::vector<std::string>& findingKinds()
{
    static const std::vector<std::string> kinds = {
        "non-finite", "non-increasing-times", "duplicate-target", "degrees-as-radians", "non-unit-quaternion",
        "quaternion-sign-flip", "cubic-norm-dip", "constant-with-tangents", "end-tangents", "rotation-gap", "gimbal"};
    return kinds;
}

namespace {

std::string degrees(double radians)
{
    std::ostringstream s;
    s.precision(4);
    s << radians / kDegree;
    return s.str();
}

struct Sink {
    std::vector<Finding>& out;
    TrackRef ref;
    void add(std::string kind, Severity severity, std::vector<std::size_t> keys, std::vector<double> times, std::string message,
             std::string fix)
    {
        out.push_back({ref, std::move(kind), severity, std::move(keys), std::move(times), std::move(message), std::move(fix)});
    }
};

bool finite(const Quat& q) { return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w); }

// non-finite and non-increasing-times; true when the track is sound enough to look further.
bool checkNumbers(const Track& track, Sink& sink)
{
    std::vector<std::size_t> bad, unordered;
    std::vector<double> badTimes, unorderedTimes;
    auto scan = [&](std::size_t n, auto&& time, auto&& isFinite) {
        for (std::size_t k = 0; k < n; ++k) {
            if (!isFinite(k)) {
                bad.push_back(k);
                badTimes.push_back(time(k));
            }
            if (k > 0 && !(time(k) > time(k - 1))) {
                unordered.push_back(k);
                unorderedTimes.push_back(time(k));
            }
        }
    };
    for (const auto& c : track.curves) {
        const auto& keys = c->keys;
        scan(keys.size(), [&](std::size_t k) { return keys[k].time; },
             [&](std::size_t k) {
                 return std::isfinite(keys[k].time) && std::isfinite(keys[k].value) && std::isfinite(keys[k].inSlope) &&
                        std::isfinite(keys[k].outSlope);
             });
    }
    const auto& qk = track.rotation->keys;
    scan(qk.size(), [&](std::size_t k) { return qk[k].time; },
         [&](std::size_t k) { return std::isfinite(qk[k].time) && finite(qk[k].value) && finite(qk[k].inTangent) && finite(qk[k].outTangent); });
    if (!bad.empty())
        sink.add("non-finite", Severity::Error, bad, badTimes, std::to_string(bad.size()) + " keys hold NaN or infinite numbers", "");
    if (!unordered.empty())
        sink.add("non-increasing-times", Severity::Error, unordered, unorderedTimes,
                 std::to_string(unordered.size()) + " key times are not greater than the previous key's", "");
    return bad.empty() && unordered.empty();
}

void checkQuat(const QuatCurve& curve, Sink& sink)
{
    const auto& keys = curve.keys;
    const bool cubic = curve.interpolation == Interpolation::Cubic;
    std::vector<std::size_t> nonUnit, flips, gaps, dips;
    std::vector<double> nonUnitT, flipsT, gapsT, dipsT;
    double worstNorm = 0, widest = 0, lowest = 1;
    for (std::size_t k = 0; k < keys.size(); ++k) {
        const double n = norm(keys[k].value);
        if (std::abs(n - 1) > 1e-3) {
            nonUnit.push_back(k);
            nonUnitT.push_back(keys[k].time);
            worstNorm = std::max(worstNorm, std::abs(n - 1));
        }
        if (k == 0) continue;
        const Quat& a = keys[k - 1].value;
        const Quat& b = keys[k].value;
        if (dot(a, b) < 0) {
            flips.push_back(k);
            flipsT.push_back(keys[k].time);
        }
        const double angle = angleBetween(normalize(a), normalize(b));
        if (curve.interpolation != Interpolation::Constant && angle > kPi / 2 + 1e-5) {  // float32 keys a quarter turn apart are fine
            gaps.push_back(k);
            gapsT.push_back(keys[k].time);
            widest = std::max(widest, angle);
        }
        if (cubic) {
            const double td = keys[k].time - keys[k - 1].time;
            double low = INFINITY;
            for (int s = 1; s < 64; ++s) {
                const double u = s / 64.0;
                const Quat h{hermite(a.x, keys[k - 1].outTangent.x, b.x, keys[k].inTangent.x, td, u),
                             hermite(a.y, keys[k - 1].outTangent.y, b.y, keys[k].inTangent.y, td, u),
                             hermite(a.z, keys[k - 1].outTangent.z, b.z, keys[k].inTangent.z, td, u),
                             hermite(a.w, keys[k - 1].outTangent.w, b.w, keys[k].inTangent.w, td, u)};
                low = std::min(low, norm(h));
            }
            if (low < 0.5) {
                dips.push_back(k - 1);
                dipsT.push_back(keys[k - 1].time);
                lowest = std::min(lowest, low);
            }
        }
    }
    if (!nonUnit.empty())
        sink.add("non-unit-quaternion", Severity::Warning, nonUnit, nonUnitT,
                 std::to_string(nonUnit.size()) + " keys are not unit length (|norm - 1| up to " + std::to_string(worstNorm) + ")", "normalize");
    if (!flips.empty())
        sink.add("quaternion-sign-flip", cubic ? Severity::Error : Severity::Info, flips, flipsT,
                 std::to_string(flips.size()) + " keys have a negative dot product with the previous key" +
                     (cubic ? ": CUBICSPLINE interpolates componentwise and swings the long way"
                            : ": harmless for three.js's slerp, wrong for engines that interpolate componentwise"),
                 "hemisphere");
    if (!dips.empty()) {
        // A dip across a sign flip is the flip's doing; hemisphere fixes both.
        const bool fromFlips = std::all_of(dips.begin(), dips.end(), [&](std::size_t k) {
            return std::find(flips.begin(), flips.end(), k + 1) != flips.end();
        });
        sink.add("cubic-norm-dip", Severity::Error, dips, dipsT,
                 std::to_string(dips.size()) + " CUBICSPLINE segments (by their first key) pass near zero: the un-normalised "
                                               "interpolation falls to norm " + std::to_string(lowest) + ", so the rotation swings",
                 fromFlips ? "hemisphere" : "");
    }
    if (!gaps.empty())
        sink.add("rotation-gap", Severity::Warning, gaps, gapsT,
                 std::to_string(gaps.size()) + " steps between keys are more than 90 degrees (up to " + degrees(widest) +
                     "); the direction slerp takes is fragile",
                 "densify");
    if (constantValues(curve) && hasPlayedTangents(curve))
        sink.add("constant-with-tangents", Severity::Warning, {}, {}, "every key holds the same rotation but the tangents are not zero: the object rocks",
                 "flatten-constant");
    if (cubic && !keys.empty() && (!isZero(keys.front().inTangent) || !isZero(keys.back().outTangent))) {
        std::vector<std::size_t> ends;
        if (!isZero(keys.front().inTangent)) ends.push_back(0);
        if (!isZero(keys.back().outTangent) && (ends.empty() || keys.size() > 1)) ends.push_back(keys.size() - 1);
        std::vector<double> endTimes;
        for (std::size_t k : ends) endTimes.push_back(keys[k].time);
        sink.add("end-tangents", Severity::Info, ends, endTimes, "the first in-tangent or last out-tangent is not zero (never played; glTF writers should zero them)",
                 "zero-end-tangents");
    }
}

const char* const kAxes[] = {"x", "y", "z"};

void checkCurves(const Track& track, Sink& sink)
{
    for (std::size_t c = 0; c < track.curves.size(); ++c) {
        const Curve& curve = *track.curves[c];
        const std::string name = track.curves.size() == 3 ? std::string("curve ") + kAxes[c] : "curve " + std::to_string(c);
        if (constantValues(curve) && hasPlayedSlopes(curve))
            sink.add("constant-with-tangents", Severity::Warning, {}, {}, name + ": every key holds the same value but the slopes are not zero: it rocks",
                     "flatten-constant");
        const auto& keys = curve.keys;
        if (keys.size() >= 2) {
            // Derived and Free modes make the end slopes what they are on purpose; only
            // broken (imported) keys carry a tangent that some writer set.
            std::vector<std::size_t> ends;
            if (keys.front().tangentMode == TangentMode::Broken && keys.front().inSlope != 0) ends.push_back(0);
            if (keys.back().tangentMode == TangentMode::Broken && keys.back().outSlope != 0) ends.push_back(keys.size() - 1);
            if (!ends.empty()) {
                std::vector<double> times;
                for (std::size_t k : ends) times.push_back(keys[k].time);
                sink.add("end-tangents", Severity::Info, ends, times, name + ": the first in-slope or last out-slope is not zero (never played)",
                         "zero-end-tangents");
            }
        }
    }
}

void checkEuler(const Document& doc, const Track& track, Sink& sink)
{
    const std::vector<double> rest = restAngles(doc, track);
    const std::vector<double> times = mergedKeyTimes(track);
    const int middle = axesOf(track.order)[1];
    std::vector<std::size_t> gaps, gimbal;
    std::vector<double> gapsT, gimbalT;
    double widest = 0;
    glm::dvec3 previous{};
    for (std::size_t k = 0; k < times.size(); ++k) {
        const glm::dvec3 e = eulerAt(track, rest, times[k]);
        if (std::abs(std::cos(e[middle])) < std::sin(kDegree)) {
            gimbal.push_back(k);
            gimbalT.push_back(times[k]);
        }
        if (k > 0) {
            // A constant segment jumps: it has no path that a quaternion export could lose.
            bool moves = false;
            double step = 0;
            for (std::size_t c = 0; c < 3 && c < track.curves.size(); ++c) {
                const auto& keys = track.curves[c]->keys;
                const double d = std::abs(e[static_cast<int>(c)] - previous[static_cast<int>(c)]);
                if (keys.size() < 2 || d == 0) continue;
                const double t0 = times[k - 1];
                if (t0 < keys.front().time || t0 >= keys.back().time || keys[segmentAt(keys, t0)].interpolation != Interpolation::Constant) {
                    moves = true;
                    step = std::max(step, d);
                }
            }
            if (moves && step >= kPi - 1e-9) {
                gaps.push_back(k);
                gapsT.push_back(times[k]);
                widest = std::max(widest, step);
            }
        }
        previous = e;
    }
    if (!gaps.empty())
        sink.add("rotation-gap", Severity::Warning, gaps, gapsT,
                 std::to_string(gaps.size()) + " Euler steps of 180 degrees or more between keys (up to " + degrees(widest) +
                     "): an exporter that writes one quaternion per key loses them",
                 "densify");
    if (!gimbal.empty())
        sink.add("gimbal", Severity::Info, gimbal, gimbalT,
                 std::to_string(gimbal.size()) + " keys are within 1 degree of gimbal lock for order " + std::string(toString(track.order)) +
                     " (the middle angle near +-90 degrees): two angles turn about one axis, and a filter or conversion there is unstable",
                 "");
    if (looksLikeDegrees(track))
        sink.add("degrees-as-radians", Severity::Warning, {}, {},
                 "the angles look like degrees stored as radians (more than two turns as radians, at most one turn as degrees)",
                 "degrees-to-radians");
}

std::string targetOf(const Track& track)
{
    switch (track.kind) {
    case TrackKind::Translation: return "translation";
    case TrackKind::Scale: return "scale";
    case TrackKind::EulerRotation:
    case TrackKind::QuatRotation: return "rotation";
    case TrackKind::Weights: return "weights";
    case TrackKind::Property: return track.property;
    }
    return "";
}

}  // namespace

std::vector<Finding> diagnose(const Document& doc)
{
    std::vector<Finding> out;
    for (std::size_t c = 0; c < doc.clips.size(); ++c) {
        const Clip& clip = *doc.clips[c];
        std::map<std::pair<NodeId, std::string>, std::size_t> seen;
        for (std::size_t t = 0; t < clip.tracks.size(); ++t) {
            const Track& track = *clip.tracks[t];
            Sink sink{out, {c, t}};
            const auto [it, fresh] = seen.emplace(std::make_pair(track.node, targetOf(track)), t);
            if (!fresh)
                sink.add("duplicate-target", Severity::Error, {}, {},
                         "the " + targetOf(track) + " of this node is also animated by track " + std::to_string(it->second) +
                             ": three.js blends the two, Kinema plays the last",
                         "");
            if (!checkNumbers(track, sink)) continue;
            if (track.kind == TrackKind::QuatRotation) checkQuat(*track.rotation, sink);
            if (track.kind == TrackKind::EulerRotation) checkEuler(doc, track, sink);
            checkCurves(track, sink);
        }
    }
    return out;
}

}  // namespace kinema
