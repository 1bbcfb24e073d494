#include "editor/selection.h"

#include <algorithm>

namespace kinema::editor {

bool Selection::contains(const KeyId& id) const { return std::binary_search(items_.begin(), items_.end(), id); }

void Selection::add(const KeyId& id)
{
    auto it = std::lower_bound(items_.begin(), items_.end(), id);
    if (it == items_.end() || *it != id) items_.insert(it, id);
}

void Selection::remove(const KeyId& id)
{
    auto it = std::lower_bound(items_.begin(), items_.end(), id);
    if (it != items_.end() && *it == id) items_.erase(it);
}

void Selection::toggle(const KeyId& id)
{
    if (contains(id))
        remove(id);
    else
        add(id);
}

void Selection::set(std::vector<KeyId> ids)
{
    // A drag hands back its keys in order on every mouse move: skip the sort then.
    if (!std::is_sorted(ids.begin(), ids.end())) std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    items_ = std::move(ids);
}

void Selection::addAll(const std::vector<KeyId>& ids)
{
    std::vector<KeyId> all = items_;
    all.insert(all.end(), ids.begin(), ids.end());
    set(std::move(all));
}

void Selection::toggleAll(const std::vector<KeyId>& ids)
{
    for (const KeyId& id : ids) toggle(id);
}

std::vector<std::size_t> Selection::keysOf(std::size_t channel) const
{
    std::vector<std::size_t> keys;
    auto it = std::lower_bound(items_.begin(), items_.end(), KeyId{channel, 0, KeyPart::Key});
    for (; it != items_.end() && it->channel == channel; ++it)
        if (it->part == KeyPart::Key) keys.push_back(it->key);
    return keys;
}

bool Selection::showsHandles(std::size_t channel, std::size_t key) const
{
    auto it = std::lower_bound(items_.begin(), items_.end(), KeyId{channel, key, KeyPart::Key});
    return it != items_.end() && it->channel == channel && it->key == key;
}

}  // namespace kinema::editor
