// The .kinema writer: the text written key by key (docs/FILE_FORMAT.md, format 4).
#include "io/kinema_file.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "io/detail/base64.h"
#include "io/detail/kinema_names.h"
#include "io/detail/kinema_reader.h"
#include "model/validate.h"

namespace kinema {

using detail::name;
using detail::writeGraph;
using nlohmann::json;

namespace {

json writeQuat(const Quat& q) { return json::array({q.x, q.y, q.z, q.w}); }
json writeVec3(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }


// The .kinema text is written directly, key by key: building the whole document as an
// nlohmann::json tree first (one std::map per key) took 6.9 GB for an imported 21 MB
// glTF of 1.6 M keys. Small parts (nodes, graphs) still go through nlohmann.
// Thrown by TextWriter for a number JSON cannot hold; toKinemaJson finds and names it.
struct NotFinite {};

class TextWriter {
public:
    std::string text;

    TextWriter& raw(std::string_view s)
    {
        text += s;
        return *this;
    }
    // A double as nlohmann writes it: shortest round trip, ".0" on integral values. What
    // JSON cannot hold (an infinity, a NaN) is refused: nlohmann would write null, which
    // the reader refuses, so the saved document could not be opened again.
    // Set while a track whose every number is a float32 value is written ("float32": true):
    // numbers then take float's shortest form, about half as many digits.
    bool float32 = false;

    TextWriter& number(double v)
    {
        if (float32) return number32(v);
        if (!std::isfinite(v)) throw NotFinite{};  // toKinemaJson says where
        char buffer[32];
        const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
        const std::string_view digits(buffer, static_cast<std::size_t>(result.ptr - buffer));
        text += digits;
        if (digits.find_first_of(".e") == std::string_view::npos) text += ".0";
        return *this;
    }
    // The reader parses a double and rounds it to float; where that could miss (a double
    // rounding), the double's own form is written, which rounds back exactly.
    TextWriter& number32(double v)
    {
        const auto f = static_cast<float>(v);
        char buffer[32];
        const auto result = std::to_chars(buffer, buffer + sizeof buffer, f);
        double parsed = 0;
        std::from_chars(buffer, result.ptr, parsed);
        if (static_cast<float>(parsed) != f) {
            float32 = false;
            number(v);
            float32 = true;
            return *this;
        }
        const std::string_view digits(buffer, static_cast<std::size_t>(result.ptr - buffer));
        text += digits;
        if (digits.find_first_of(".e") == std::string_view::npos) text += ".0";
        return *this;
    }
    TextWriter& integer(std::uint64_t v)
    {
        text += std::to_string(v);
        return *this;
    }
    TextWriter& string(const std::string& s)
    {
        text += json(s).dump();
        return *this;
    }
    TextWriter& quat(const Quat& q)
    {
        raw("[").number(q.x).raw(", ").number(q.y).raw(", ").number(q.z).raw(", ").number(q.w).raw("]");
        return *this;
    }
};

// Format 4 writes keys as columns: one array per field instead of an object per key
// (docs/FILE_FORMAT.md). Names are written once when every key has the same; slopes only
// when a key's tangent is free or broken (the others are recomputed on load, as before).
template <class Get>
void column(TextWriter& w, const char* field, std::size_t n, Get get)
{
    w.raw(", \"").raw(field).raw("\": [");
    for (std::size_t i = 0; i < n; ++i) {
        if (i) w.raw(i % 16 ? ", " : ",\n      ");
        w.number(get(i));
    }
    w.raw("]");
}

template <class Get>
void nameColumn(TextWriter& w, const char* field, std::size_t n, Get get)
{
    bool same = true;
    for (std::size_t i = 1; i < n && same; ++i) same = std::string_view(get(i)) == get(0);
    w.raw(", \"").raw(field).raw("\": ");
    if (same) {
        w.raw("\"").raw(n ? get(0) : "cubic").raw("\"");
        return;
    }
    w.raw("[");
    for (std::size_t i = 0; i < n; ++i) w.raw(i ? ", \"" : "\"").raw(get(i)).raw("\"");
    w.raw("]");
}

bool sameTimes(const Curve& a, const Curve& b)
{
    return a.keys.size() == b.keys.size() &&
           std::equal(a.keys.begin(), a.keys.end(), b.keys.begin(), [](const Key& x, const Key& y) { return x.time == y.time; });
}

bool writesSlopes(const Curve& curve);

void writeCurveColumns(TextWriter& w, const Curve& curve, bool sharedTime)
{
    const auto& keys = curve.keys;
    const std::size_t n = keys.size();
    w.raw("{\"value\": [");
    for (std::size_t i = 0; i < n; ++i) {
        if (i) w.raw(i % 16 ? ", " : ",\n      ");
        w.number(keys[i].value);
    }
    w.raw("]");
    if (!sharedTime) column(w, "time", n, [&](std::size_t i) { return keys[i].time; });
    if (writesSlopes(curve)) {
        column(w, "in", n, [&](std::size_t i) { return keys[i].inSlope; });
        column(w, "out", n, [&](std::size_t i) { return keys[i].outSlope; });
    }
    nameColumn(w, "interpolation", n, [&](std::size_t i) { return name(keys[i].interpolation); });
    if (n) nameColumn(w, "tangent", n, [&](std::size_t i) { return name(keys[i].tangentMode); });
    w.raw("}");
}

bool fitsFloat(double v) { return std::isfinite(v) && static_cast<double>(static_cast<float>(v)) == v; }

bool fitsFloat(const Quat& q) { return fitsFloat(q.x) && fitsFloat(q.y) && fitsFloat(q.z) && fitsFloat(q.w); }

bool writesSlopes(const Curve& curve)
{
    return std::any_of(curve.keys.begin(), curve.keys.end(), [](const Key& k) {
        return k.tangentMode == TangentMode::Free || k.tangentMode == TangentMode::Broken;
    });
}

// Whether every number the track's columns hold is a float32 value, as imported glTF's are.
// Slopes that are not written (derived modes, recomputed on load) do not count.
bool fitsFloat(const Track& t)
{
    for (const QuatKey& k : t.rotation->keys)
        if (!fitsFloat(k.time) || !fitsFloat(k.value) || !fitsFloat(k.inTangent) || !fitsFloat(k.outTangent)) return false;
    for (const auto& curve : t.curves) {
        const bool slopes = writesSlopes(*curve);
        for (const Key& k : curve->keys)
            if (!fitsFloat(k.time) || !fitsFloat(k.value) || (slopes && (!fitsFloat(k.inSlope) || !fitsFloat(k.outSlope))))
                return false;
    }
    return t.keyCount() > 0;
}

void writeTrackColumns(TextWriter& w, const Track& t);

void writeTrack(TextWriter& w, const Track& t)
{
    w.raw("    {");
    if (t.id != 0) w.raw("\"id\": ").integer(t.id).raw(", ");
    w.raw("\"node\": ").integer(t.node).raw(", \"kind\": ").string(std::string(toString(t.kind)));
    if (!t.name.empty()) w.raw(", \"name\": ").string(t.name);
    w.float32 = fitsFloat(t);
    if (w.float32) w.raw(", \"float32\": true");
    writeTrackColumns(w, t);
    w.float32 = false;
}

void writeTrackColumns(TextWriter& w, const Track& t)
{
    if (t.kind == TrackKind::QuatRotation) {
        const auto& keys = t.rotation->keys;
        const std::size_t n = keys.size();
        w.raw(", \"interpolation\": \"").raw(name(t.rotation->interpolation)).raw("\"");
        const auto part = [](const Quat& q, std::size_t c) { return c == 0 ? q.x : c == 1 ? q.y : c == 2 ? q.z : q.w; };
        column(w, "time", n, [&](std::size_t i) { return keys[i].time; });
        column(w, "value", 4 * n, [&](std::size_t i) { return part(keys[i / 4].value, i % 4); });
        const Quat zero{0, 0, 0, 0};
        const bool tangents = std::any_of(keys.begin(), keys.end(), [&](const QuatKey& k) {
            return !(k.inTangent == zero) || !(k.outTangent == zero);
        });
        if (tangents) {
            column(w, "in", 4 * n, [&](std::size_t i) { return part(keys[i / 4].inTangent, i % 4); });
            column(w, "out", 4 * n, [&](std::size_t i) { return part(keys[i / 4].outTangent, i % 4); });
        }
        w.raw("}");
        return;
    }
    if (t.kind == TrackKind::EulerRotation) w.raw(", \"order\": ").string(std::string(toString(t.order)));
    if (t.kind == TrackKind::Property) w.raw(", \"property\": ").string(t.property);
    // Curves of one track usually share their key times (every import does): written once.
    bool shared = t.curves.size() > 1 && !t.curves[0]->keys.empty();
    for (std::size_t c = 1; c < t.curves.size() && shared; ++c) shared = sameTimes(*t.curves[0], *t.curves[c]);
    if (shared) {
        const auto& keys = t.curves[0]->keys;
        column(w, "time", keys.size(), [&](std::size_t i) { return keys[i].time; });
    }
    w.raw(", \"curves\": [");
    for (std::size_t c = 0; c < t.curves.size(); ++c) {
        w.raw(c ? ",\n     " : "\n     ");
        writeCurveColumns(w, *t.curves[c], shared);
    }
    w.raw("]}");
}

}  // namespace

namespace {

std::string writeKinema(const Document& doc);

[[noreturn]] void refuseNotFinite(const std::string& where, const std::string& what)
{
    throw std::invalid_argument(where + ": " + what + "; a .kinema file cannot hold it, so the document is not written");
}

}  // namespace

std::string toKinemaJson(const Document& doc)
{
    // validate() names every number that is not finite. The scene's numbers go through
    // nlohmann, which would write null, so the scene is asked first; the clips' numbers go
    // through TextWriter, which throws NotFinite.
    const auto notFinite = [](const std::vector<Problem>& problems) {
        for (const Problem& p : problems)
            if (p.what.find("finite") != std::string::npos) refuseNotFinite(p.where, p.what);
    };
    notFinite(validate(*doc.scene));
    try {
        return writeKinema(doc);
    } catch (const NotFinite&) {
        notFinite(validate(doc));
        for (const auto& clip : doc.clips)
            if (!std::isfinite(clip->duration) || !std::isfinite(clip->fps))
                refuseNotFinite("clip \"" + clip->name + "\"", "its duration or fps is not a finite number");
        refuseNotFinite("the document", "a number is not finite");
    }
}

namespace {

std::string writeKinema(const Document& doc)
{
    TextWriter w;
    w.raw("{\"format\": \"kinema\", \"version\": ").integer(static_cast<std::uint64_t>(kKinemaFormatVersion));
    w.raw(",\n \"scene\": {\"nodes\": [");
    for (std::size_t i = 0; i < doc.scene->nodes.size(); ++i) {
        const Node& n = doc.scene->nodes[i];
        json jn = {{"id", n.id}, {"name", n.name}, {"translation", writeVec3(n.translation)},
                   {"rotation", writeQuat(n.rotation)}, {"scale", writeVec3(n.scale)}};
        jn["parent"] = n.parent == kNoNode ? json(nullptr) : json(n.parent);
        if (!n.weights.empty()) jn["weights"] = n.weights;
        w.raw(i ? ",\n  " : "\n  ").raw(jn.dump());
    }
    w.raw("]},\n \"clips\": [");
    for (std::size_t c = 0; c < doc.clips.size(); ++c) {
        const Clip& clip = *doc.clips[c];
        w.raw(c ? ",\n  " : "\n  ").raw("{");
        if (clip.id != 0) w.raw("\"id\": ").integer(clip.id).raw(", ");
        w.raw("\"name\": ").string(clip.name).raw(", \"duration\": ").number(clip.duration);
        w.raw(", \"fps\": ").number(clip.fps).raw(", \"tracks\": [");
        for (std::size_t t = 0; t < clip.tracks.size(); ++t) {
            w.raw(t ? ",\n" : "\n");
            writeTrack(w, *clip.tracks[t]);
        }
        w.raw("]}");
    }
    w.raw("],\n \"graphs\": [");
    for (std::size_t g = 0; g < doc.graphs.size(); ++g) w.raw(g ? ",\n  " : "\n  ").raw(writeGraph(*doc.graphs[g]).dump(1));
    w.raw("]");
    if (!doc.source->empty()) {
        if (!json::accept(doc.source->gltfJson)) throw std::invalid_argument("the document's imported glTF JSON is not valid JSON");
        // gltfJson is the canonical dump of the imported file's JSON, so it goes in as is;
        // base64 needs no escaping.
        w.raw(",\n \"source\": {\"folder\": ").string(doc.source->folder).raw(",\n  \"buffers\": [");
        for (std::size_t b = 0; b < doc.source->buffers.size(); ++b)
            w.raw(b ? ",\n   \"" : "\n   \"").raw(base64Encode(doc.source->buffers[b])).raw("\"");
        w.raw("],\n  \"gltf\": ").raw(doc.source->gltfJson).raw("}");
    }
    w.raw("}\n");
    return std::move(w.text);
}

}  // namespace

}  // namespace kinema
