// The structural rules of io/detail/gltf_check.h, each against the glTF 2.0 rule it checks
// (cited by the specification's JSON schema file, specification/2.0/schema/*.schema.json:
// its "required" lists, its glTFid index properties, and the type of each property).
#include "io/detail/gltf_check.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace kinema {
namespace {

using nlohmann::json;

// One of every object glTF has, every reference valid: no problems.
json complete()
{
    return json::parse(R"({
      "asset": {"version": "2.0"},
      "scene": 0,
      "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0, "skin": 0, "children": [1]}, {"camera": 0}],
      "cameras": [{"type": "perspective", "perspective": {"yfov": 1, "znear": 0.1}}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0,
                                  "targets": [{"POSITION": 0}]}]}],
      "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicRoughnessTexture": {"index": 0}},
                     "normalTexture": {"index": 0}, "occlusionTexture": {"index": 0}, "emissiveTexture": {"index": 0}}],
      "textures": [{"sampler": 0, "source": 0}],
      "samplers": [{}],
      "images": [{"uri": "a.png"}],
      "skins": [{"joints": [1], "skeleton": 1, "inverseBindMatrices": 2}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 1, "type": "VEC3"},
                    {"bufferView": 0, "componentType": 5126, "count": 1, "type": "SCALAR",
                     "sparse": {"count": 1, "indices": {"bufferView": 0, "componentType": 5125}, "values": {"bufferView": 0}}},
                    {"bufferView": 0, "componentType": 5126, "count": 1, "type": "MAT4"}],
      "bufferViews": [{"buffer": 0, "byteLength": 64}],
      "buffers": [{"uri": "a.bin", "byteLength": 64}],
      "animations": [{"channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}],
                      "samplers": [{"input": 1, "output": 0}]}]
    })");
}

std::vector<std::string> check(const json& gltf) { return gltf::checkStructure(gltf, false, false); }

TEST(GltfCheck, ACompleteFileHasNoProblems) { EXPECT_EQ(check(complete()), std::vector<std::string>{}); }

// Every glTFid property of the schema, set to an index one past its collection: each is
// one problem that names the property and the missing object.
TEST(GltfCheck, EveryIndexPropertyOfTheSpecIsChecked)
{
    const struct {
        const char* pointer;  // JSON pointer of the index
        const char* message;
    } cases[] = {
        {"/scene", "scene: refers to scenes[1], which does not exist"},                                      // glTF.schema.json
        {"/scenes/0/nodes/0", "scenes[0].nodes[0]: refers to nodes[2], which does not exist"},              // scene.schema.json
        {"/nodes/0/mesh", "nodes[0].mesh: refers to meshes[1], which does not exist"},                      // node.schema.json
        {"/nodes/0/skin", "nodes[0].skin: refers to skins[1], which does not exist"},
        {"/nodes/0/children/0", "nodes[0].children[0]: refers to nodes[2], which does not exist"},
        {"/nodes/1/camera", "nodes[1].camera: refers to cameras[1], which does not exist"},
        {"/meshes/0/primitives/0/attributes/POSITION", "meshes[0].primitives[0].attributes.POSITION: refers to accessors[3], which does not exist"},
        {"/meshes/0/primitives/0/indices", "meshes[0].primitives[0].indices: refers to accessors[3], which does not exist"},  // mesh.primitive.schema.json
        {"/meshes/0/primitives/0/material", "meshes[0].primitives[0].material: refers to materials[1], which does not exist"},
        {"/meshes/0/primitives/0/targets/0/POSITION", "meshes[0].primitives[0].targets[0].POSITION: refers to accessors[3], which does not exist"},
        {"/materials/0/pbrMetallicRoughness/baseColorTexture/index",  // textureInfo.schema.json
         "materials[0].pbrMetallicRoughness.baseColorTexture.index: refers to textures[1], which does not exist"},
        {"/materials/0/pbrMetallicRoughness/metallicRoughnessTexture/index",
         "materials[0].pbrMetallicRoughness.metallicRoughnessTexture.index: refers to textures[1], which does not exist"},
        {"/materials/0/normalTexture/index", "materials[0].normalTexture.index: refers to textures[1], which does not exist"},
        {"/materials/0/occlusionTexture/index", "materials[0].occlusionTexture.index: refers to textures[1], which does not exist"},
        {"/materials/0/emissiveTexture/index", "materials[0].emissiveTexture.index: refers to textures[1], which does not exist"},
        {"/textures/0/sampler", "textures[0].sampler: refers to samplers[1], which does not exist"},  // texture.schema.json
        {"/textures/0/source", "textures[0].source: refers to images[1], which does not exist"},
        {"/skins/0/joints/0", "skins[0].joints[0]: refers to nodes[2], which does not exist"},  // skin.schema.json
        {"/skins/0/skeleton", "skins[0].skeleton: refers to nodes[2], which does not exist"},
        {"/skins/0/inverseBindMatrices", "skins[0].inverseBindMatrices: refers to accessors[3], which does not exist"},
        {"/accessors/0/bufferView", "accessors[0].bufferView: refers to bufferViews[1], which does not exist"},  // accessor.schema.json
        {"/accessors/1/sparse/indices/bufferView", "accessors[1].sparse.indices.bufferView: refers to bufferViews[1], which does not exist"},
        {"/accessors/1/sparse/values/bufferView", "accessors[1].sparse.values.bufferView: refers to bufferViews[1], which does not exist"},
        {"/bufferViews/0/buffer", "bufferViews[0].buffer: refers to buffers[1], which does not exist"},  // bufferView.schema.json
        {"/animations/0/channels/0/target/node", "animations[0].channels[0].target.node: refers to nodes[2], which does not exist"},
        // animation.channel.schema.json: "The index of a sampler in this animation".
        {"/animations/0/channels/0/sampler", "animations[0].channels[0].sampler: refers to animations[0].samplers[1], which does not exist"},
        {"/animations/0/samplers/0/input", "animations[0].samplers[0].input: refers to accessors[3], which does not exist"},
        {"/animations/0/samplers/0/output", "animations[0].samplers[0].output: refers to accessors[3], which does not exist"},
    };
    for (const auto& c : cases) {
        json gltf = complete();
        const json::json_pointer p(c.pointer);
        // One past the end of the collection the property names.
        const std::string text = c.message;
        const auto open = text.rfind('['), close = text.rfind(']');
        gltf[p] = std::stoi(text.substr(open + 1, close - open - 1));
        EXPECT_EQ(check(gltf), std::vector<std::string>{c.message}) << c.pointer;
    }
}

TEST(GltfCheck, EveryRequiredPropertyOfTheSpecIsChecked)
{
    const struct {
        const char* object;  // JSON pointer of the object
        const char* property;
        const char* where;
    } cases[] = {
        {"", "asset", "the file"},
        {"/asset", "version", "asset"},
        {"/accessors/0", "componentType", "accessors[0]"}, {"/accessors/0", "count", "accessors[0]"}, {"/accessors/0", "type", "accessors[0]"},
        {"/accessors/1/sparse", "count", "accessors[1].sparse"},
        {"/accessors/1/sparse", "indices", "accessors[1].sparse"},
        {"/accessors/1/sparse", "values", "accessors[1].sparse"},
        {"/accessors/1/sparse/indices", "bufferView", "accessors[1].sparse.indices"},
        {"/accessors/1/sparse/indices", "componentType", "accessors[1].sparse.indices"},
        {"/accessors/1/sparse/values", "bufferView", "accessors[1].sparse.values"},
        {"/animations/0/channels/0", "sampler", "animations[0].channels[0]"},
        {"/animations/0/channels/0", "target", "animations[0].channels[0]"},
        {"/animations/0/channels/0/target", "path", "animations[0].channels[0].target"},
        {"/animations/0/samplers/0", "input", "animations[0].samplers[0]"},
        {"/animations/0/samplers/0", "output", "animations[0].samplers[0]"},
        {"/buffers/0", "byteLength", "buffers[0]"},
        {"/bufferViews/0", "buffer", "bufferViews[0]"}, {"/bufferViews/0", "byteLength", "bufferViews[0]"},
        {"/cameras/0", "type", "cameras[0]"},
        {"/cameras/0/perspective", "yfov", "cameras[0].perspective"}, {"/cameras/0/perspective", "znear", "cameras[0].perspective"},
        {"/materials/0/normalTexture", "index", "materials[0].normalTexture"},
        {"/meshes/0", "primitives", "meshes[0]"},
        {"/meshes/0/primitives/0", "attributes", "meshes[0].primitives[0]"},
        {"/skins/0", "joints", "skins[0]"},
    };
    for (const auto& c : cases) {
        json gltf = complete();
        gltf[json::json_pointer(c.object)].erase(c.property);
        const std::vector<std::string> problems = check(gltf);
        const std::string expected = std::string(c.where) + ": property '" + c.property + "' must be defined";
        EXPECT_NE(std::find(problems.begin(), problems.end(), expected), problems.end()) << expected;
    }
}

// Checks the table makes that the loops of each collection did not: an element of a
// sub-array and a sub-object must be objects (their schemas' "type": "object").
TEST(GltfCheck, ObjectsInsideObjectsMustBeObjects)
{
    const struct {
        const char* pointer;
        const char* message;
    } cases[] = {
        // animation.schema.json: "channels" and "samplers" are arrays of channel / sampler objects.
        {"/animations/0/channels/0", "animations[0].channels[0]: is a number, not an object"},
        {"/animations/0/samplers/0", "animations[0].samplers[0]: is a number, not an object"},
        // animation.channel.schema.json: "target" is an animation.channel.target object.
        {"/animations/0/channels/0/target", "animations[0].channels[0].target: is a number, not an object"},
        // accessor.sparse.schema.json: "indices" and "values" are objects.
        {"/accessors/1/sparse/indices", "accessors[1].sparse.indices: is a number, not an object"},
        {"/accessors/1/sparse/values", "accessors[1].sparse.values: is a number, not an object"},
    };
    for (const auto& c : cases) {
        json gltf = complete();
        gltf[json::json_pointer(c.pointer)] = 7;
        EXPECT_EQ(check(gltf), std::vector<std::string>{c.message}) << c.pointer;
    }
}

// camera.schema.json: "perspective" and "orthographic" are objects with their own required
// properties (camera.orthographic.schema.json: xmag, ymag, zfar, znear), checked wherever
// they stand, not only the one that "type" names.
TEST(GltfCheck, BothProjectionsAreCheckedWhenPresent)
{
    json gltf = complete();
    gltf["cameras"][0]["orthographic"] = {{"xmag", 0}, {"ymag", 1}, {"zfar", 1}};
    EXPECT_EQ(check(gltf), (std::vector<std::string>{"cameras[0].orthographic: property 'znear' must be defined",
                                                     "cameras[0].orthographic.xmag: value 0 is out of range",
                                                     "cameras[0]: has both perspective and orthographic"}));
}

// These used to throw nlohmann's type_error out of the check, which reached the user as
// "[json.exception.type_error.302] type must be boolean, but is number" with no file or
// object named. accessor.schema.json: "normalized" is a boolean; bufferView.schema.json:
// "byteOffset" an integer; asset.schema.json: versions are "<major>.<minor>".
TEST(GltfCheck, WrongTypesAreProblemsNotExceptions)
{
    json gltf = complete();
    gltf["accessors"][0]["normalized"] = 1;
    gltf["bufferViews"][0]["byteOffset"] = "x";
    gltf["asset"]["minVersion"] = "99999999999999999999.0";
    EXPECT_EQ(check(gltf), (std::vector<std::string>{"asset.minVersion: \"99999999999999999999.0\" is greater than the version or malformed",
                                                     "accessors[0].normalized: is a number, not a boolean",
                                                     "bufferViews[0].byteOffset: is a string, not a number"}));
}

TEST(GltfCheck, AnEmptyOrMistypedCollectionIsNamed)
{
    json gltf = complete();
    gltf["samplers"] = json::array();
    gltf.erase("textures");
    gltf.erase("materials");
    gltf["meshes"][0]["primitives"][0].erase("material");
    gltf["skins"] = 3;
    gltf["nodes"][0].erase("skin");
    EXPECT_EQ(check(gltf), (std::vector<std::string>{"skins: is a number, not an array", "samplers: is an empty array (leave it out instead)"}));
}

}  // namespace
}  // namespace kinema
