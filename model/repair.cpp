#include "model/repair.h"

#include <algorithm>
#include <cmath>

#include "model/repair_driver.h"
#include "model/repair_util.h"
#include "model/tangents.h"

// Each repair is its transform of one track; model/repair_driver.h chooses the tracks,
// measures the deviation, replaces them and reports.
namespace kinema {

using namespace repair_detail;

namespace {

bool isQuat(const Track& t) { return t.kind == TrackKind::QuatRotation; }
bool isEuler(const Track& t) { return t.kind == TrackKind::EulerRotation; }
bool hasCurves(const Track& t) { return !t.curves.empty(); }

}  // namespace

RepairResult hemisphereContinuity(Document doc, const RepairOptions& options)
{
    return runTrackRepair(std::move(doc), {"hemisphere", options.tracks, isQuat}, [](const Document&, TrackRef, const Track& before) -> TrackOutcome {
        QuatCurve curve = *before.rotation;
        auto& keys = curve.keys;
        std::vector<std::size_t> negated;
        std::size_t kept = 0;
        for (std::size_t i = 1; i < keys.size(); ++i) {
            if (dot(keys[i - 1].value, keys[i].value) >= 0) continue;
            keys[i].value = -keys[i].value;
            negated.push_back(i);
            if (curve.interpolation != Interpolation::Cubic) {
                keys[i].inTangent = -keys[i].inTangent;
                keys[i].outTangent = -keys[i].outTangent;
                continue;
            }
            // Negated with its key, a tangent must still point along the curve: towards the
            // next key and away from the previous one. A file whose keys were negated
            // without their tangents (sign-canonicalised) has them right un-negated.
            const Quat& q = keys[i].value;
            double along = dot(keys[i].inTangent, q + -keys[i - 1].value) / (keys[i].time - keys[i - 1].time);
            if (i + 1 < keys.size()) {
                const Quat next = dot(q, keys[i + 1].value) < 0 ? -keys[i + 1].value : keys[i + 1].value;
                along += dot(keys[i].outTangent, next + -q) / (keys[i + 1].time - keys[i].time);
            }
            // `along` is for the tangents as stored; negated they would score -along.
            if (along > 0) {
                ++kept;
            } else {
                keys[i].inTangent = -keys[i].inTangent;
                keys[i].outTangent = -keys[i].outTangent;
            }
        }
        if (negated.empty()) return {};
        std::string message = std::to_string(negated.size()) + " keys negated onto the previous key's hemisphere";
        if (kept) message += "; " + std::to_string(kept) + " kept their tangents, which already pointed along the curve (keys sign-canonicalised without their tangents)";
        Track track = before;
        track.rotation = std::move(curve);
        return TrackRepair{std::move(track), std::move(negated), 0, plainMessage(std::move(message))};
    });
}

RepairResult normalizeQuaternions(Document doc, const RepairOptions& options)
{
    return runTrackRepair(std::move(doc), {"normalize", options.tracks, isQuat}, [](const Document&, TrackRef, const Track& before) -> TrackOutcome {
        QuatCurve curve = *before.rotation;
        std::vector<std::size_t> changed;
        for (std::size_t k = 0; k < curve.keys.size(); ++k) {
            QuatKey& key = curve.keys[k];
            const double n = norm(key.value);
            if (std::abs(n - 1) <= 1e-3) continue;
            changed.push_back(k);
            if (n == 0) {
                key.value = Quat{};
                continue;
            }
            key.value = key.value * (1 / n);
            key.inTangent = key.inTangent * (1 / n);
            key.outTangent = key.outTangent * (1 / n);
        }
        if (changed.empty()) return {};
        const std::string message = std::to_string(changed.size()) + " keys normalised (tangents scaled with them)";
        Track track = before;
        track.rotation = std::move(curve);
        return TrackRepair{std::move(track), std::move(changed), 0, plainMessage(message)};
    });
}

RepairResult eulerFilter(Document doc, const RepairOptions& options)
{
    return runTrackRepair(std::move(doc), {"euler-filter", options.tracks, isEuler}, [](const Document&, TrackRef, const Track& before) -> TrackOutcome {
        std::vector<Curve> curves;
        for (const auto& c : before.curves) curves.push_back(*c);
        std::vector<std::size_t> moved;
        const bool shared = curves.size() == 3 && !curves[0].keys.empty() &&
                            std::all_of(curves.begin(), curves.end(), [&](const Curve& c) {
                                if (c.keys.size() != curves[0].keys.size()) return false;
                                for (std::size_t k = 0; k < c.keys.size(); ++k)
                                    if (c.keys[k].time != curves[0].keys[k].time) return false;
                                return true;
                            });
        auto shift = [&](Key& key, double value, std::size_t k) {
            if (value == key.value) return;
            key.value = value;
            if (std::find(moved.begin(), moved.end(), k) == moved.end()) moved.push_back(k);
        };
        if (shared) {
            glm::dvec3 previous(curves[0].keys[0].value, curves[1].keys[0].value, curves[2].keys[0].value);
            for (std::size_t k = 1; k < curves[0].keys.size(); ++k) {
                const glm::dvec3 e(curves[0].keys[k].value, curves[1].keys[k].value, curves[2].keys[k].value);
                const glm::dvec3 best = closestEuler(e, previous, before.order);
                for (int c = 0; c < 3; ++c) shift(curves[static_cast<std::size_t>(c)].keys[k], best[c], k);
                previous = best;
            }
        } else {
            // Blender's one-curve pass: each key within pi of the previous one, by whole turns.
            for (Curve& c : curves)
                for (std::size_t k = 1; k < c.keys.size(); ++k) {
                    const double previous = c.keys[k - 1].value;
                    shift(c.keys[k], c.keys[k].value + 2 * kPi * std::round((previous - c.keys[k].value) / (2 * kPi)), k);
                }
        }
        if (moved.empty()) return {};
        std::sort(moved.begin(), moved.end());
        Track track = before;
        for (std::size_t c = 0; c < curves.size(); ++c) {
            updateTangents(curves[c]);
            track.curves[c] = std::move(curves[c]);
        }
        const std::string message = std::to_string(moved.size()) + " keys moved to the equivalent angles closest to the previous key (order " +
                                    std::string(toString(track.order)) + ")";
        return TrackRepair{std::move(track), std::move(moved), 0, plainMessage(message)};
    });
}

RepairResult degreesToRadians(Document doc, const RepairOptions& options)
{
    // By default only the tracks the heuristic flags: elsewhere this would break good data.
    const auto applies = [&](const Track& t) { return isEuler(t) && (!options.tracks.empty() || looksLikeDegrees(t)); };
    return runTrackRepair(std::move(doc), {"degrees-to-radians", options.tracks, applies}, [](const Document&, TrackRef, const Track& before) -> TrackOutcome {
        Track track = before;
        std::size_t n = 0;
        for (auto& c : track.curves) {
            Curve curve = *c;
            for (Key& k : curve.keys) {
                k.value *= kDegree;
                k.inSlope *= kDegree;
                k.outSlope *= kDegree;
            }
            n = std::max(n, curve.keys.size());
            c = std::move(curve);
        }
        std::vector<std::size_t> keys;
        for (std::size_t k = 0; k < n; ++k) keys.push_back(k);
        return TrackRepair{std::move(track), std::move(keys), 0, plainMessage("angles and slopes multiplied by pi/180")};
    });
}

RepairResult zeroEndTangents(Document doc, const RepairOptions& options)
{
    const auto applies = [](const Track& t) { return isQuat(t) || hasCurves(t); };
    return runTrackRepair(std::move(doc), {"zero-end-tangents", options.tracks, applies}, [](const Document&, TrackRef, const Track& before) -> TrackOutcome {
        Track track = before;
        std::vector<std::size_t> changed;
        auto mark = [&](std::size_t k) {
            if (std::find(changed.begin(), changed.end(), k) == changed.end()) changed.push_back(k);
        };
        if (isQuat(track) && track.rotation->interpolation == Interpolation::Cubic && !track.rotation->keys.empty()) {
            QuatCurve curve = *track.rotation;
            if (!isZero(curve.keys.front().inTangent)) {
                curve.keys.front().inTangent = {0, 0, 0, 0};
                mark(0);
            }
            if (!isZero(curve.keys.back().outTangent)) {
                curve.keys.back().outTangent = {0, 0, 0, 0};
                mark(curve.keys.size() - 1);
            }
            track.rotation = std::move(curve);
        }
        for (auto& c : track.curves) {
            if (c->keys.size() < 2) continue;
            const Key& first = c->keys.front();
            const Key& last = c->keys.back();
            // Only Broken keys: derived and Free modes give end slopes on purpose (diagnose).
            const bool in = first.tangentMode == TangentMode::Broken && first.inSlope != 0;
            const bool out = last.tangentMode == TangentMode::Broken && last.outSlope != 0;
            if (!in && !out) continue;
            Curve curve = *c;
            if (in) {
                curve.keys.front().inSlope = 0;
                mark(0);
            }
            if (out) {
                curve.keys.back().outSlope = 0;
                mark(curve.keys.size() - 1);
            }
            c = std::move(curve);
        }
        if (changed.empty()) return {};
        return TrackRepair{std::move(track), std::move(changed), 0, plainMessage("first in-tangent / last out-tangent set to zero (they are never played)")};
    });
}

RepairResult flattenConstantChannels(Document doc, const RepairOptions& options)
{
    const auto applies = [](const Track& t) { return isQuat(t) || hasCurves(t); };
    return runTrackRepair(std::move(doc), {"flatten-constant", options.tracks, applies}, [](const Document&, TrackRef, const Track& before) -> TrackOutcome {
        Track track = before;
        std::vector<std::size_t> changed;
        std::size_t channels = 0;
        if (isQuat(track) && constantValues(*track.rotation) && hasPlayedTangents(*track.rotation)) {
            QuatCurve curve = *track.rotation;
            for (QuatKey& k : curve.keys) k.inTangent = k.outTangent = {0, 0, 0, 0};
            for (std::size_t k = 0; k < curve.keys.size(); ++k) changed.push_back(k);
            track.rotation = std::move(curve);
            ++channels;
        }
        for (auto& c : track.curves) {
            if (!constantValues(*c) || !hasPlayedSlopes(*c)) continue;
            Curve curve = *c;
            for (Key& k : curve.keys) {
                k.inSlope = k.outSlope = 0;
                k.tangentMode = TangentMode::Flat;
            }
            for (std::size_t k = 0; k < curve.keys.size(); ++k)
                if (std::find(changed.begin(), changed.end(), k) == changed.end()) changed.push_back(k);
            c = std::move(curve);
            ++channels;
        }
        if (!channels) return {};
        std::sort(changed.begin(), changed.end());
        const std::string message = std::to_string(channels) + " constant channels flattened (tangents zero: no more rocking)";
        return TrackRepair{std::move(track), std::move(changed), 0, plainMessage(message)};
    });
}

RepairResult reinterpretEulerOrder(Document doc, EulerOrder order, const RepairOptions& options)
{
    return runTrackRepair(std::move(doc), {"reinterpret-order", options.tracks, isEuler}, [order](const Document&, TrackRef, const Track& before) -> TrackOutcome {
        if (before.order == order) return {};
        Track track = before;
        track.order = order;
        const std::string message = "order " + std::string(toString(before.order)) + " reinterpreted as " + std::string(toString(order)) +
                                    " (the angles are kept)";
        return TrackRepair{std::move(track), {}, 0, plainMessage(message)};
    });
}

}  // namespace kinema
