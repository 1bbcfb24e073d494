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

// RFC 2397: "data:" [mediatype] [";base64"] "," data. glTF buffers and images are base64;
// checked character by character here, so a broken payload is refused before tinygltf
// (whose decoder stops quietly at the first bad character) reads a short buffer.
std::string dataUriProblem(const std::string& uri)
{
    const auto comma = uri.find(',');
    if (comma == std::string::npos) return "a data: URI without a ',' before its data";
    const std::string header = uri.substr(0, comma);
    if (header.size() < 12 || header.compare(header.size() - 7, 7, ";base64") != 0) return "a data: URI that is not base64 (glTF needs \";base64,\")";
    std::size_t end = uri.size();
    std::size_t padding = 0;
    while (end > comma + 1 && uri[end - 1] == '=' && padding < 2) {
        --end;
        ++padding;
    }
    for (std::size_t i = comma + 1; i < end; ++i) {
        const unsigned char c = static_cast<unsigned char>(uri[i]);
        if (!(std::isalnum(c) || c == '+' || c == '/'))
            return "its base64 data has " + (std::isprint(c) ? "'" + std::string(1, static_cast<char>(c)) + "'" : "byte " + std::to_string(c)) +
                   " at character " + std::to_string(i - comma - 1) + ", which is not base64";
    }
    const std::size_t digits = end - comma - 1;
    if (digits % 4 == 1 || (padding && (digits + padding) % 4 != 0))
        return "its base64 data has " + std::to_string(digits) + " characters, which is no whole number of bytes";
    return "";
}

UriCheck checkUri(const std::string& uri)
{
    UriCheck r;
    if (uri.rfind("data:", 0) == 0) {
        r.kind = UriKind::Data;
        r.why = dataUriProblem(uri);
        if (!r.why.empty()) r.kind = UriKind::Invalid;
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
