#pragma once
// One three.js AnimationClip JSON object (AnimationClip.toJSON's format, r187) read as
// AnimationClip.parse reads it and bound to a scene as an AnimationMixer would bind it
// (docs/IMPORT.md "three.js JSON"):
// - times and values become Float32Array (rounded to float32 here); `fps`, when given,
//   scales the times by 1/fps as parse does; a missing or negative duration is the last
//   key time (resetDuration); the old `keys` form is flattened as parse flattens it;
// - track names parse as PropertyBinding.parseTrackName (three_track_name.h) and bind with
//   findNode (three_bind.h) from the clip's root;
// - Discrete, Linear and Smooth (CubicInterpolant with the given endings, three_cubic.h);
//   quaternion Smooth is Linear, as three.js falls back;
// - what does not bind, or binds to nothing Kinema animates, is listed by track name.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "io/detail/three_bind.h"
#include "io/detail/three_cubic.h"
#include "model/clip.h"

namespace kinema::detail {

struct ThreeClipContext {
    std::string where;  // error prefix: "walk.json: animations[2]"
    CubicEndings endings;
    int root = -1;  // the mixer's root node (-1: a group above the scene's roots)
};

struct ThreeClipRead {
    Clip clip;
    std::vector<std::string> warnings;  // each names the clip and the track
    std::vector<std::string> unbound;   // track names that bound to nothing
};

// Throws ImportError (io/gltf_import.h) naming ctx.where and the JSON path of what is
// wrong ("walk.json: animations[2].tracks[4]: 12 values for 5 times"). In a synthesising
// BindScene, names that find no node become new root nodes (with the morph targets their
// tracks need).
ThreeClipRead readThreeClip(const nlohmann::json& clip, BindScene& bind, const ThreeClipContext& ctx);

}  // namespace kinema::detail
