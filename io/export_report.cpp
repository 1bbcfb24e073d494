#include "io/export_report.h"

#include <sstream>

namespace kinema {

std::string exportReportText(const GltfExportReport& report, const std::string& out)
{
    std::ostringstream s;
    s << "wrote " << out << "\n";
    for (const TrackExport& t : report.tracks) {
        s << "  clip \"" << t.clip << "\" node " << t.node << " \"" << t.nodeName << "\" " << t.property << ": ";
        if (t.skipped)
            s << "skipped";
        else
            s << t.keys << " keys " << t.interpolation << ", deviation " << t.deviation << (t.unit == "deg" ? " deg" : "");
        s << "\n";
        for (const auto& n : t.notes) s << "    " << n << "\n";
    }
    for (const auto& w : report.warnings) s << "warning: " << w << "\n";
    return s.str();
}

}  // namespace kinema
