#pragma once
// kinema-cli import for three.js JSON and BVH files (cli/import.cpp); glTF stays in
// cli/convert.cpp.
#include "cli/args.h"

namespace kinema::cli {

extern const char* const kImportAnimationHelp;

// `import IN.json|IN.bvh -o OUT.kinema ...`: the options already read into `args`.
int runImportAnimation(const Args& args);

}  // namespace kinema::cli
