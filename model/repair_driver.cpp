#include "model/repair_driver.h"

#include "model/repair_util.h"

namespace kinema {

using namespace repair_detail;

namespace {

std::string where(const char* operation, TrackRef ref)
{
    return std::string(operation) + ": clip " + std::to_string(ref.clip) + " track " + std::to_string(ref.track);
}

// The named tracks (each one the repair applies to), or, when none are named, every track
// it applies to.
std::vector<TrackRef> chosenTracks(const Document& doc, const RepairScope& scope)
{
    std::vector<TrackRef> out;
    if (!scope.named.empty()) {
        for (const TrackRef& ref : scope.named) {
            if (!scope.applies(trackAt(doc, ref))) throw EditError(where(scope.operation, ref) + " is not a track this repair works on");
            out.push_back(ref);
        }
        return out;
    }
    for (std::size_t c = 0; c < doc.clips.size(); ++c)
        for (std::size_t t = 0; t < doc.clips[c]->tracks.size(); ++t)
            if (scope.applies(*doc.clips[c]->tracks[t])) out.push_back({c, t});
    return out;
}

double deviation(const Document& doc, const Track& before, const Track& after)
{
    if (before.kind == TrackKind::QuatRotation || before.kind == TrackKind::EulerRotation)
        return rotationDeviationDegrees(before, after, restRotation(doc, before));
    return curveDeviation(before, after);
}

void replaceTrack(Document& doc, TrackRef ref, Track track)
{
    Clip& clip = doc.clips[ref.clip].edit();
    track.id = clip.tracks[ref.track]->id;  // a repaired track is the same track to the views
    clip.tracks[ref.track] = std::move(track);
}

}  // namespace

std::function<std::string(double)> plainMessage(std::string message)
{
    return [m = std::move(message)](double) { return m; };
}

TrackOutcome TrackOutcome::refuse(std::string reason)
{
    TrackOutcome out;
    out.refusal = std::move(reason);
    return out;
}

RepairResult runTrackRepair(Document doc, const RepairScope& scope, const TrackTransform& transform)
{
    RepairResult result;
    for (const TrackRef& ref : chosenTracks(doc, scope)) {
        // A copy: replaceTrack below frees the track a reference would point at. Each track
        // is read from the document as repaired so far, so a track named twice is repaired
        // twice, as a second run of the repair would.
        const Track before = trackAt(doc, ref);
        TrackOutcome outcome = transform(doc, ref, before);
        if (!outcome.refusal.empty()) throw EditError(where(scope.operation, ref) + ": " + outcome.refusal);
        if (!outcome.repair) continue;
        TrackRepair& repaired = *outcome.repair;
        RepairChange change{ref, scope.operation, std::move(repaired.keys), repaired.keysAdded, 0, ""};
        change.maxDeviation = deviation(doc, before, repaired.track);
        if (repaired.message) change.message = repaired.message(change.maxDeviation);
        replaceTrack(doc, ref, std::move(repaired.track));
        result.changes.push_back(std::move(change));
    }
    result.doc = std::move(doc);
    return result;
}

}  // namespace kinema
