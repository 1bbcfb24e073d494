#include "editor/dope_rows.h"

#include <algorithm>
#include <map>

namespace kinema::editor {

namespace {

QString trackLabel(const Track& track)
{
    if (!track.name.empty()) return QString::fromStdString(track.name);
    if (track.kind == TrackKind::Property) return QString::fromStdString(track.property);
    const auto kind = toString(track.kind);
    return QString::fromUtf8(kind.data(), static_cast<qsizetype>(kind.size()));
}

void sortUnique(std::vector<double>& times)
{
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
}

const Clip* findClip(const Document& doc, ClipId clip)
{
    const int index = clip == 0 ? -1 : doc.clipIndexOf(clip);
    return index < 0 ? nullptr : &*doc.clips[static_cast<std::size_t>(index)];
}

}  // namespace

std::vector<double> keyTimes(const Track& track)
{
    std::vector<double> times;
    if (track.kind == TrackKind::QuatRotation) {
        for (const QuatKey& k : track.rotation->keys) times.push_back(k.time);
    } else {
        for (const auto& curve : track.curves)
            for (const Key& k : curve->keys) times.push_back(k.time);
    }
    sortUnique(times);
    return times;
}

std::vector<DopeRow> buildRows(const Document& doc, ClipId clipId, const std::set<NodeId>& collapsed)
{
    std::vector<DopeRow> rows;
    const Clip* clip = findClip(doc, clipId);
    if (!clip) return rows;
    const NodeLookup lookup(*doc.scene);
    // Node groups keyed by their place: scene index, then missing nodes by id after them all.
    std::map<std::pair<std::size_t, NodeId>, std::vector<const Track*>> groups;
    for (const auto& track : clip->tracks) {
        const int index = lookup.indexOf(track->node);
        const std::size_t place = index < 0 ? doc.scene->nodes.size() : static_cast<std::size_t>(index);
        groups[{place, track->node}].push_back(&*track);
    }
    for (const auto& [place, tracks] : groups) {
        const NodeId node = place.second;
        DopeRow summary;
        summary.kind = DopeRow::Kind::Node;
        summary.node = node;
        summary.label = place.first < doc.scene->nodes.size()
                            ? QString::fromStdString(doc.scene->nodes[place.first].name)
                            : QStringLiteral("(missing node %1)").arg(node);
        summary.collapsed = collapsed.count(node) > 0;
        std::vector<DopeRow> trackRows;
        for (const Track* track : tracks) {
            DopeRow row;
            row.node = node;
            row.track = track->id;
            row.label = summary.label + QStringLiteral(" · ") + trackLabel(*track);
            row.times = keyTimes(*track);
            for (double t : row.times) row.marks.push_back({track->id, t});
            summary.times.insert(summary.times.end(), row.times.begin(), row.times.end());
            summary.marks.insert(summary.marks.end(), row.marks.begin(), row.marks.end());
            trackRows.push_back(std::move(row));
        }
        sortUnique(summary.times);
        std::sort(summary.marks.begin(), summary.marks.end());
        rows.push_back(std::move(summary));
        if (!collapsed.count(node)) rows.insert(rows.end(), trackRows.begin(), trackRows.end());
    }
    return rows;
}

std::vector<KeyMark> marksAt(const DopeRow& row, double time)
{
    std::vector<KeyMark> out;
    for (const KeyMark& m : row.marks)
        if (m.time == time) out.push_back(m);
    return out;
}

MarkSet existingMarks(const Document& doc, ClipId clipId, const MarkSet& selection)
{
    MarkSet kept;
    const Clip* clip = findClip(doc, clipId);
    if (!clip || selection.empty()) return kept;
    bool looked = false;  // the selection is sorted by track: one look-up per track
    TrackId last = 0;
    std::vector<double> times;
    for (const KeyMark& m : selection) {
        if (!looked || m.track != last) {
            looked = true;
            last = m.track;
            const int index = clip->trackIndex(m.track);
            times = index < 0 ? std::vector<double>{} : keyTimes(*clip->tracks[static_cast<std::size_t>(index)]);
        }
        if (std::binary_search(times.begin(), times.end(), m.time)) kept.insert(m);
    }
    return kept;
}

}  // namespace kinema::editor
