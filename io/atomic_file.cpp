#include "io/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/detail/prefault.h"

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
std::string fileNameOf(const std::string& path)
{
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// "<name>.tmp-<pid>-<n>" -> pid, or 0 when `entry` is not a temporary file of `name`.
pid_t temporaryOwner(const std::string& entry, const std::string& name)
{
    const std::string prefix = name + ".tmp-";
    if (entry.size() <= prefix.size() || entry.compare(0, prefix.size(), prefix) != 0) return 0;
    std::size_t i = prefix.size();
    long long pid = 0;
    for (; i < entry.size() && entry[i] >= '0' && entry[i] <= '9' && pid < (1LL << 40); ++i) pid = pid * 10 + (entry[i] - '0');
    if (i == prefix.size() || i >= entry.size() || entry[i] != '-' || pid <= 0 || pid > (1LL << 31)) return 0;
    for (++i; i < entry.size(); ++i)
        if (entry[i] < '0' || entry[i] > '9') return 0;
    return entry.back() == '-' ? 0 : static_cast<pid_t>(pid);
}

// A save killed between creating its temporary file and the rename leaves the file behind
// (nothing runs on SIGKILL or a power cut). The next save of the same target removes those
// whose process is gone: kill(pid, 0) says ESRCH. A live owner's (another Kinema saving the
// same file, or this process's other threads) is left alone. Best effort: errors are ignored.
void removeStaleTemporaries(const std::string& path)
{
    namespace fs = std::filesystem;
    const std::string name = fileNameOf(path);
    std::error_code error;
    fs::directory_iterator it(folderOf(path), error), end;
    for (; !error && it != end; it.increment(error)) {
        const std::string entry = it->path().filename().string();
        const pid_t owner = temporaryOwner(entry, name);
        if (owner == 0 || owner == ::getpid()) continue;
        if (::kill(owner, 0) == 0 || errno != ESRCH) continue;
        std::error_code ignored;
        fs::remove(it->path(), ignored);
    }
}
}  // namespace

void writeFileAtomically(const std::string& path, std::string_view data)
{
    static std::atomic<unsigned> counter{0};
    removeStaleTemporaries(path);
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
    std::string text;
    text.reserve(static_cast<std::size_t>(size));
    // Faulted in before it is filled, in 2 MiB pages where it can be: a 111 MB .kinema took
    // 27,000 page faults otherwise, a third of its load's system time on this VM.
    detail::prefaultForWriting(text.data(), static_cast<std::size_t>(size));
    text.resize(static_cast<std::size_t>(size));
    if (size > 0 && !in.read(text.data(), size)) throw IoError(path + ": cannot read");
    return text;
}

}  // namespace kinema
