#pragma once
// What an export writes that diagnose (model/diagnose.h) calls an error: a CUBICSPLINE
// swing across a sign flip, a norm dip, non-finite numbers, non-increasing times, two
// tracks on one target. Export writes the motion as the document plays it (it never
// changes it unasked) and warns, naming clip, node, track, key times and the fix that
// repairs it; `kinema-cli export --repair` runs that fix first.
#include <string>
#include <vector>

#include "model/diagnose.h"
#include "model/document.h"

namespace kinema {

// The error findings of the clips an export writes (`clip` empty: every clip).
std::vector<Finding> exportFindings(const Document& doc, const std::string& clip = "");

// One warning line per finding: 'clip "walk", node 2 "arm", track 0 (rotation):
// quaternion-sign-flip at keys 3, 4 (1.5 s, 2 s): ...; repair: kinema-cli fix --only hemisphere
// (or export --repair)'.
std::string exportFindingWarning(const Document& doc, const Finding& finding);

}  // namespace kinema
