#include <iostream>

#include "cli/commands.h"
#include "io/document_file.h"

namespace kinema::cli {

Document loadAnyDocument(const std::string& path, const LoadOptions& options)
{
    OpenedDocument opened = openDocumentFile(path, options.allowOutsideUris);
    if (!options.quiet)
        for (const std::string& w : opened.warnings) std::cerr << "warning: " << w << "\n";
    return std::move(opened.doc);
}

}  // namespace kinema::cli
