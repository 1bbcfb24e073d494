#include "io/document_file.h"

#include "io/bvh_import.h"
#include "io/gltf_import.h"
#include "io/kinema_file.h"
#include "io/three_json_import.h"

namespace kinema {

OpenedDocument openDocumentFile(const std::string& path, bool allowOutsideUris)
{
    if (isThreeJsonPath(path)) {
        ThreeJsonImport imported = importThreeJson(path);
        return {std::move(imported.doc), std::move(imported.warnings), true};
    }
    if (isBvhPath(path)) {
        BvhImport imported = importBvh(path);
        return {std::move(imported.doc), std::move(imported.warnings), true};
    }
    if (!isGltfPath(path)) return {loadKinema(path), {}, false};
    GltfImportOptions options;
    options.allowOutsideUris = allowOutsideUris;
    GltfImport imported = importGltf(path, options);
    return {std::move(imported.doc), std::move(imported.warnings), true};
}

}  // namespace kinema
