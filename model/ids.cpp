#include "model/ids.h"

#include <algorithm>
#include <unordered_set>

namespace kinema {

namespace {
// Fresh ids for the items whose id is 0 or repeats an earlier one; `id` reads or writes an
// item's id with `get` and gives one with `set` (which copies a shared item only then).
template <class Items, class Get, class Set>
bool assign(Items& items, Get get, Set set)
{
    std::unordered_set<std::uint32_t> seen;
    bool needed = false;
    for (const auto& item : items) needed |= get(item) == 0 || !seen.insert(get(item)).second;
    if (!needed) return false;
    std::uint32_t next = 1;
    for (const auto& item : items) next = std::max(next, get(item) + 1);
    seen.clear();
    for (auto& item : items)
        if (get(item) == 0 || !seen.insert(get(item)).second) set(item, next++);
    return true;
}
}  // namespace

bool assignMissingIds(Clip& clip)
{
    return assign(
        clip.tracks, [](const Cow<Track>& t) { return t->id; }, [](Cow<Track>& t, TrackId id) { t.edit().id = id; });
}

bool assignMissingIds(Document& doc)
{
    bool changed = assign(
        doc.clips, [](const Cow<Clip>& c) { return c->id; }, [](Cow<Clip>& c, ClipId id) { c.edit().id = id; });
    for (Cow<Clip>& clip : doc.clips) {
        bool missing = false;
        std::unordered_set<TrackId> seen;
        for (const auto& t : clip->tracks) missing |= t->id == 0 || !seen.insert(t->id).second;
        if (missing) changed |= assignMissingIds(clip.edit());
    }
    changed |= assign(
        doc.graphs, [](const Cow<BlendGraph>& g) { return g->id; }, [](Cow<BlendGraph>& g, GraphId id) { g.edit().id = id; });
    return changed;
}

}  // namespace kinema
