// kinema-cli preview: the document played by three.js in a browser (docs/PREVIEW.md).
#include <spawn.h>
#include <sys/wait.h>

#include <csignal>
#include <filesystem>
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "io/http_server.h"
#include "io/preview_site.h"

extern char** environ;

namespace kinema::cli {

namespace {
const char* kPreviewHelp = R"(usage: kinema-cli preview FILE [--clip NAME | --graph NAME] [--port P] [--no-open] [--three-dir DIR]

Exports FILE as one .glb with every clip (for --graph, also the three.js mixer recipe of
the graph, docs/threejs-recipe.md) and serves it on 127.0.0.1 with a page that plays it
with three.js, then opens the default browser (xdg-open). The first line of standard
output is the address, http://127.0.0.1:PORT/. Ctrl+C (SIGINT) or SIGTERM stops it.
  --clip NAME      the clip shown first (the page lists every clip)
  --graph NAME     play this blend graph (one three.js can express; else bake it first)
  --port P         the port (default 0: a free one)
  --no-open        do not open a browser
  --three-dir DIR  the npm package three's folder (default: $KINEMA_THREE_DIR, else
                   tests/conformance/node_modules/three of the source tree built from)
The page never loads anything from the network. window.kinema.setTime(seconds, name) and
window.kinema.pose() make it scriptable (docs/PREVIEW.md).
)";

HttpServer* running = nullptr;

extern "C" void stopOnSignal(int)
{
    if (running) running->stop();
}

pid_t openBrowser(const std::string& url)
{
    pid_t pid = -1;
    std::string program = "xdg-open";
    std::string arg = url;
    char* argv[] = {program.data(), arg.data(), nullptr};
    if (::posix_spawnp(&pid, "xdg-open", nullptr, nullptr, argv, environ) != 0) {
        std::cerr << "kinema-cli preview: could not run xdg-open; open " << url << " yourself\n";
        return -1;
    }
    return pid;
}
}  // namespace

int runPreview(const std::vector<std::string>& argv)
{
    Args args(argv, {"clip", "graph", "port", "three-dir"}, {"no-open", "help"});
    if (args.has("help")) {
        std::cout << kPreviewHelp;
        return 0;
    }
    if (args.positional().size() != 1) throw UsageError("preview takes one FILE\n" + std::string(kPreviewHelp));
    if (args.has("clip") && args.has("graph")) throw UsageError("preview takes --clip or --graph, not both");
    long port = 0;
    if (auto p = args.value("port")) {
        const double v = parseNumber(*p, "port");
        if (v < 0 || v > 65535 || v != static_cast<double>(static_cast<long>(v)))
            throw UsageError("--port: \"" + *p + "\" is not a port number from 0 to 65535");
        port = static_cast<long>(v);
    }
    const std::string& path = args.positional()[0];
    const Document doc = loadAnyDocument(path);
    PreviewOptions options;
    options.clip = args.value("clip").value_or("");
    options.graph = args.value("graph").value_or("");
    options.threeDir = args.value("three-dir").value_or("");
    options.title = std::filesystem::path(path).filename().string();
    PreviewSite site = [&] {
        try {
            return PreviewSite(doc, options);
        } catch (const PreviewError& e) {
            throw UsageError(path + ": " + e.what());
        }
    }();
    for (const std::string& w : site.warnings()) std::cerr << "warning: " << w << "\n";
    HttpServer server(static_cast<std::uint16_t>(port), [&site](const std::string& p) { return site.respond(p); });
    running = &server;
    std::signal(SIGINT, stopOnSignal);
    std::signal(SIGTERM, stopOnSignal);
    std::cout << server.address() << std::endl;  // the first line, flushed: scripts read it
    std::cerr << "kinema-cli preview: serving " << path << " with three.js from " << site.threeDir() << "; Ctrl+C stops\n";
    const pid_t browser = args.has("no-open") ? -1 : openBrowser(server.address());
    server.run();
    running = nullptr;
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (browser > 0) ::waitpid(browser, nullptr, WNOHANG);
    std::cerr << "kinema-cli preview: stopped after " << server.answered() << " requests\n";
    return 0;
}

}  // namespace kinema::cli
