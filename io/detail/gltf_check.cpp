// The structural rules of glTF 2.0 (gltf_check.h) as one table: each collection with the
// properties its objects must define, the properties that refer to other collections, the
// objects they hold, and the value rules beyond those (gltf_check_rules.cpp). The walk that
// applies it is gltf_checker.cpp. Property names and requirements are the glTF 2.0 JSON
// schema's (specification/2.0/schema/*.schema.json: "required", and "$ref": glTFid).
#include "io/detail/gltf_check.h"

#include "io/detail/gltf_check_rules.h"
#include "io/detail/gltf_checker.h"

namespace kinema::gltf {

using namespace detail;

namespace {

using F = Form;

// accessor.sparse and its parts
const Schema kSparseIndices{{"bufferView", "componentType"}, {{"bufferView", "bufferViews"}}, {}};
const Schema kSparseValues{{"bufferView"}, {{"bufferView", "bufferViews"}}, {}};
const Schema kSparse{{"count", "indices", "values"}, {}, {{"indices", &kSparseIndices}, {"values", &kSparseValues}}};
const Schema kAccessor{{"componentType", "count", "type"}, {{"bufferView", "bufferViews"}}, {{"sparse", &kSparse}}, accessorRules};

// animation: a channel's sampler is an index into its own animation's samplers
const Schema kChannelTarget{{"path"}, {{"node", "nodes"}}, {}};
const Schema kChannel{{"sampler", "target"}, {{"sampler", "samplers", F::SiblingIndex}}, {{"target", &kChannelTarget}}};
const Schema kAnimationSampler{{"input", "output"}, {{"input", "accessors"}, {"output", "accessors"}}, {}, animationSamplerRules};
const Schema kAnimation{{"channels", "samplers"}, {}, {{"channels", &kChannel, true}, {"samplers", &kAnimationSampler, true}}};

const Schema kBuffer{{"byteLength"}, {}, {}, bufferRules};
const Schema kBufferView{{"buffer", "byteLength"}, {{"buffer", "buffers"}}, {}, bufferViewRules};

const Schema kPerspective{{"yfov", "znear"}, {}, {}, perspectiveRules};
const Schema kOrthographic{{"xmag", "ymag", "zfar", "znear"}, {}, {}, orthographicRules};
const Schema kCamera{{"type"}, {}, {{"perspective", &kPerspective}, {"orthographic", &kOrthographic}}, cameraRules};

const Schema kImage{{}, {{"bufferView", "bufferViews"}}, {}, imageRules};

// material: textureInfo, normalTextureInfo and occlusionTextureInfo all need an index
const Schema kTextureInfo{{"index"}, {{"index", "textures"}}, {}};
const Schema kPbr{{}, {}, {{"baseColorTexture", &kTextureInfo}, {"metallicRoughnessTexture", &kTextureInfo}}};
const Schema kMaterial{{},
                       {},
                       {{"normalTexture", &kTextureInfo},
                        {"occlusionTexture", &kTextureInfo},
                        {"emissiveTexture", &kTextureInfo},
                        {"pbrMetallicRoughness", &kPbr}}};

// mesh.primitive: attributes and each morph target map names to accessors
const Schema kMorphTarget{{}, {{"", "accessors", F::IndexValues}}, {}};
const Schema kPrimitive{{"attributes"},
                        {{"attributes", "accessors", F::IndexValues}, {"indices", "accessors"}, {"material", "materials"}},
                        {{"targets", &kMorphTarget, true}},
                        primitiveRules};
const Schema kMesh{{"primitives"}, {}, {{"primitives", &kPrimitive, true}}, meshRules};

const Schema kNode{{},
                   {{"camera", "cameras"}, {"mesh", "meshes"}, {"skin", "skins"}, {"children", "nodes", F::Indices}},
                   {},
                   nodeRules};
const Schema kScene{{}, {{"nodes", "nodes", F::Indices}}, {}, sceneRules};
const Schema kSkin{{"joints"}, {{"joints", "nodes", F::Indices}, {"skeleton", "nodes"}, {"inverseBindMatrices", "accessors"}}, {}};
const Schema kSampler{};
const Schema kTexture{{}, {{"sampler", "samplers"}, {"source", "images"}}, {}};

// The file itself: its asset, default scene and declared extensions.
const Schema kAsset{{"version"}, {}, {}, assetRules};
const Schema kRoot{{"asset"}, {{"scene", "scenes"}}, {{"asset", &kAsset}}, rootRules};

// In the order they are checked (and their problems listed).
const Collection kCollections[] = {
    {"accessors", &kAccessor}, {"animations", &kAnimation}, {"buffers", &kBuffer}, {"bufferViews", &kBufferView},
    {"cameras", &kCamera},     {"images", &kImage},         {"materials", &kMaterial}, {"meshes", &kMesh},
    {"nodes", &kNode},         {"scenes", &kScene},         {"skins", &kSkin},     {"samplers", &kSampler},
    {"textures", &kTexture},
};

}  // namespace

std::vector<std::string> checkStructure(const nlohmann::json& gltf, bool glb, bool glbHasBin)
{
    std::vector<std::string> out;
    Checker checker(gltf, out, glb, glbHasBin);
    if (!gltf.is_object()) {
        checker.problem("", "the JSON is not an object");
        return out;
    }
    checker.check(kRoot, gltf, "", nullptr, "");
    for (const Collection& c : kCollections) checker.check(c);
    return out;
}

}  // namespace kinema::gltf
