#include "model/repair_plan.h"

#include <algorithm>
#include <set>

namespace kinema {

namespace {
bool named(const std::vector<std::string>& list, const std::string& s) { return std::find(list.begin(), list.end(), s) != list.end(); }

bool applies(const std::string& op, const Track& t)
{
    const bool euler = t.kind == TrackKind::EulerRotation, quat = t.kind == TrackKind::QuatRotation;
    if (op == "to-euler") return quat;
    return euler;  // the other explicit operations work on Euler tracks
}

template <RepairResult (*F)(Document, const RepairOptions&)>
RepairResult plain(Document doc, const RepairOptions& o, std::optional<EulerOrder>)
{
    return F(std::move(doc), o);
}

template <RepairResult (*F)(Document, EulerOrder, const RepairOptions&)>
RepairResult ordered(Document doc, const RepairOptions& o, std::optional<EulerOrder> order)
{
    return F(std::move(doc), *order, o);
}
}  // namespace

const std::vector<RepairOperation>& repairOperationTable()
{
    // name, label, help, needs order, explicit only, in the Rotation menu, run
    static const std::vector<RepairOperation> table = {
        {"reinterpret-order", "Reinterpret Euler order (keep numbers)", "The same angles read in another order: for a file exported with the wrong order",
         true, true, true, ordered<reinterpretEulerOrder>},
        {"degrees-to-radians", "Degrees → radians", "Values and slopes of the selected Euler track times π/180", false, false, true,
         plain<degreesToRadians>},
        {"euler-filter", "Euler filter", "Each key brought to the equivalent angles nearest the previous key", false, true, true,
         plain<eulerFilter>},
        {"change-order", "Change Euler order (keep motion)", "Other angles in another order that give the same rotations", true, true, true,
         ordered<changeEulerOrder>},
        {"normalize", "Normalise quaternions", "Every quaternion key scaled to unit length", false, false, false, plain<normalizeQuaternions>},
        {"hemisphere", "Hemisphere continuity", "Keys negated where they flip to the other hemisphere", false, false, false,
         plain<hemisphereContinuity>},
        {"flatten-constant", "Flatten constant channels", "Channels that hold one value get zero slopes, so they stop rocking", false, false, false,
         plain<flattenConstantChannels>},
        {"zero-end-tangents", "Zero end tangents", "The first in-tangent and the last out-tangent set to zero (never played)", false, false, false,
         plain<zeroEndTangents>},
        {"densify", "Densify rotations", "Keys inserted wherever consecutive rotations are more than 90° apart", false, false, false,
         plain<densifyRotations>},
        {"to-quaternion", "Convert Euler → quaternion", "The selected Euler track becomes a CUBICSPLINE quaternion track (within 0.01°)",
         false, true, true, plain<eulerToQuaternion>},
        {"to-euler", "Convert quaternion → Euler", "The selected quaternion track becomes Euler angles in the chosen order", true, true, true,
         ordered<quaternionToEuler>},
    };
    return table;
}

const RepairOperation* findRepairOperation(const std::string& name)
{
    for (const RepairOperation& op : repairOperationTable())
        if (op.name == name) return &op;
    return nullptr;
}

const std::vector<std::string>& repairOperations()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (const RepairOperation& op : repairOperationTable()) out.push_back(op.name);
        return out;
    }();
    return names;
}

RepairResult runRepairOperation(const std::string& name, Document doc, const RepairOptions& options, std::optional<EulerOrder> order)
{
    const RepairOperation* op = findRepairOperation(name);
    if (!op) throw EditError("unknown repair \"" + name + "\"");
    if (op->needsOrder && !order) throw EditError(name + " needs an Euler order");
    return op->run(std::move(doc), options, order);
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
    for (const RepairOperation& op : repairOperationTable())
        if (op.needsOrder && wanted.count(op.name) && !options.order) throw EditError(op.name + " needs an Euler order");

    using Refs = std::set<std::pair<std::size_t, std::size_t>>;
    auto key = [](const TrackRef& r) { return std::make_pair(r.clip, r.track); };
    for (const std::string& op : repairOperations()) {
        const bool isExplicit = findRepairOperation(op)->explicitOnly;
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
        RepairResult step = runRepairOperation(op, std::move(doc), o, options.order);
        doc = std::move(step.doc);
        for (RepairChange& c : step.changes) result.changes.push_back(std::move(c));
    }
    result.after = diagnose(doc);
    result.doc = std::move(doc);
    return result;
}

}  // namespace kinema
