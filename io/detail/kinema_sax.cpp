#include "io/detail/kinema_sax.h"

#include "io/detail/json_sax.h"

#include <cstdint>
#include <cstring>
#include <vector>

namespace kinema::detail {

using nlohmann::json;

namespace {

bool isColumnKey(const std::string& key) { return key == "time" || key == "value" || key == "in" || key == "out"; }

// nlohmann's json_sax_dom_parser, plus packed number columns and the hooks.
class TreeBuilder : public nlohmann::json_sax<json> {
public:
    TreeBuilder(json& root, const KinemaSaxHooks& hooks) : root_(root), hooks_(hooks) {}

    bool null() override { return scalar(json(nullptr)); }
    bool boolean(bool v) override { return scalar(json(v)); }
    bool number_integer(number_integer_t v) override { return number(static_cast<double>(v)) || scalar(json(v)); }
    bool number_unsigned(number_unsigned_t v) override { return number(static_cast<double>(v)) || scalar(json(v)); }
    bool number_float(number_float_t v, const string_t&) override { return number(v) || scalar(json(v)); }
    bool string(string_t& v) override { return scalar(json(std::move(v))); }
    bool binary(binary_t& v) override { return scalar(json::binary(std::move(v))); }

    bool start_object(std::size_t) override
    {
        unpack();
        open(json::object());
        return true;
    }
    bool key(string_t& k) override
    {
        frames_.back().key = std::move(k);
        return true;
    }
    bool end_object() override
    {
        close();
        return true;
    }
    bool start_array(std::size_t) override
    {
        unpack();
        const bool column = frames_.size() >= 2 && frames_[1].inParent == "clips" && frames_.back().value->is_object() &&
                            isColumnKey(frames_.back().key);
        open(json::array());
        if (column) {
            frames_.back().packed = true;
            packed_.clear();
        }
        return true;
    }
    bool end_array() override
    {
        if (frames_.back().packed) {
            std::vector<std::uint8_t> bytes(packed_.size() * sizeof(double));
            if (!bytes.empty()) std::memcpy(bytes.data(), packed_.data(), bytes.size());
            *frames_.back().value = json::binary(std::move(bytes));
        }
        close();
        return true;
    }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

private:
    struct Frame {
        json* value = nullptr;
        std::string key;        // objects: the key of the value being read
        std::string inParent;   // this value's key in its parent object ("" in an array)
        std::size_t index = 0;  // this value's index in its parent array
        bool packed = false;    // a number column, collected in packed_
    };

    // A number inside a packed column: collected; false otherwise.
    bool number(double v)
    {
        if (frames_.empty() || !frames_.back().packed) return false;
        packed_.push_back(v);
        return true;
    }
    // Something other than a number inside a packed column: it becomes an ordinary array.
    void unpack()
    {
        if (frames_.empty() || !frames_.back().packed) return;
        json& array = *frames_.back().value;
        for (double v : packed_) array.push_back(v);
        frames_.back().packed = false;
    }
    json* place(json&& v, Frame& child)
    {
        if (frames_.empty()) {
            root_ = std::move(v);
            return &root_;
        }
        Frame& parent = frames_.back();
        if (parent.value->is_array()) {
            child.index = parent.value->size();
            parent.value->push_back(std::move(v));
            return &parent.value->back();
        }
        child.inParent = parent.key;
        json& slot = (*parent.value)[parent.key];
        slot = std::move(v);
        return &slot;
    }
    bool scalar(json&& v)
    {
        unpack();
        Frame ignored;
        place(std::move(v), ignored);
        return true;
    }
    void open(json&& v)
    {
        Frame frame;
        frame.value = place(std::move(v), frame);
        frames_.push_back(std::move(frame));
    }
    // Pops the finished container and offers it to a hook: root > "scene", or root > "clips" >
    // clip c > "tracks" > track t.
    void close()
    {
        const std::size_t depth = frames_.size();
        json& value = *frames_.back().value;
        if (depth == 2 && frames_[1].inParent == "scene" && hooks_.scene && value.is_object()) {
            if (hooks_.scene(root_, value)) value = json();
        } else if (depth == 5 && frames_[1].inParent == "clips" && frames_[3].inParent == "tracks" && hooks_.track &&
                   value.is_object() && frames_[2].value->is_object() && frames_[1].value->is_array()) {
            if (hooks_.track(root_, frames_[2].index, frames_[4].index, value)) value = json();
        }
        frames_.pop_back();
    }

    json& root_;
    const KinemaSaxHooks& hooks_;
    std::vector<Frame> frames_;
    std::vector<double> packed_;
};

}  // namespace

std::optional<KinemaSaxError> parseKinemaTree(std::string_view text, const KinemaSaxHooks& hooks, json& out,
                                              std::size_t maxDepth, std::size_t maxValues)
{
    TreeBuilder builder(out, hooks);
    auto error = parseJsonSax(text, builder, JsonSaxLimits{maxDepth, maxValues});
    if (!error) return std::nullopt;
    return KinemaSaxError{error->byte, error->overflow, error->limit, std::move(error->what)};
}

double packedAt(const json& j, std::size_t i)
{
    double v;
    std::memcpy(&v, j.get_binary().data() + i * sizeof(double), sizeof v);
    return v;
}

}  // namespace kinema::detail
