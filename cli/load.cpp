#include "io/kinema_file.h"
#include "cli/commands.h"

namespace kinema::cli {

Document loadAnyDocument(const std::string& path) { return loadKinema(path); }

}  // namespace kinema::cli
