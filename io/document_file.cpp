#include "io/document_file.h"

#include "io/gltf_import.h"
#include "io/kinema_file.h"

namespace kinema {

OpenedDocument openDocumentFile(const std::string& path, bool allowOutsideUris)
{
    if (!isGltfPath(path)) return {loadKinema(path), {}, false};
    GltfImportOptions options;
    options.allowOutsideUris = allowOutsideUris;
    GltfImport imported = importGltf(path, options);
    return {std::move(imported.doc), std::move(imported.warnings), true};
}

}  // namespace kinema
