// kinema-cli import IN.json | IN.bvh (docs/IMPORT.md).
#include "cli/import.h"

#include <nlohmann/json.hpp>

#include <iostream>

#include "io/bvh_import.h"
#include "io/kinema_file.h"
#include "io/three_json_import.h"

namespace kinema::cli {

const char* const kImportAnimationHelp = R"(
three.js JSON (AnimationClip.toJSON objects, an array of them, or an ObjectLoader file):
  kinema-cli import IN.json -o DOC.kinema [--scene MODEL.glb|.gltf|.kinema]
           [--smooth-start E] [--smooth-end E] [--json]
  Tracks bind to nodes as three.js's PropertyBinding binds them; tracks that bind to
  nothing are listed by name. InterpolateSmooth becomes cubic keys that play exactly as
  three.js's CubicInterpolant with the endings E (zero-slope, zero-curvature,
  wrap-around). The default, zero-slope at both ends, is what LoopOnce and LoopPingPong
  play; a LoopRepeat action plays its first round with --smooth-end wrap-around.
  --scene FILE   bind to this model's nodes (names as GLTFLoader gives them) and write
                 that document with the clips added; without it a clip file gets one
                 root node per node name its tracks use

BVH motion capture:
  kinema-cli import IN.bvh -o DOC.kinema [--scale S] [--fps F] [--rotations euler|quaternion] [--json]
  HIERARCHY -> scene nodes (OFFSET as rest translation, End Sites as leaf nodes), MOTION
  -> one clip with a key per frame: an Euler track per joint in its CHANNELS order
  (degrees to radians), a translation track where there are position channels.
  --scale S      offsets and positions times S (0.01: centimetres to metres)
  --fps F        resample to F keys per second
  --rotations quaternion   LINEAR quaternion tracks, as three.js's BVHLoader makes
                 (between frames they slerp the short way; Euler tracks interpolate the
                 angles, so a wrap from 170 to -170 degrees turns the long way)
)";

namespace {
double positive(const std::string& text, const std::string& option)
{
    const double v = parseNumber(text, option);
    if (!(v > 0)) throw UsageError("--" + option + ": \"" + text + "\" is not a positive number");
    return v;
}
}  // namespace

int runImportAnimation(const Args& args)
{
    const std::string& in = args.positional()[0];
    const std::string out = *args.value("output");
    Document doc;
    std::vector<std::string> warnings, unbound;
    if (isBvhPath(in)) {
        for (const char* option : {"scene", "smooth-start", "smooth-end"})
            if (args.has(option)) throw UsageError(std::string("--") + option + " is for three.js .json input");
        BvhImportOptions options;
        if (auto s = args.value("scale")) options.scale = positive(*s, "scale");
        if (auto f = args.value("fps")) options.fps = positive(*f, "fps");
        if (auto r = args.value("rotations")) {
            if (*r == "euler") options.rotations = BvhRotations::Euler;
            else if (*r == "quaternion") options.rotations = BvhRotations::Quaternion;
            else throw UsageError("--rotations: \"" + *r + "\" is not euler or quaternion");
        }
        BvhImport imported = importBvh(in, options);
        doc = std::move(imported.doc);
        warnings = std::move(imported.warnings);
    } else {
        for (const char* option : {"scale", "fps", "rotations"})
            if (args.has(option)) throw UsageError(std::string("--") + option + " is for .bvh input");
        ThreeJsonImportOptions options;
        options.scene = args.value("scene");
        options.allowOutsideUris = args.has("allow-outside-uris");
        for (const char* option : {"smooth-start", "smooth-end"})
            if (auto e = args.value(option)) {
                auto ending = smoothEndingFromString(*e);
                if (!ending) throw UsageError(std::string("--") + option + ": \"" + *e + "\" is not zero-slope, zero-curvature or wrap-around");
                (std::string(option) == "smooth-start" ? options.smoothStart : options.smoothEnd) = *ending;
            }
        ThreeJsonImport imported = importThreeJson(in, options);
        doc = std::move(imported.doc);
        warnings = std::move(imported.warnings);
        unbound = std::move(imported.unbound);
    }
    saveKinema(doc, out);
    if (args.has("json")) {
        std::cout << nlohmann::json({{"output", out}, {"nodes", doc.scene->nodes.size()}, {"clips", doc.clips.size()},
                                     {"unbound", unbound}, {"warnings", warnings}})
                         .dump(2)
                  << "\n";
    } else {
        for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
        std::cout << "wrote " << out << ": " << doc.scene->nodes.size() << " nodes, " << doc.clips.size() << " clips";
        if (!unbound.empty()) std::cout << ", " << unbound.size() << " tracks bound to nothing";
        std::cout << "\n";
    }
    return 0;
}

}  // namespace kinema::cli
