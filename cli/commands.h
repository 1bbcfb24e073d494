#pragma once
#include <string>
#include <vector>

#include "model/document.h"

namespace kinema::cli {

// Each returns the process exit status; errors go to stderr.
int runInfo(const std::vector<std::string>& args);
int runSample(const std::vector<std::string>& args);

// Loads any document the CLI accepts (.kinema for now), or throws LoadError naming the file.
Document loadAnyDocument(const std::string& path);

}  // namespace kinema::cli
