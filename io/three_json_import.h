#pragma once
// three.js JSON import: an AnimationClip JSON object (AnimationClip.toJSON), an array of
// them, or an ObjectLoader file (Object3D.toJSON: its object hierarchy becomes the scene,
// its animations the clips). Track names parse and bind as three.js's PropertyBinding
// parses and binds them; Discrete, Linear and Smooth (CubicInterpolant) tracks become keys
// that Kinema evaluates as three.js's AnimationMixer plays the file (docs/IMPORT.md).
//
// Bad input is refused with ImportError naming the file and the JSON path
// ("walk.json: [0].tracks[3] (\"arm.position\"): 10 values for 4 times: ..."); tracks that
// bind to nothing are listed by name in `unbound` and in a warning each.
#include <optional>
#include <string>
#include <vector>

#include "model/document.h"

namespace kinema {

// CubicInterpolant's ending modes (three.js ZeroCurvatureEnding 2400, ZeroSlopeEnding
// 2401, WrapAroundEnding 2402). AnimationAction chooses them from the loop mode: LoopOnce
// and LoopPingPong use ZeroSlope at both ends (the default here); LoopRepeat plays its
// first round with ZeroSlope at the start and WrapAround at the end, middle rounds with
// WrapAround at both.
enum class SmoothEnding : unsigned char { ZeroCurvature, ZeroSlope, WrapAround };

struct ThreeJsonImportOptions {
    // A .glb, .gltf or .kinema whose scene the clips bind to (node names as GLTFLoader
    // gives them, sanitised); the output is that document with the clips added. Without
    // it, a clip file gets a scene of one root node per node name its tracks use.
    std::optional<std::string> scene;
    SmoothEnding smoothStart = SmoothEnding::ZeroSlope;
    SmoothEnding smoothEnd = SmoothEnding::ZeroSlope;
    bool allowOutsideUris = false;  // for the --scene glTF
};

struct ThreeJsonImport {
    Document doc;
    std::vector<std::string> warnings;  // each names the file and the clip / track
    std::vector<std::string> unbound;   // names of the tracks that bound to nothing
};

ThreeJsonImport importThreeJson(const std::string& path, const ThreeJsonImportOptions& options = {});

// The same from text already read (`name` is the file name errors start with).
ThreeJsonImport importThreeJsonText(const std::string& text, const std::string& name, const ThreeJsonImportOptions& options = {});

bool isThreeJsonPath(const std::string& path);  // .json, any case

std::optional<SmoothEnding> smoothEndingFromString(const std::string& text);  // zero-slope, zero-curvature, wrap-around

}  // namespace kinema
