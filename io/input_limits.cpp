#include "io/input_limits.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "io/atomic_file.h"

namespace kinema {

namespace {

std::size_t fromEnvironment(const char* name, std::size_t fallback, std::size_t unit)
{
    const char* text = std::getenv(name);
    if (!text || !*text) return fallback;
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(text, &end, 10);
    if (errno != 0 || *end != '\0' || v == 0 || v > (std::size_t(-1) / unit)) return fallback;
    return static_cast<std::size_t>(v) * unit;
}

std::string megabytes(std::size_t bytes)
{
    if (bytes < 1024 * 1024) return std::to_string(bytes) + " bytes";
    const double mb = static_cast<double>(bytes) / (1024.0 * 1024.0);
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, mb < 10 ? "%.2f MB" : "%.0f MB", mb);
    return buffer;
}

}  // namespace

InputLimits defaultInputLimits()
{
    InputLimits limits;
    limits.maxFileBytes = fromEnvironment("KINEMA_MAX_FILE_MB", limits.maxFileBytes, 1024 * 1024);
    limits.json.maxDepth = fromEnvironment("KINEMA_MAX_JSON_DEPTH", limits.json.maxDepth, 1);
    limits.json.maxBytes = limits.maxFileBytes;
    return limits;
}

std::string readInputFile(const std::string& path, std::size_t maxBytes)
{
    struct stat st;
    if (::stat(path.c_str(), &st) != 0) throw IoError(path + ": cannot open: " + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw IoError(path + ": is a folder, not a file");
    if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > maxBytes)
        throw IoError(fileTooLargeMessage(path, static_cast<std::size_t>(st.st_size), maxBytes));
    std::string text = readFile(path);
    // Not a regular file (a pipe): its size is known only now.
    if (text.size() > maxBytes)
        throw IoError(fileTooLargeMessage(path, text.size(), maxBytes));
    return text;
}

std::string fileTooLargeMessage(const std::string& path, std::size_t bytes, std::size_t maxBytes)
{
    return path + ": the file is " + megabytes(bytes) + ", more than the " + megabytes(maxBytes) +
           " Kinema reads; set KINEMA_MAX_FILE_MB to read larger files";
}

}  // namespace kinema
