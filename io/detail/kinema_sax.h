#pragma once
// The .kinema reader's parse (io/kinema_file.cpp): a SAX read (io/detail/json_sax.h, which
// reads numbers straight from the text) into a nlohmann::json tree that never holds a
// document's keys as JSON values.
//
// - Under "clips", an array that is the value of "time", "value", "in" or "out" and holds
//   only numbers (format 4's key columns, and format 3's quaternions) is kept as a json
//   *binary* value of packed doubles (8 bytes a number, instead of a 16-byte json value
//   plus a heap block). An array that turns out to hold anything else becomes an ordinary
//   JSON array again, so the reader reports its bad element by path as before.
// - Hooks can take the scene and each clips[c].tracks[t] object as soon as it is complete:
//   the reader turns it into model values and the tree keeps null in its place, so a track
//   exists as JSON only while it is being read.
//
// On bad JSON it gives back where and why; the caller words the message.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace kinema::detail {

struct KinemaSaxHooks {
    // `root` is the tree so far (its top-level keys seen until now). True: taken.
    std::function<bool(const nlohmann::json& root, nlohmann::json& scene)> scene;
    std::function<bool(const nlohmann::json& root, std::size_t clip, std::size_t track, nlohmann::json& value)> track;
};

struct KinemaSaxError {
    std::size_t byte = 0;     // where the parser stopped (chars read)
    bool overflow = false;    // a number beyond double's range (1e999)
    bool limit = false;       // past `limits` (depth or values): scanJsonLimits words it
    std::string what;         // what is wrong ("unexpected ','; expected a key in quotes")
};

// Parses `text` (strict: nothing may follow the value). nullopt and `out` set, or the error.
std::optional<KinemaSaxError> parseKinemaTree(std::string_view text, const KinemaSaxHooks& hooks, nlohmann::json& out,
                                              std::size_t maxDepth, std::size_t maxValues);

// The numbers of an array kept as binary by parseKinemaTree.
inline std::size_t packedCount(const nlohmann::json& j) { return j.get_binary().size() / sizeof(double); }
double packedAt(const nlohmann::json& j, std::size_t i);

}  // namespace kinema::detail
