#include <iostream>

#include "cli/commands.h"
#include "cli/progress.h"
#include "io/document_file.h"

namespace kinema::cli {

Document loadAnyDocument(const std::string& path, const LoadOptions& options)
{
    progress().step("reading " + path, 0, 0.5);
    OpenedDocument opened = openDocumentFile(path, options.allowOutsideUris);
    progress().update(1);
    if (!options.quiet)
        for (const std::string& w : opened.warnings) std::cerr << "warning: " << w << "\n";
    return std::move(opened.doc);
}

}  // namespace kinema::cli
