// kinema-cli: Kinema's operations without a GUI. Exit status 0 on success, 2 on bad input
// or a bad argument, with a message on stderr that names the file and the problem.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/graph.h"
#include "cli/progress.h"
#include "io/atomic_file.h"
#include "io/gltf_export.h"
#include "io/gltf_import.h"
#include "io/http_server.h"
#include "io/kinema_file.h"

namespace {
const char* kHelp = R"(usage: kinema-cli COMMAND [ARGS] (kinema-cli COMMAND --help for each)

commands:
  info FILE [--json]                                   clips, tracks and key counts
  sample FILE [--clip NAME] (--times T,... | --n N) --json   Kinema's evaluation of clips
  import IN.gltf|IN.glb -o DOC.kinema                  a glTF file into a document
  import IN.json [--scene MODEL.glb] -o DOC.kinema     three.js AnimationClip / ObjectLoader JSON
  import IN.bvh -o DOC.kinema [--scale S] [--fps F] [--rotations euler|quaternion]   BVH motion capture
  export IN -o OUT.glb|OUT.gltf|OUT.json [--mode cubic|linear|step] [--fps N] [--tolerance DEG]
         [--clip NAME] [--format gltf|three-json] [--json]      glTF, or three.js AnimationClip JSON
         [--subdivide LEVEL | --subdivide-all LEVEL]           subdivision cages written refined
  export DOC --graph NAME --format three-recipe -o OUT.json    a blend graph as three.js mixer actions
  bake DOC --graph NAME -o OUT.glb [--fps N | --tolerance T]   a blend graph baked to one clip
  sample DOC --graph NAME (--times ... | --n N) --json          Kinema's evaluation of a blend graph
  diagnose FILE [--json]                               rotation problems other tools exported
  fix IN -o OUT(.kinema|.glb|.gltf) [--only KIND,...] [--json]   repair them (docs/ROTATION-REPAIR.md)
  reduce IN -o OUT [--position-tolerance D] [--rotation-tolerance-deg DEG] [--mode cubic|linear] [--json]
                                                       the fewest keys within a tolerance
  preview FILE [--clip NAME | --graph NAME] [--port P] [--no-open]   play it in three.js in a browser
FILE and IN may be .kinema, .gltf, .glb, three.js .json or .bvh.
--quiet (any command): no progress bar. The bar is drawn on standard error for work longer
than a second, and only when standard error is a terminal.
)";
}

int main(int argc, char** argv)
{
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        std::cout << kHelp;
        return args.empty() ? 2 : 0;
    }
    const std::string command = args[0];
    args.erase(args.begin());
    const auto quiet = std::find(args.begin(), args.end(), "--quiet");
    const bool wantsBar = quiet == args.end() && kinema::cli::stderrIsTerminal();
    if (quiet != args.end()) args.erase(quiet);
    kinema::cli::startProgress(command, wantsBar);
    struct StopBar {
        ~StopBar() { kinema::cli::stopProgress(); }
    } stopBar;  // erased before any error message below
    try {
        if (command == "info") return kinema::cli::runInfo(args);
        if (command == "sample") return kinema::cli::runSample(args);
        if (command == "import") return kinema::cli::runImport(args);
        if (command == "export") return kinema::cli::runExport(args);
        if (command == "bake") return kinema::cli::runBake(args);
        if (command == "diagnose") return kinema::cli::runDiagnose(args);
        if (command == "fix") return kinema::cli::runFix(args);
        if (command == "reduce") return kinema::cli::runReduce(args);
        if (command == "preview") return kinema::cli::runPreview(args);
        std::cerr << "kinema-cli: unknown command \"" << command << "\"\n" << kHelp;
        return 2;
    } catch (const kinema::cli::UsageError& e) {
        kinema::cli::stopProgress();
        std::cerr << "kinema-cli " << command << ": " << e.what() << "\n";
    } catch (const kinema::LoadError& e) {
        kinema::cli::stopProgress();
        std::cerr << "kinema-cli " << command << ": " << e.what() << "\n";
    } catch (const kinema::GltfExportError& e) {
        kinema::cli::stopProgress();
        std::cerr << "kinema-cli " << command << ": " << e.what() << "\n";
    } catch (const kinema::ImportError& e) {
        kinema::cli::stopProgress();
        std::cerr << "kinema-cli " << command << ": " << e.what() << "\n";
    } catch (const kinema::HttpError& e) {
        std::cerr << "kinema-cli " << command << ": " << e.what() << "\n";
    } catch (const kinema::IoError& e) {
        kinema::cli::stopProgress();
        std::cerr << "kinema-cli " << command << ": " << e.what() << "\n";
    } catch (const std::exception& e) {
        kinema::cli::stopProgress();
        std::cerr << "kinema-cli " << command << ": " << e.what() << "\n";
    }
    return 2;
}
