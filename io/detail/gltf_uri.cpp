#include "io/detail/gltf_uri.h"

#include <cctype>
#include <vector>

namespace kinema::gltf {

namespace {
int hex(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

bool percentDecode(const std::string& in, std::string& out)
{
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
        if (in[i] != '%') {
            out += in[i];
            continue;
        }
        if (i + 2 >= in.size() || hex(in[i + 1]) < 0 || hex(in[i + 2]) < 0) return false;
        out += static_cast<char>(hex(in[i + 1]) * 16 + hex(in[i + 2]));
        i += 2;
    }
    return true;
}
}  // namespace

UriCheck checkUri(const std::string& uri)
{
    UriCheck r;
    if (uri.rfind("data:", 0) == 0) {
        r.kind = UriKind::Data;
        return r;
    }
    // A scheme is letters, digits, + - . before the first ':' (RFC 3986).
    const auto colon = uri.find(':');
    const auto slash = uri.find('/');
    std::string rest = uri;
    bool file = false;
    if (colon != std::string::npos && colon > 0 && (slash == std::string::npos || colon < slash) &&
        std::isalpha(static_cast<unsigned char>(uri[0]))) {
        const std::string scheme = uri.substr(0, colon);
        if (scheme != "file") {
            r.kind = UriKind::Remote;
            return r;
        }
        file = true;
        rest = uri.substr(colon + 1);
        if (rest.rfind("//", 0) == 0) rest = rest.substr(rest.find('/', 2) == std::string::npos ? rest.size() : rest.find('/', 2));
    }
    if (!percentDecode(rest, r.path)) {
        r.why = "a % is not followed by two hex digits";
        return r;
    }
    if (r.path.empty()) {
        r.why = "empty";
        return r;
    }
    if (r.path.find('\0') != std::string::npos) {
        r.why = "contains a NUL byte";
        return r;
    }
    if (file || r.path[0] == '/') {
        r.absolute = r.path[0] == '/';
        r.kind = UriKind::Outside;
        return r;
    }
    // Walk the segments: the folder depth must never go below the file's own folder.
    int depth = 0;
    std::size_t start = 0;
    while (start <= r.path.size()) {
        const auto end = r.path.find('/', start);
        const std::string seg = r.path.substr(start, end == std::string::npos ? std::string::npos : end - start);
        if (seg == "..") {
            if (--depth < 0) {
                r.kind = UriKind::Outside;
                return r;
            }
        } else if (!seg.empty() && seg != ".") {
            ++depth;
        }
        if (end == std::string::npos) break;
        start = end + 1;
    }
    r.kind = UriKind::Inside;
    return r;
}

}  // namespace kinema::gltf
