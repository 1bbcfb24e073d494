// The checks of gltf_check.h that need the loaded buffers.
#include <tiny_gltf.h>

#include <cmath>

#include "io/detail/gltf_accessor.h"
#include "io/detail/gltf_check.h"

namespace kinema::gltf {

using nlohmann::json;

std::vector<std::string> checkData(const json& gltf, const tinygltf::Model& model, const std::vector<BufferBytes>& buffers,
                                   std::size_t maxUnbackedElements)
{
    std::vector<std::string> out;
    for (std::size_t i = 0; i < model.buffers.size(); ++i)
        if (gltf.contains("buffers") && i < gltf["buffers"].size() && gltf["buffers"][i].is_object() &&
            gltf["buffers"][i].contains("byteLength") && gltf["buffers"][i]["byteLength"].is_number()) {
            const double declared = gltf["buffers"][i]["byteLength"].get<double>();
            if (static_cast<double>(buffers[i].size) < declared)
                out.push_back("buffers[" + std::to_string(i) + "]: byteLength " + gltf["buffers"][i]["byteLength"].dump() + " but its data has " +
                              std::to_string(buffers[i].size) + " bytes");
        }
    for (std::size_t i = 0; i < model.accessors.size(); ++i) {
        const std::string w = "accessors[" + std::to_string(i) + "]";
        AccessorView data;
        try {
            data = viewAccessor(model, buffers, static_cast<int>(i), maxUnbackedElements);
        } catch (const AccessorError& e) {
            const std::string what = e.what();
            const auto colon = what.find(": ");
            out.push_back(w + ": " + (colon == std::string::npos ? what : what.substr(colon + 2)));
            continue;
        }
        // min and max, where given, must be the data's (normalised integers compare raw).
        const tinygltf::Accessor& a = model.accessors[i];
        const std::size_t comps = static_cast<std::size_t>(data.components);
        const double scale = !a.normalized ? 1.0
                             : a.componentType == TINYGLTF_COMPONENT_TYPE_BYTE          ? 127.0
                             : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE  ? 255.0
                             : a.componentType == TINYGLTF_COMPONENT_TYPE_SHORT          ? 32767.0
                                                                                         : 65535.0;
        for (int bound = 0; bound < 2; ++bound) {
            const std::vector<double>& declared = bound == 0 ? a.minValues : a.maxValues;
            if (declared.empty()) continue;
            if (declared.size() != comps) {
                out.push_back(w + ": " + (bound == 0 ? "min" : "max") + " has " + std::to_string(declared.size()) + " values for " + std::to_string(comps) + " components");
                continue;
            }
            for (std::size_t c = 0; c < comps; ++c) {
                double actual = bound == 0 ? INFINITY : -INFINITY;
                for (std::size_t e = 0; e < data.count; ++e) {
                    double v = data.at(e, c);
                    if (a.normalized) v = std::round(v * scale);
                    actual = bound == 0 ? std::min(actual, v) : std::max(actual, v);
                }
                const double given = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ? static_cast<double>(static_cast<float>(declared[c])) : declared[c];
                if (actual != given) {
                    out.push_back(w + ": " + (bound == 0 ? "min" : "max") + "[" + std::to_string(c) + "] is " + std::to_string(declared[c]) +
                                  " but the data's is " + std::to_string(actual));
                    break;
                }
            }
        }
    }
    return out;
}

}  // namespace kinema::gltf
