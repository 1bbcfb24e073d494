#pragma once
#include <string>
#include <vector>

#include "model/document.h"

namespace kinema::cli {

// Each returns the process exit status; errors go to stderr.
int runInfo(const std::vector<std::string>& args);
int runSample(const std::vector<std::string>& args);
int runImport(const std::vector<std::string>& args);
int runExport(const std::vector<std::string>& args);
int runDiagnose(const std::vector<std::string>& args);
int runFix(const std::vector<std::string>& args);
int runReduce(const std::vector<std::string>& args);
int runPreview(const std::vector<std::string>& args);  // cli/preview.cpp

struct LoadOptions {
    bool allowOutsideUris = false;  // --allow-outside-uris
    bool quiet = false;             // no import warnings on stderr
};

// Loads a .kinema document, or imports a .gltf/.glb (its warnings go to stderr). Throws
// LoadError or ImportError naming the file.
Document loadAnyDocument(const std::string& path, const LoadOptions& options = {});

}  // namespace kinema::cli
