#pragma once
// The value rules of gltf_check.cpp's table: what each kind of glTF object must hold beyond
// its required properties and references (not a public API).
#include "io/detail/gltf_checker.h"

namespace kinema::gltf::detail {

void rootRules(Checker&, const json& root, const std::string& where);  // declared extensions
void assetRules(Checker&, const json& asset, const std::string& where);
void accessorRules(Checker&, const json& accessor, const std::string& where);
void animationSamplerRules(Checker&, const json& sampler, const std::string& where);
void bufferRules(Checker&, const json& buffer, const std::string& where);
void bufferViewRules(Checker&, const json& view, const std::string& where);
void cameraRules(Checker&, const json& camera, const std::string& where);
void perspectiveRules(Checker&, const json& perspective, const std::string& where);
void orthographicRules(Checker&, const json& orthographic, const std::string& where);
void imageRules(Checker&, const json& image, const std::string& where);
void meshRules(Checker&, const json& mesh, const std::string& where);
void primitiveRules(Checker&, const json& primitive, const std::string& where);
void nodeRules(Checker&, const json& node, const std::string& where);
void sceneRules(Checker&, const json& scene, const std::string& where);

}  // namespace kinema::gltf::detail
