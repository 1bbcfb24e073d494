#pragma once
// Selected keys and tangent handles, by channel index and key index. Sorted and unique, so
// membership is a binary search and 10,000 selected keys stay cheap to paint and drag.
#include <compare>
#include <cstddef>
#include <vector>

namespace kinema::editor {

enum class KeyPart : unsigned char { Key, InHandle, OutHandle };

struct KeyId {
    std::size_t channel = 0;
    std::size_t key = 0;
    KeyPart part = KeyPart::Key;
    auto operator<=>(const KeyId&) const = default;
};

class Selection {
public:
    bool empty() const { return items_.empty(); }
    std::size_t size() const { return items_.size(); }
    const std::vector<KeyId>& items() const { return items_; }
    bool contains(const KeyId& id) const;
    void clear() { items_.clear(); }
    void add(const KeyId& id);
    void remove(const KeyId& id);
    void toggle(const KeyId& id);
    void set(std::vector<KeyId> ids);
    void addAll(const std::vector<KeyId>& ids);
    void toggleAll(const std::vector<KeyId>& ids);

    // Key indices (Key parts) of one channel, ascending.
    std::vector<std::size_t> keysOf(std::size_t channel) const;
    // Whether the key shows its handles: the key or one of its handles is selected.
    bool showsHandles(std::size_t channel, std::size_t key) const;

private:
    std::vector<KeyId> items_;
};

}  // namespace kinema::editor
