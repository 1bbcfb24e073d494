#include "editor/repair_actions.h"

#include <QStringList>

#include <algorithm>

#include "editor/document_model.h"

namespace kinema::editor {

QString describeChanges(const Document& doc, const std::vector<RepairChange>& changes)
{
    QStringList lines;
    for (const RepairChange& c : changes) {
        const Clip& clip = *doc.clips[c.track.clip];
        const Track& track = *clip.tracks[c.track.track];
        // As kinema-cli fix: rotations (and the conversions' results) deviate in degrees.
        const bool rotation = track.kind == TrackKind::EulerRotation || track.kind == TrackKind::QuatRotation ||
                              c.operation == "to-quaternion" || c.operation == "to-euler";
        lines << QStringLiteral("clip \"%1\" track %2 (node %3) %4: %5 keys changed, %6 added; motion moved up to %7%8 — %9")
                     .arg(QString::fromStdString(clip.name))
                     .arg(c.track.track)
                     .arg(doc.scene->indexOf(track.node))
                     .arg(QString::fromStdString(c.operation))
                     .arg(c.keys.size() - std::min(c.keys.size(), c.keysAdded))
                     .arg(c.keysAdded)
                     .arg(c.maxDeviation, 0, 'g', 4)
                     .arg(rotation ? QStringLiteral("°") : QString())
                     .arg(QString::fromStdString(c.message));
    }
    return lines.join(QLatin1Char('\n'));
}

AppliedRepair pushRepair(DocumentModel& model, RepairResult result, const std::string& label)
{
    AppliedRepair applied;
    applied.changed = !(result.doc == model.document());
    applied.report = applied.changed ? describeChanges(result.doc, result.changes)
                                     : QStringLiteral("%1: nothing to change").arg(QString::fromStdString(label));
    applied.changes = std::move(result.changes);
    if (applied.changed) model.push(std::move(result.doc), label);
    return applied;
}

AppliedRepair applyOperation(DocumentModel& model, const std::string& op, TrackRef track, std::optional<EulerOrder> order,
                             const std::string& label)
{
    RepairOptions o;
    o.tracks = {track};
    RepairResult r = runRepairOperation(op, model.document(), o, order);
    return pushRepair(model, std::move(r), label);
}

RepairPlanOptions fixOptions(const Finding& f)
{
    RepairPlanOptions options;
    options.only = {f.kind};
    options.repair.tracks = {f.track};
    return options;
}

QString whyNoFix(const Finding& f)
{
    if (!f.fix.empty()) return {};
    // docs/ROTATION-REPAIR.md: the kinds no repair can guess.
    if (f.kind == "non-finite") return QStringLiteral("No automatic fix: which number was meant cannot be guessed; edit the key by hand.");
    if (f.kind == "non-increasing-times")
        return QStringLiteral("No automatic fix: which key time is wrong cannot be guessed; retime the keys by hand.");
    if (f.kind == "duplicate-target")
        return QStringLiteral("No automatic fix: which of the two tracks was meant is a guess; delete one of them.");
    if (f.kind == "gimbal")
        return QStringLiteral("No automatic fix: the keys are valid. Convert the track to quaternion (Rotation menu) if it matters.");
    if (f.kind == "cubic-norm-dip")
        return QStringLiteral("No automatic fix: the dip does not come from a sign flip, so flipping keys would not remove it.");
    return QStringLiteral("No automatic fix for this finding.");
}

}  // namespace kinema::editor
