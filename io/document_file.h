#pragma once
// Reading whatever Kinema opens: a .kinema document, or a .gltf/.glb, three.js .json or
// .bvh imported with its
// warnings. One function for `kinema-cli` and the editor, so both open the same files the
// same way.
#include <string>
#include <vector>

#include "model/document.h"

namespace kinema {

struct OpenedDocument {
    Document doc;
    std::vector<std::string> warnings;  // import warnings (problems three.js plays through)
    bool imported = false;              // a glTF: not a .kinema the document can be saved back to
};

// Throws LoadError (io/kinema_file.h) or ImportError (io/gltf_import.h) naming the file.
OpenedDocument openDocumentFile(const std::string& path, bool allowOutsideUris = false);

}  // namespace kinema
