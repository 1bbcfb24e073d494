#include "model/repair_plan.h"

#include <algorithm>
#include <set>

namespace kinema {

namespace {
// Operations no finding suggests: they run on every track they apply to (or the chosen).
const std::set<std::string> kExplicit = {"reinterpret-order", "euler-filter", "change-order", "to-quaternion", "to-euler"};

bool named(const std::vector<std::string>& list, const std::string& s) { return std::find(list.begin(), list.end(), s) != list.end(); }

RepairResult run(const std::string& op, Document doc, const RepairOptions& o, const std::optional<EulerOrder>& order)
{
    if (op == "reinterpret-order") return reinterpretEulerOrder(std::move(doc), *order, o);
    if (op == "degrees-to-radians") return degreesToRadians(std::move(doc), o);
    if (op == "euler-filter") return eulerFilter(std::move(doc), o);
    if (op == "change-order") return changeEulerOrder(std::move(doc), *order, o);
    if (op == "normalize") return normalizeQuaternions(std::move(doc), o);
    if (op == "hemisphere") return hemisphereContinuity(std::move(doc), o);
    if (op == "flatten-constant") return flattenConstantChannels(std::move(doc), o);
    if (op == "zero-end-tangents") return zeroEndTangents(std::move(doc), o);
    if (op == "densify") return densifyRotations(std::move(doc), o);
    if (op == "to-quaternion") return eulerToQuaternion(std::move(doc), o);
    return quaternionToEuler(std::move(doc), *order, o);  // to-euler
}

bool applies(const std::string& op, const Track& t)
{
    const bool euler = t.kind == TrackKind::EulerRotation, quat = t.kind == TrackKind::QuatRotation;
    if (op == "to-euler") return quat;
    return euler;  // the other explicit operations work on Euler tracks
}
}  // namespace

const std::vector<std::string>& repairOperations()
{
    static const std::vector<std::string> ops = {"reinterpret-order", "degrees-to-radians", "euler-filter", "change-order",
                                                 "normalize",         "hemisphere",         "flatten-constant", "zero-end-tangents",
                                                 "densify",           "to-quaternion",      "to-euler"};
    return ops;
}

RepairPlanResult repairDocument(Document doc, const RepairPlanOptions& options)
{
    RepairPlanResult result;
    result.before = diagnose(doc);
    // Which operations run: those named, those whose findings are named, or all that
    // the findings suggest.
    std::set<std::string> wanted;
    const auto& kinds = findingKinds();
    for (const std::string& s : options.only) {
        if (named(repairOperations(), s)) {
            wanted.insert(s);
        } else if (named(kinds, s)) {
            // The repair diagnose suggests for this kind (none for errors it cannot guess).
            static const std::vector<std::pair<std::string, std::string>> kFixOf = {
                {"degrees-as-radians", "degrees-to-radians"}, {"non-unit-quaternion", "normalize"},
                {"quaternion-sign-flip", "hemisphere"},        {"cubic-norm-dip", "hemisphere"},
                {"constant-with-tangents", "flatten-constant"}, {"end-tangents", "zero-end-tangents"},
                {"rotation-gap", "densify"}};
            for (const auto& [kind, op] : kFixOf)
                if (kind == s) wanted.insert(op);
        } else {
            throw EditError("unknown finding kind or repair \"" + s + "\"");
        }
    }
    const bool suggested = options.only.empty();
    for (const std::string& op : repairOperations())
        if ((op == "to-euler" || op == "change-order" || op == "reinterpret-order") && wanted.count(op) && !options.order)
            throw EditError(op + " needs an Euler order");

    using Refs = std::set<std::pair<std::size_t, std::size_t>>;
    auto key = [](const TrackRef& r) { return std::make_pair(r.clip, r.track); };
    for (const std::string& op : repairOperations()) {
        const bool isExplicit = kExplicit.count(op) > 0;
        if (suggested ? isExplicit : !wanted.count(op)) continue;
        // Findings now (an earlier repair may have fixed some); tracks with numbers no
        // repair can trust are left alone.
        const std::vector<Finding> findings = diagnose(doc);
        Refs broken, flagged;
        for (const Finding& f : findings) {
            if (f.kind == "non-finite" || f.kind == "non-increasing-times") broken.insert(key(f.track));
            if (f.fix == op) flagged.insert(key(f.track));
        }
        const auto& scope = options.repair.tracks;
        auto inScope = [&](const TrackRef& r) { return scope.empty() || std::find(scope.begin(), scope.end(), r) != scope.end(); };
        RepairOptions o = options.repair;
        o.tracks.clear();
        if (isExplicit) {
            for (std::size_t c = 0; c < doc.clips.size(); ++c)
                for (std::size_t t = 0; t < doc.clips[c]->tracks.size(); ++t) {
                    const TrackRef r{c, t};
                    if (inScope(r) && !broken.count(key(r)) && applies(op, *doc.clips[c]->tracks[t])) o.tracks.push_back(r);
                }
        } else {
            for (const auto& [c, t] : flagged) {
                const TrackRef r{c, t};
                if (inScope(r) && !broken.count(key(r))) o.tracks.push_back(r);
            }
        }
        if (o.tracks.empty()) continue;
        RepairResult step = run(op, std::move(doc), o, options.order);
        doc = std::move(step.doc);
        for (RepairChange& c : step.changes) result.changes.push_back(std::move(c));
    }
    result.after = diagnose(doc);
    result.doc = std::move(doc);
    return result;
}

}  // namespace kinema
