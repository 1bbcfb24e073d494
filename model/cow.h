#pragma once
// Cow<T>: a value with structural sharing. Copies share one immutable T; edit() gives the
// caller a private copy. History snapshots rely on this: an edit copies only the clip,
// track and curve it touches, and everything else stays shared with the previous entry.
#include <memory>
#include <utility>

namespace kinema {

template <class T>
class Cow {
public:
    Cow() : p_(std::make_shared<const T>()) {}
    Cow(T value) : p_(std::make_shared<const T>(std::move(value))) {}  // NOLINT: implicit by design

    const T& get() const { return *p_; }
    const T& operator*() const { return *p_; }
    const T* operator->() const { return p_.get(); }

    // Always copies, so a snapshot held elsewhere can never be changed through this one.
    // Call it once per edit and keep the reference.
    T& edit()
    {
        auto fresh = std::make_shared<T>(*p_);
        T* raw = fresh.get();
        p_ = std::move(fresh);
        return *raw;
    }

    bool sharesWith(const Cow& other) const { return p_ == other.p_; }

    friend bool operator==(const Cow& a, const Cow& b) { return a.p_ == b.p_ || *a.p_ == *b.p_; }

private:
    std::shared_ptr<const T> p_;
};

}  // namespace kinema
