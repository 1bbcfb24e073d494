#pragma once
// CowVector<T>: a vector whose storage is shared between copies, as a tree of chunks of 32
// (a persistent radix tree: leaves of 32 elements, inner nodes of 32 children). Copying one
// copies one pointer; writing through an element (non-const operator[] or iterator,
// push_back, erase...) first gives this vector private copies of the nodes on the path to
// it, and only of those. So in a clip of 4,000 tracks an edit of one track copies a leaf of
// 32 track handles and two short inner nodes (about 1.1 KB), not 4,000 handles (64 KB), and
// the cost grows with log32 of the size: docs/MODEL.md "Structural sharing",
// docs/PERFORMANCE.md "History entry cost".
//
// It behaves as std::vector<T> for what Kinema uses (size, [], at, front, back, iteration,
// push_back, emplace_back, pop_back, insert, erase, clear, reserve, ==). References stay
// valid across push_back (nodes never move their elements); like a vector's, they are
// invalidated by insert/erase at or before them, and a non-const access to storage that
// another copy shares moves this vector's elements there to a fresh copy.
//
// A node is written in place only when this vector is its sole owner (use_count 1), as
// Qt's implicit sharing detaches: two vectors that share a node never see each other's
// writes. Like std::vector, one CowVector is not safe to write from two threads at once;
// distinct copies are. Element access walks the tree: 2 levels up to 1,024 elements, 3 up
// to 32,768.
#include <compare>
#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

namespace kinema {

template <class T>
class CowVector {

    template <bool Const>
    class Iter {
        using Owner = std::conditional_t<Const, const CowVector, CowVector>;

    public:
        using iterator_concept = std::random_access_iterator_tag;
        using iterator_category = std::random_access_iterator_tag;
        using value_type = T;
        using difference_type = std::ptrdiff_t;
        using reference = std::conditional_t<Const, const T&, T&>;
        using pointer = std::conditional_t<Const, const T*, T*>;

        Iter() = default;
        Iter(Owner* owner, std::size_t index) : owner_(owner), index_(index) {}
        operator Iter<true>() const  // NOLINT: iterator -> const_iterator, as std::vector's
            requires(!Const)
        {
            return Iter<true>(owner_, index_);
        }

        reference operator*() const { return (*owner_)[index_]; }
        pointer operator->() const { return &(*owner_)[index_]; }
        reference operator[](difference_type n) const { return (*owner_)[shifted(n)]; }

        Iter& operator++() { ++index_; return *this; }
        Iter operator++(int) { Iter old = *this; ++index_; return old; }
        Iter& operator--() { --index_; return *this; }
        Iter operator--(int) { Iter old = *this; --index_; return old; }
        Iter& operator+=(difference_type n) { index_ = shifted(n); return *this; }
        Iter& operator-=(difference_type n) { index_ = shifted(-n); return *this; }
        friend Iter operator+(Iter it, difference_type n) { return it += n; }
        friend Iter operator+(difference_type n, Iter it) { return it += n; }
        friend Iter operator-(Iter it, difference_type n) { return it -= n; }
        friend difference_type operator-(const Iter& a, const Iter& b)
        {
            return static_cast<difference_type>(a.index_) - static_cast<difference_type>(b.index_);
        }
        friend bool operator==(const Iter& a, const Iter& b) { return a.index_ == b.index_; }
        friend std::strong_ordering operator<=>(const Iter& a, const Iter& b) { return a.index_ <=> b.index_; }

        std::size_t index() const { return index_; }

    private:
        std::size_t shifted(difference_type n) const
        {
            return static_cast<std::size_t>(static_cast<difference_type>(index_) + n);
        }
        Owner* owner_ = nullptr;
        std::size_t index_ = 0;
    };

public:
    using value_type = T;
    using size_type = std::size_t;
    using difference_type = std::ptrdiff_t;
    using reference = T&;
    using const_reference = const T&;
    using iterator = Iter<false>;
    using const_iterator = Iter<true>;

    CowVector() = default;
    CowVector(std::initializer_list<T> items) { append(items.begin(), items.end()); }
    template <std::input_iterator It>
    CowVector(It first, It last) { append(first, last); }
    CowVector& operator=(std::initializer_list<T> items)
    {
        clear();
        append(items.begin(), items.end());
        return *this;
    }

    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }

    const T& operator[](std::size_t i) const
    {
        const Node* node = root_.get();
        for (std::size_t level = levels_; level > 0; --level) node = node->children[slot(i, level)].get();
        return node->items[i & kMask];
    }
    T& operator[](std::size_t i)
    {
        Node* node = &writable(root_);
        for (std::size_t level = levels_; level > 0; --level) node = &writable(node->children[slot(i, level)]);
        return node->items[i & kMask];
    }
    const T& at(std::size_t i) const { return (*this)[checked(i)]; }
    T& at(std::size_t i) { return (*this)[checked(i)]; }
    const T& front() const { return (*this)[0]; }
    T& front() { return (*this)[0]; }
    const T& back() const { return (*this)[size_ - 1]; }
    T& back() { return (*this)[size_ - 1]; }

    const_iterator begin() const { return {this, 0}; }
    const_iterator end() const { return {this, size_}; }
    const_iterator cbegin() const { return begin(); }
    const_iterator cend() const { return end(); }
    iterator begin() { return {this, 0}; }
    iterator end() { return {this, size_}; }

    // Nothing to reserve: nodes are allocated as the vector grows (kept for std::vector's API).
    void reserve(std::size_t) {}

    void push_back(const T& item) { emplace_back(item); }
    void push_back(T&& item) { emplace_back(std::move(item)); }
    template <class... Args>
    T& emplace_back(Args&&... args)
    {
        if (!root_) root_ = std::make_shared<Node>();
        if (size_ == capacity(levels_)) {  // full: the old tree becomes the first child of a new root
            auto grown = std::make_shared<Node>();
            grown->children.push_back(std::move(root_));
            root_ = std::move(grown);
            ++levels_;
        }
        Node* node = &writable(root_);
        for (std::size_t level = levels_; level > 0; --level) {
            const std::size_t s = slot(size_, level);
            if (s == node->children.size()) node->children.push_back(std::make_shared<Node>());
            node = &writable(node->children[s]);
        }
        T& added = node->items.emplace_back(std::forward<Args>(args)...);
        ++size_;
        return added;
    }
    void pop_back()
    {
        popFrom(root_, levels_, size_ - 1);
        --size_;
        if (size_ == 0) {
            clear();
            return;
        }
        while (levels_ > 0 && size_ <= capacity(levels_ - 1)) {  // keep the tree as shallow as its size
            std::shared_ptr<Node> only = root_->children.front();
            root_ = std::move(only);
            --levels_;
        }
    }
    void clear()
    {
        root_.reset();
        levels_ = 0;
        size_ = 0;
    }

    // Both rebuild the elements from `pos` on (copies of T), as a vector's shift does.
    iterator insert(const_iterator pos, T item)
    {
        const std::size_t at = pos.index();
        std::vector<T> tail = cutFrom(at);
        emplace_back(std::move(item));
        append(tail.begin(), tail.end());
        return {this, at};
    }
    iterator erase(const_iterator pos) { return erase(pos, pos + 1); }
    iterator erase(const_iterator first, const_iterator last)
    {
        const std::size_t from = first.index();
        std::vector<T> tail = cutFrom(last.index());
        while (size_ > from) pop_back();
        append(tail.begin(), tail.end());
        return {this, from};
    }

    // Element-wise, as std::vector's ==. Equal sizes give the same tree shape, so storage
    // that both share compares equal at once.
    friend bool operator==(const CowVector& a, const CowVector& b)
    {
        return a.size_ == b.size_ && (a.size_ == 0 || equal(*a.root_, *b.root_, a.levels_));
    }

    // Whether element i of both vectors is in the same storage (tests and benchmarks).
    bool sharesStorageAt(const CowVector& other, std::size_t i) const
    {
        if (size_ != other.size_ || i >= size_) return false;
        const Node* a = root_.get();
        const Node* b = other.root_.get();
        for (std::size_t level = levels_; level > 0 && a != b; --level) {
            a = a->children[slot(i, level)].get();
            b = b->children[slot(i, level)].get();
        }
        return a == b;
    }

private:
    static constexpr std::size_t kBits = 5;
    static constexpr std::size_t kWidth = std::size_t{1} << kBits;  // 32
    static constexpr std::size_t kMask = kWidth - 1;

    struct Node {
        std::vector<std::shared_ptr<Node>> children;  // inner nodes
        std::vector<T> items;                         // leaves
    };

    static std::size_t slot(std::size_t i, std::size_t level) { return (i >> (kBits * level)) & kMask; }
    // Elements a tree of `levels` inner levels holds.
    static std::size_t capacity(std::size_t levels) { return std::size_t{1} << (kBits * (levels + 1)); }

    static Node& writable(std::shared_ptr<Node>& node)
    {
        if (node.use_count() != 1) node = std::make_shared<Node>(*node);
        return *node;
    }
    static bool equal(const Node& a, const Node& b, std::size_t level)
    {
        if (&a == &b) return true;
        if (level == 0) return a.items == b.items;
        if (a.children.size() != b.children.size()) return false;
        for (std::size_t c = 0; c < a.children.size(); ++c)
            if (!equal(*a.children[c], *b.children[c], level - 1)) return false;
        return true;
    }
    // Removes element `last` (the last one) below `node`; drops nodes it leaves empty.
    static void popFrom(std::shared_ptr<Node>& node, std::size_t level, std::size_t last)
    {
        Node& n = writable(node);
        if (level == 0) {
            n.items.pop_back();
            return;
        }
        std::shared_ptr<Node>& child = n.children[slot(last, level)];
        popFrom(child, level - 1, last);
        if (child->children.empty() && child->items.empty()) n.children.pop_back();
    }
    std::size_t checked(std::size_t i) const
    {
        if (i >= size_) throw std::out_of_range("CowVector::at");
        return i;
    }
    template <class It>
    void append(It first, It last)
    {
        for (; first != last; ++first) emplace_back(*first);
    }
    // Removes the elements from `from` on and gives them back.
    std::vector<T> cutFrom(std::size_t from)
    {
        std::vector<T> tail;
        tail.reserve(size_ - from);
        for (std::size_t i = from; i < size_; ++i) tail.push_back(std::as_const(*this)[i]);
        while (size_ > from) pop_back();
        return tail;
    }

    std::shared_ptr<Node> root_;  // null when empty
    std::size_t levels_ = 0;      // inner levels above the leaves
    std::size_t size_ = 0;
};

}  // namespace kinema
