// Animation data in every accessor layout glTF allows, and the one it forbids but files
// still have: each case is written twice, tightly packed (the reference) and in the layout
// under test, with the same logical keys. three.js plays the packed file; Kinema's sample
// of the other layout must equal it, and so must three.js's, except where three.js r187
// itself misreads the layout (interleaved animation data), which is checked to still be so
// and which Kinema's export repairs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_json.h"
#include "sample_compare.h"

namespace kinema::conformance {
namespace {

using nlohmann::json;

enum class Layout {
    Packed,            // one view per accessor, no byteStride
    StridedOutput,     // the output alone in a view whose byteStride pads each element
    Interleaved,       // input and output interleaved in one view (forbidden, seen in the wild)
    SparseOverView,    // output: a base view with wrong keys, replaced by sparse values
    SparseWithoutView  // output: no base view (zeros), every non-zero key given sparsely
};

const char* nameOf(Layout l)
{
    switch (l) {
    case Layout::Packed: return "packed";
    case Layout::StridedOutput: return "strided_output";
    case Layout::Interleaved: return "interleaved";
    case Layout::SparseOverView: return "sparse_over_view";
    case Layout::SparseWithoutView: return "sparse_without_view";
    }
    return "?";
}

struct Channel {
    std::string path;  // translation, rotation, scale, weights
    std::string interpolation;
    std::vector<float> times;
    std::vector<double> values;  // logical values, glTF's output layout
    int componentType = 5126;    // 5126 float, 5122 short, 5120 byte, 5121 ubyte, 5123 ushort
};

// Elements per value: a weights key is one SCALAR per morph target.
int componentsOf(const std::string& path) { return path == "rotation" ? 4 : path == "weights" ? 1 : 3; }
const char* typeOf(int components) { return components == 1 ? "SCALAR" : components == 2 ? "VEC2" : components == 3 ? "VEC3" : "VEC4"; }
int bytesOf(int componentType) { return componentType == 5126 ? 4 : (componentType == 5122 || componentType == 5123) ? 2 : 1; }
double scaleOf(int componentType)
{
    return componentType == 5122 ? 32767.0 : componentType == 5123 ? 65535.0 : componentType == 5120 ? 127.0 : 255.0;
}

// The bytes of one element as stored: float32, or a normalised integer.
std::string encode(const double* v, int n, int componentType)
{
    std::string out;
    for (int c = 0; c < n; ++c) {
        if (componentType == 5126) {
            const float f = static_cast<float>(v[c]);
            out.append(reinterpret_cast<const char*>(&f), 4);
        } else {
            const long q = std::lround(v[c] * scaleOf(componentType));
            if (bytesOf(componentType) == 2) {
                const auto s = static_cast<std::uint16_t>(static_cast<std::int16_t>(q));
                out.append(reinterpret_cast<const char*>(&s), 2);
            } else {
                const auto b = static_cast<std::uint8_t>(static_cast<std::int8_t>(q));
                out.append(reinterpret_cast<const char*>(&b), 1);
            }
        }
    }
    return out;
}

class Writer {
public:
    explicit Writer(json& j) : j_(j) {}

    std::size_t view(const std::string& bytes, int stride = 0)
    {
        while (bin_.size() % 4) bin_ += '\0';
        json v = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes.size()}};
        if (stride) v["byteStride"] = stride;
        bin_ += bytes;
        j_["bufferViews"].push_back(v);
        return j_["bufferViews"].size() - 1;
    }
    std::size_t accessor(json a)
    {
        j_["accessors"].push_back(std::move(a));
        return j_["accessors"].size() - 1;
    }
    const std::string& bin() const { return bin_; }

private:
    json& j_;
    std::string bin_;
};

struct Built {
    json gltf;
    std::string bin;
};

// One node per channel (node i named n<i>); a weights channel's node gets a one-triangle
// mesh with two morph targets.
Built buildGltf(const std::vector<Channel>& channels, Layout layout)
{
    json j = {{"asset", {{"version", "2.0"}}}, {"scene", 0}, {"accessors", json::array()}, {"bufferViews", json::array()}};
    Writer w(j);
    json nodes = json::array(), roots = json::array(), samplers = json::array(), targets = json::array();
    json meshes = json::array();
    for (std::size_t i = 0; i < channels.size(); ++i) {
        const Channel& ch = channels[i];
        const int n = componentsOf(ch.path);
        const std::size_t count = ch.values.size() / static_cast<std::size_t>(n);
        const int elementBytes = n * bytesOf(ch.componentType);
        json input = {{"componentType", 5126}, {"count", ch.times.size()}, {"type", "SCALAR"},
                      {"min", {*std::min_element(ch.times.begin(), ch.times.end())}},
                      {"max", {*std::max_element(ch.times.begin(), ch.times.end())}}};
        json output = {{"componentType", ch.componentType}, {"count", count}, {"type", typeOf(n)}};
        if (ch.componentType != 5126) output["normalized"] = true;
        std::string packedTimes(reinterpret_cast<const char*>(ch.times.data()), ch.times.size() * 4), packedValues;
        for (std::size_t k = 0; k < count; ++k) packedValues += encode(&ch.values[k * n], n, ch.componentType);

        switch (layout) {
        case Layout::Packed:
            input["bufferView"] = w.view(packedTimes);
            output["bufferView"] = w.view(packedValues);
            break;
        case Layout::StridedOutput: {
            input["bufferView"] = w.view(packedTimes);
            const int stride = (elementBytes + 4 + 3) / 4 * 4;
            std::string bytes;
            for (std::size_t k = 0; k < count; ++k) {
                bytes += encode(&ch.values[k * n], n, ch.componentType);
                bytes.append(static_cast<std::size_t>(stride - elementBytes), '\x7f');  // padding that must not be read
            }
            output["bufferView"] = w.view(bytes, stride);
            break;
        }
        case Layout::Interleaved: {
            // [time, value] per key, each padded to 4 bytes. Elements of one accessor are
            // byteStride apart, so only one output element per key can interleave with its
            // time: the caller keeps CUBICSPLINE (and weights) out of this layout.
            EXPECT_EQ(count, ch.times.size()) << "interleaving needs one output element per key";
            const int padded = (elementBytes + 3) / 4 * 4;
            std::string bytes;
            for (std::size_t k = 0; k < ch.times.size(); ++k) {
                bytes.append(reinterpret_cast<const char*>(&ch.times[k]), 4);
                bytes += encode(&ch.values[k * n], n, ch.componentType);
                bytes.append(static_cast<std::size_t>(padded - elementBytes), '\0');
            }
            const std::size_t v = w.view(bytes, 4 + padded);
            input["bufferView"] = v;
            output["bufferView"] = v;
            output["byteOffset"] = 4;
            break;
        }
        case Layout::SparseOverView:
        case Layout::SparseWithoutView: {
            input["bufferView"] = w.view(packedTimes);
            std::vector<std::uint32_t> indices;
            std::string base, sparseValues;
            for (std::size_t k = 0; k < count; ++k) {
                const bool zero = std::all_of(&ch.values[k * n], &ch.values[k * n] + n, [](double x) { return x == 0; });
                const bool replaced = layout == Layout::SparseOverView ? k % 2 == 1 : !zero;
                std::vector<double> wrong(static_cast<std::size_t>(n), 0.5);  // what the base says where sparse replaces it
                base += encode(replaced ? wrong.data() : &ch.values[k * n], n, ch.componentType);
                if (replaced) {
                    indices.push_back(static_cast<std::uint32_t>(k));
                    sparseValues += encode(&ch.values[k * n], n, ch.componentType);
                }
            }
            EXPECT_FALSE(indices.empty());
            if (layout == Layout::SparseOverView) output["bufferView"] = w.view(base);
            const std::string indexBytes(reinterpret_cast<const char*>(indices.data()), indices.size() * 4);
            output["sparse"] = {{"count", indices.size()},
                                {"indices", {{"bufferView", w.view(indexBytes)}, {"componentType", 5125}}},
                                {"values", {{"bufferView", w.view(sparseValues)}}}};
            break;
        }
        }
        const std::size_t in = w.accessor(input), out = w.accessor(output);
        samplers.push_back({{"input", in}, {"output", out}, {"interpolation", ch.interpolation}});
        targets.push_back({{"sampler", i}, {"target", {{"node", i}, {"path", ch.path}}}});
        json node = {{"name", "n" + std::to_string(i)}};
        if (ch.path == "weights") {
            const double triangle[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, morphA[9] = {0, 0, 1, 0, 0, 1, 0, 0, 1}, morphB[9] = {1, 0, 0, 1, 0, 0, 1, 0, 0};
            auto positions = [&](const double* p, bool bounds) {
                json a = {{"bufferView", w.view(encode(p, 9, 5126))}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}};
                if (bounds) {
                    a["min"] = json::array();
                    a["max"] = json::array();
                    for (int c = 0; c < 3; ++c) {
                        a["min"].push_back(std::min({p[c], p[3 + c], p[6 + c]}));
                        a["max"].push_back(std::max({p[c], p[3 + c], p[6 + c]}));
                    }
                }
                return w.accessor(a);
            };
            const json primitive = {{"attributes", {{"POSITION", positions(triangle, true)}}},
                                    {"targets", {{{"POSITION", positions(morphA, true)}}, {{"POSITION", positions(morphB, true)}}}}};
            meshes.push_back({{"primitives", {primitive}}, {"weights", {0, 0}}});
            node["mesh"] = meshes.size() - 1;
        }
        nodes.push_back(node);
        roots.push_back(i);
    }
    j["nodes"] = nodes;
    j["scenes"] = json::array({{{"nodes", roots}}});
    if (!meshes.empty()) j["meshes"] = meshes;
    j["animations"] = json::array({{{"name", "layout"}, {"samplers", samplers}, {"channels", targets}}});
    j["buffers"] = json::array({{{"byteLength", w.bin().size()}}});
    return {j, w.bin()};
}

// A .glb of the JSON and the binary chunk.
void writeGlb(const std::string& file, json j, const std::string& binIn)
{
    std::string bin = binIn;
    while (bin.size() % 4) bin += '\0';
    j["buffers"][0]["byteLength"] = binIn.size();
    std::string text = j.dump();
    while (text.size() % 4) text += ' ';
    auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const std::uint32_t total = static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size());
    std::ofstream out(file, std::ios::binary);
    out << "glTF" << u32(2) << u32(total) << u32(static_cast<std::uint32_t>(text.size())) << "JSON" << text
        << u32(static_cast<std::uint32_t>(bin.size())) << "BIN" << '\0' << bin;
}

std::string writeCase(const std::string& name, const std::vector<Channel>& channels, Layout layout)
{
    const Built built = buildGltf(channels, layout);
    const std::string file = ::testing::TempDir() + "/layout-" + std::to_string(::getpid()) + "-" + name + "-" + nameOf(layout) + ".glb";
    writeGlb(file, built.gltf, built.bin);
    return file;
}

// Unit quaternion about a normalised axis.
std::vector<double> quat(double x, double y, double z, double angle)
{
    const double n = std::sqrt(x * x + y * y + z * z), s = std::sin(angle / 2) / n;
    return {x * s, y * s, z * s, std::cos(angle / 2)};
}

std::vector<double> concat(std::initializer_list<std::vector<double>> parts)
{
    std::vector<double> out;
    for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
    return out;
}

// Float and normalised-integer outputs, LINEAR, STEP and CUBICSPLINE, every path.
std::vector<Channel> allChannels(bool onlyOneElementPerKey)
{
    std::vector<Channel> out;
    out.push_back({"translation", "LINEAR", {0.0f, 0.3f, 0.7f, 1.2f}, {0, 0, 0, 1, -2, 0.5, 2, 1, -1, -0.5, 3, 2}});
    out.push_back({"rotation", "LINEAR", {0.0f, 0.5f, 1.0f},
                   concat({quat(0, 0, 1, 0.3), quat(1, 1, 0, 1.2), quat(0, 1, 0.2, -0.8)}), 5122});
    out.push_back({"scale", "STEP", {0.1f, 0.4f, 0.9f}, {1, 1, 1, 2, 0.5, 1, 0.25, 3, 2}});
    out.push_back({"rotation", "STEP", {0.0f, 0.8f}, concat({quat(1, 0, 0, 0.5), quat(0, 0, 1, 2.0)}), 5120});
    if (!onlyOneElementPerKey) {
        out.push_back({"weights", "LINEAR", {0.0f, 0.6f, 1.1f}, {0, 1, 200.0 / 255, 0, 64.0 / 255, 128.0 / 255}, 5121});
        // Tangents (in, value, out per key), per second.
        out.push_back({"rotation", "CUBICSPLINE", {0.0f, 0.5f, 1.0f},
                       concat({{0, 0, 0, 0}, quat(0, 0, 1, 0.2), {0, 0, 0.4, -0.05}, {0.1, 0, 0.3, -0.1}, quat(0, 1, 1, 0.9),
                               {0.1, 0, 0.3, -0.1}, {0, 0.2, 0, 0}, quat(1, 0, 1, 1.5), {0, 0, 0, 0}})});
        out.push_back({"translation", "CUBICSPLINE", {0.0f, 0.4f, 1.0f},
                       {0, 0, 0, 0, 0, 0, 1, 2, 3, 1, 1, 0, 2, 0, -1, 1, 1, 0, 0, 0, 0, -1, 0.5, 2, 0, 0, 0}});
    }
    return out;
}

std::string times()
{
    std::string t;
    for (int i = 0; i <= 130; ++i) t += (i ? "," : "") + std::to_string(i * 0.01);
    return t;
}

class AccessorLayout : public ::testing::TestWithParam<Layout> {};

TEST_P(AccessorLayout, KinemaPlaysItAsThreeJsPlaysTheSameKeysPacked)
{
    const Layout layout = GetParam();
    const bool interleaved = layout == Layout::Interleaved;
    const auto channels = allChannels(interleaved);
    const std::string packed = writeCase("all", channels, Layout::Packed), file = writeCase("all", channels, layout);
    const auto reference = runJson(nodeScript("sample_gltf.mjs", shellQuote(packed) + " --times " + times()));

    // The reference moves: a test of still nodes would prove nothing.
    const auto& first = reference["clips"][0]["nodes"][0]["translation"];
    ASSERT_NE(first.front(), first.back());

    const auto kinema = runJson(kinemaCli("sample " + shellQuote(file) + " --times " + times() + " --json"));
    const SampleDiff d = compareSamples(kinema, reference, {});
    EXPECT_GE(d.compared, channels.size() * 131u);
    EXPECT_TRUE(d.failures.empty()) << "Kinema's sample of the " << nameOf(layout) << " file vs three.js's of the packed one:\n"
                                    << d.failures.front();

    if (layout == Layout::StridedOutput || interleaved) {
        // three.js r187 hands a strided accessor's whole interleaved array to the
        // KeyframeTrack (GLTFParser._getArrayFromAccessor reads accessor.array), so its
        // tracks get values that do not fit their times, and playing them can loop forever.
        // Checked on the tracks it makes, not by playing them. Should a later three.js read
        // such data right, this fails and the import warning must be reworded.
        const auto shapes = runJson(nodeScript("track_shapes.mjs", shellQuote(file)));
        // One track per channel, in order; a right track holds every output value.
        std::size_t misfit = 0;
        ASSERT_EQ(shapes["tracks"].size(), channels.size()) << shapes.dump();
        for (std::size_t i = 0; i < channels.size(); ++i)
            misfit += shapes["tracks"][i]["values"].get<std::size_t>() != channels[i].values.size();
        EXPECT_GT(misfit, 0u) << "three.js now reads strided animation data right: " << shapes.dump();
        const auto imported = runJson(kinemaCli("import " + shellQuote(file) + " -o " + shellQuote(file + ".kinema") + " --json"));
        const std::string warnings = imported["warnings"].dump();
        EXPECT_NE(warnings.find(std::string("animations[0].samplers[0].") + (interleaved ? "input: accessor 0" : "output: accessor 1") +
                                " is in bufferViews["),
                  std::string::npos)
            << warnings;
        EXPECT_NE(warnings.find("three.js r187 takes the whole interleaved array"), std::string::npos) << warnings;
    } else {
        const auto three = runJson(nodeScript("sample_gltf.mjs", shellQuote(file) + " --times " + times()));
        const SampleDiff t = compareSamples(three, reference, {});
        EXPECT_TRUE(t.failures.empty()) << "three.js's sample of the " << nameOf(layout) << " file vs the packed one:\n" << t.failures.front();
    }

    // Export writes it packed, and three.js then plays what Kinema showed.
    for (const char* mode : {"cubic", "linear"}) {
        SCOPED_TRACE(mode);
        const std::string out = file + "-" + mode + ".glb";
        const auto report = runJson(kinemaCli("export " + shellQuote(file) + " -o " + shellQuote(out) + " --mode " + mode + " --json"));
        const auto played = runJson(nodeScript("sample_gltf.mjs", shellQuote(out) + " --times " + times()));
        SampleTolerance tol;
        tol.units += 1.01 * report["maxDeviation"].get<double>();
        tol.degrees += 1.01 * report["maxDeviationDegrees"].get<double>();
        const SampleDiff e = compareSamples(played, reference, tol);
        EXPECT_TRUE(e.failures.empty()) << e.failures.front();
        const auto validation = runJson(nodeScript("validate.mjs", shellQuote(out)));
        EXPECT_EQ(validation["numErrors"], 0) << validation.dump(1);
    }
}

INSTANTIATE_TEST_SUITE_P(Layouts, AccessorLayout,
                         ::testing::Values(Layout::StridedOutput, Layout::Interleaved, Layout::SparseOverView, Layout::SparseWithoutView),
                         [](const auto& param) { return std::string(nameOf(param.param)); });

}  // namespace
}  // namespace kinema::conformance
