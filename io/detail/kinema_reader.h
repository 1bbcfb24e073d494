#pragma once
// The .kinema reader's parts (io/kinema_read.cpp, io/kinema_graph_file.cpp): a Reader that
// words every error with the file and the JSON path of the bad value, and the pieces the
// graph part shares with the rest.
#include <nlohmann/json.hpp>

#include <string>

#include "io/detail/kinema_sax.h"
#include "io/kinema_file.h"
#include "model/blend_graph.h"
#include "model/curve.h"
#include "model/document.h"

namespace kinema::detail {

using nlohmann::json;

// Reading, with the JSON path of every value in its error.
class Reader {
public:
    explicit Reader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& path, const std::string& why) const
    {
        throw LoadError(source_ + ": " + (path.empty() ? std::string() : path + ": ") + why);
    }

    static const char* typeName(const json& j)
    {
        switch (j.type()) {
        case json::value_t::null: return "null";
        case json::value_t::boolean: return "a boolean";
        case json::value_t::string: return "a string";
        case json::value_t::array: return "an array";
        case json::value_t::object: return "an object";
        case json::value_t::discarded: return "nothing";
        case json::value_t::binary: return "an array";  // a packed number column (io/detail/kinema_sax.h)
        default: return "a number";
        }
    }

    const json& field(const json& obj, const char* key, const std::string& path) const
    {
        auto it = obj.find(key);
        if (it == obj.end()) fail(join(path, key), "missing");
        return *it;
    }

    const json* optional(const json& obj, const char* key) const
    {
        auto it = obj.find(key);
        return it == obj.end() ? nullptr : &*it;
    }

    const json& object(const json& j, const std::string& path) const
    {
        if (!j.is_object()) fail(path, std::string("expected an object, got ") + typeName(j));
        return j;
    }

    const json& array(const json& j, const std::string& path) const
    {
        if (!j.is_array()) fail(path, std::string("expected an array, got ") + typeName(j));
        return j;
    }

    double number(const json& j, const std::string& path) const
    {
        if (!j.is_number()) fail(path, std::string("expected a number, got ") + typeName(j));
        const double v = j.get<double>();
        if (!std::isfinite(v)) fail(path, "not a finite number");
        return v;
    }

    bool boolean(const json& j, const std::string& path) const
    {
        if (!j.is_boolean()) fail(path, std::string("expected a boolean, got ") + typeName(j));
        return j.get<bool>();
    }

    std::string string(const json& j, const std::string& path) const
    {
        if (!j.is_string()) fail(path, std::string("expected a string, got ") + typeName(j));
        return j.get<std::string>();
    }

    NodeId id(const json& j, const std::string& path) const
    {
        if (!j.is_number_unsigned() || j.get<std::uint64_t>() > 0xffffffffu)
            fail(path, std::string("expected a node id (a whole number >= 1), got ") + typeName(j));
        return static_cast<NodeId>(j.get<std::uint64_t>());
    }

    glm::dvec3 vec3(const json& j, const std::string& path) const
    {
        if (!j.is_array() || j.size() != 3) fail(path, "expected an array of 3 numbers");
        return {number(j[0], path + "[0]"), number(j[1], path + "[1]"), number(j[2], path + "[2]")};
    }

    Quat quat(const json& j, const std::string& path) const
    {
        if (j.is_binary()) {  // format 3's quaternions under "clips" come packed
            if (detail::packedCount(j) != 4) fail(path, "expected an array of 4 numbers (x, y, z, w)");
            return {detail::packedAt(j, 0), detail::packedAt(j, 1), detail::packedAt(j, 2), detail::packedAt(j, 3)};
        }
        if (!j.is_array() || j.size() != 4) fail(path, "expected an array of 4 numbers (x, y, z, w)");
        return {number(j[0], path + "[0]"), number(j[1], path + "[1]"), number(j[2], path + "[2]"),
                number(j[3], path + "[3]")};
    }

    template <class E, std::size_t N>
    E choice(const json& j, const std::string& path, const std::pair<E, const char*> (&options)[N]) const
    {
        const std::string text = string(j, path);
        std::string known;
        for (const auto& [value, label] : options) {
            if (text == label) return value;
            known += (known.empty() ? "" : ", ") + std::string(label);
        }
        fail(path, "\"" + text + "\" is not one of " + known);
    }

    static std::string join(const std::string& path, const char* key) { return path.empty() ? key : path + "." + key; }
    static std::string at(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

private:
    std::string source_;
};

inline void checkTime(const Reader& r, double time, const double* previous, const std::string& path)
{
    if (previous && !(time > *previous)) r.fail(path, "not greater than the previous key");
}

// A curve: format 4's columns (times shared with the track's other curves when `sharedTime`
// is given) or the older list of keys (io/kinema_read.cpp).
Curve readCurve(const Reader& r, const json& j, const std::string& path, const json* sharedTime = nullptr,
                const std::string& sharedPath = {}, bool float32 = false);

// Graphs (io/kinema_graph_file.cpp). readGraph checks types, ranges, ids and edges;
// `doc` holds the clips read so far.
BlendGraph readGraph(const Reader& r, const json& j, const std::string& path, const Document& doc);
json writeGraph(const BlendGraph& g);

}  // namespace kinema::detail
