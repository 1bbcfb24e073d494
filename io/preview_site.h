#pragma once
// What `kinema-cli preview` and the editor's View > Preview in three.js serve
// (docs/PREVIEW.md): the document exported as one .glb with every clip, for a graph the
// three.js mixer recipe (docs/threejs-recipe.md), a manifest, the page
// (resources/preview/, built into the program) and three.js's own files from the npm
// package `three` on disk. Nothing is fetched from the network.
//
//   /, /index.html   the page            /preview.js     its module
//   /scene.glb       the export          /preview.json   the manifest
//   /three/...       files under the three.js package folder (three/build/three.module.js)
#include <stdexcept>
#include <string>
#include <vector>

#include "io/http_server.h"
#include "model/document.h"

namespace kinema {

struct PreviewOptions {
    std::string clip;      // the clip shown first (empty: the first clip)
    std::string graph;     // a blend graph to play with the recipe instead (empty: none)
    std::string threeDir;  // the npm package `three`'s folder (empty: defaultThreeDir())
    std::string title;     // shown on the page (a file name)
    // The cubic export's Euler -> quaternion bound. Tighter than export's default 0.01
    // degrees, so that what three.js plays is the document within 1e-5 per quaternion
    // component (a turn of a degrees moves a component by at most a/2 radians).
    double eulerToleranceDegrees = 0.0005;
};

struct PreviewError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// $KINEMA_THREE_DIR when set, else the package the build tree's conformance tests use
// (tests/conformance/node_modules/three of the source tree this was built from).
std::string defaultThreeDir();

class PreviewSite {
public:
    // Exports the document and checks the three.js folder. Throws PreviewError (an unknown
    // clip or graph, a graph three.js's mixer cannot play as it is, three.js missing) or
    // GltfExportError.
    PreviewSite(const Document& doc, const PreviewOptions& options);

    HttpResponse respond(const std::string& path) const;
    const std::string& threeDir() const { return threeDir_; }
    const std::vector<std::string>& warnings() const { return warnings_; }  // the export's

private:
    std::string glb_;
    std::string manifest_;
    std::string threeDir_;  // real path, no trailing '/'
    std::vector<std::string> warnings_;
};

// The page's files, built in from resources/preview/ (io/preview_page.cpp.in).
const char* previewIndexHtml();
const char* previewModuleJs();

}  // namespace kinema
