// kinema-cli diagnose: rotation problems other tools exported (model/diagnose.h).
#include <nlohmann/json.hpp>

#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "model/diagnose.h"

namespace kinema::cli {

namespace {
const char* kDiagnoseHelp = R"(usage: kinema-cli diagnose FILE [--json] [--allow-outside-uris]

Lists rotation (and tangent) problems per clip and track, with key indices and times, a
severity and the repair that fixes it (kinema-cli fix; docs/ROTATION-REPAIR.md):
  quaternion-sign-flip, cubic-norm-dip, rotation-gap, non-unit-quaternion,
  non-increasing-times, non-finite, gimbal, constant-with-tangents, end-tangents,
  degrees-as-radians, duplicate-target.
Exit status 0 whatever it finds (2 when FILE cannot be read).
  --json   {"findings": [{"clip", "node", "track", "kind", "severity", "keys", "times",
           "message", "fix"}]}; node is the scene (glTF) node index, track the track's
           index in its clip, fix the repair's name or "" when none can guess
)";
}  // namespace

// Shared with fix.cpp.
nlohmann::json findingsJson(const Document& doc, const std::vector<Finding>& findings)
{
    nlohmann::json out = nlohmann::json::array();
    for (const Finding& f : findings) {
        const Clip& clip = *doc.clips[f.track.clip];
        const Track& track = *clip.tracks[f.track.track];
        out.push_back({{"clip", clip.name}, {"node", doc.scene->indexOf(track.node)}, {"track", f.track.track}, {"kind", f.kind},
                       {"severity", std::string(toString(f.severity))}, {"keys", f.keys}, {"times", f.times}, {"message", f.message},
                       {"fix", f.fix}});
    }
    return out;
}

void printFindings(const Document& doc, const std::vector<Finding>& findings)
{
    for (const Finding& f : findings) {
        const Clip& clip = *doc.clips[f.track.clip];
        const Track& track = *clip.tracks[f.track.track];
        std::cout << toString(f.severity) << ": clip \"" << clip.name << "\" track " << f.track.track << " (node "
                  << doc.scene->indexOf(track.node) << ") " << f.kind << ": " << f.message;
        if (!f.keys.empty()) {
            std::cout << "; keys";
            for (std::size_t i = 0; i < f.keys.size() && i < 8; ++i) std::cout << " " << f.keys[i];
            if (f.keys.size() > 8) std::cout << " ...";
        }
        std::cout << (f.fix.empty() ? "" : " [fix: " + f.fix + "]") << "\n";
    }
}

int runDiagnose(const std::vector<std::string>& argv)
{
    Args args(argv, {}, {"json", "help", "allow-outside-uris"});
    if (args.has("help")) {
        std::cout << kDiagnoseHelp;
        return 0;
    }
    if (args.positional().size() != 1) throw UsageError("diagnose takes one FILE\n" + std::string(kDiagnoseHelp));
    LoadOptions load;
    load.allowOutsideUris = args.has("allow-outside-uris");
    load.quiet = args.has("json");
    const Document doc = loadAnyDocument(args.positional()[0], load);
    progress().finish();  // the rest is quick; the bar goes before the output
    const std::vector<Finding> findings = diagnose(doc);
    if (args.has("json")) {
        std::cout << nlohmann::json({{"findings", findingsJson(doc, findings)}}).dump(2) << "\n";
    } else {
        printFindings(doc, findings);
        if (findings.empty()) std::cout << "no findings\n";
    }
    return 0;
}

}  // namespace kinema::cli
