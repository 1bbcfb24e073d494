#include <iostream>

#include "cli/commands.h"
#include "io/gltf_import.h"
#include "io/kinema_file.h"

namespace kinema::cli {

Document loadAnyDocument(const std::string& path, const LoadOptions& options)
{
    if (!isGltfPath(path)) return loadKinema(path);
    GltfImportOptions gltf;
    gltf.allowOutsideUris = options.allowOutsideUris;
    GltfImport imported = importGltf(path, gltf);
    if (!options.quiet)
        for (const std::string& w : imported.warnings) std::cerr << "warning: " << w << "\n";
    return std::move(imported.doc);
}

}  // namespace kinema::cli
