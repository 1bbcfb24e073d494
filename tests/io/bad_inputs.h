#pragma once
// Generators of inputs made to be bad (issue 14): each is a small file that claims much
// (20,000 levels of nesting, 750 million elements, a chunk past the end) so that a reader
// that believes it crashes, hangs or allocates gigabytes. Shared by tests/io and tests/cli.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include "io/detail/base64.h"

namespace kinema::badinput {

// Two keys at 0 s and 1 s moving node 0 from (0,0,0) to (1,2,3), LINEAR: the bytes.
inline std::string twoKeyBytes()
{
    const float data[8] = {0, 1, 0, 0, 0, 1, 2, 3};
    return std::string(reinterpret_cast<const char*>(data), sizeof data);
}

// A valid one-node, one-animation glTF; `nodeExtras` is spliced into node 0 as its
// "extras" value, `inputCount` is the time accessor's count (2 is right), and `bufferUri`
// replaces the data: URI when not empty.
inline std::string animatedGltf(const std::string& nodeExtras = "{}", std::uint64_t inputCount = 2, const std::string& bufferUri = "")
{
    const std::string uri = bufferUri.empty() ? "data:application/octet-stream;base64," + base64Encode(twoKeyBytes()) : bufferUri;
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"name":"mover","extras":)" + nodeExtras +
           R"(}],"buffers":[{"byteLength":32,"uri":")" + uri +
           R"("}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":8},{"buffer":0,"byteOffset":8,"byteLength":24}],)"
           R"("accessors":[{"bufferView":0,"componentType":5126,"count":)" +
           std::to_string(inputCount) +
           R"(,"type":"SCALAR","min":[0],"max":[1]},{"bufferView":1,"componentType":5126,"count":2,"type":"VEC3"}],)"
           R"("animations":[{"name":"move","samplers":[{"input":0,"output":1}],"channels":[{"sampler":0,"target":{"node":0,"path":"translation"}}]}]})";
}

// `depth` nested arrays: [[[...]]].
inline std::string nestedArrays(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

// `depth` nested objects: {"a":{"a":...{}}}.
inline std::string nestedObjects(std::size_t depth)
{
    std::string s;
    s.reserve(depth * 6 + 2);
    for (std::size_t i = 0; i < depth; ++i) s += "{\"a\":";
    s += "{}";
    s += std::string(depth, '}');
    return s;
}

inline void put32(std::string& out, std::uint32_t v)
{
    char b[4];
    std::memcpy(b, &v, 4);
    out.append(b, 4);
}

// A GLB of `json` (padded with spaces) and a BIN chunk of `bin`; `binLengthClaim`, when
// not 0, replaces the BIN chunk's declared length (to run past the end of the file).
inline std::string glb(std::string json, const std::string& bin, std::uint32_t binLengthClaim = 0)
{
    while (json.size() % 4) json += ' ';
    std::string b = bin;
    while (b.size() % 4) b += '\0';
    std::string out;
    put32(out, 0x46546C67);
    put32(out, 2);
    put32(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + b.size()));
    put32(out, static_cast<std::uint32_t>(json.size()));
    put32(out, 0x4E4F534A);
    out += json;
    put32(out, binLengthClaim ? binLengthClaim : static_cast<std::uint32_t>(b.size()));
    put32(out, 0x004E4942);
    out += b;
    return out;
}

// animatedGltf's content as a GLB whose buffer is the BIN chunk.
inline std::string animatedGlb(std::uint64_t inputCount = 2, std::uint32_t binLengthClaim = 0)
{
    std::string json = animatedGltf("{}", inputCount);
    const auto at = json.find(",\"uri\":\"");
    json.erase(at, json.find('"', at + 8) + 1 - at);
    return glb(json, twoKeyBytes(), binLengthClaim);
}

inline void write(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

}  // namespace kinema::badinput
