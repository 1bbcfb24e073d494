#include "io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>

namespace kinema {

namespace {
std::string systemError(const std::string& path, const char* doing)
{
    return path + ": " + doing + ": " + std::strerror(errno);
}

std::string folderOf(const std::string& path)
{
    const auto slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}
}  // namespace

void writeFileAtomically(const std::string& path, std::string_view data)
{
    static std::atomic<unsigned> counter{0};
    const std::string temp = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) throw IoError(systemError(temp, "cannot create the temporary file"));
    auto fail = [&](const char* doing) {
        const std::string message = systemError(path, doing);
        ::close(fd);
        ::unlink(temp.c_str());
        throw IoError(message);
    };
    std::size_t written = 0;
    while (written < data.size()) {
        const ssize_t n = ::write(fd, data.data() + written, data.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail("cannot write");
        }
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) fail("cannot flush to disk");
    if (::close(fd) != 0) {
        const std::string message = systemError(path, "cannot close");
        ::unlink(temp.c_str());
        throw IoError(message);
    }
    if (::rename(temp.c_str(), path.c_str()) != 0) {
        const std::string message = systemError(path, "cannot replace");
        ::unlink(temp.c_str());
        throw IoError(message);
    }
    // Make the rename itself durable.
    const int dir = ::open(folderOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

std::string readFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw IoError(path + ": cannot open: " + std::strerror(errno));
    // One read into the result (an ostringstream held a second copy of the whole file).
    const std::streamoff size = in.tellg();
    if (size < 0) throw IoError(path + ": cannot read");
    in.seekg(0);
    std::string text(static_cast<std::size_t>(size), '\0');
    if (size > 0 && !in.read(text.data(), size)) throw IoError(path + ": cannot read");
    return text;
}

}  // namespace kinema
