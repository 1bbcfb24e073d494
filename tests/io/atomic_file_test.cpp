// Atomic save: the target is either the old file or the new one, never a mix, and no
// temporary file is left behind.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "io/atomic_file.h"

namespace kinema {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name)
{
    const fs::path dir = fs::path(::testing::TempDir()) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

TEST(AtomicFile, WritesAndReplaces)
{
    const fs::path dir = freshDir("atomic_writes");
    const std::string path = (dir / "doc.kinema").string();
    writeFileAtomically(path, "first");
    EXPECT_EQ(readFile(path), "first");
    writeFileAtomically(path, "second, longer than the first");
    EXPECT_EQ(readFile(path), "second, longer than the first");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "a temporary file was left";
}

TEST(AtomicFile, ALargeFileReadsBackByteForByte)
{
    // 9 MiB and 3 bytes, past the size where readFile asks for huge pages, from an odd
    // offset pattern so a lost or shifted page would show.
    const fs::path dir = freshDir("atomic_large");
    const std::string path = (dir / "large.bin").string();
    std::string bytes((std::size_t{9} << 20) + 3, '\0');
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>((i * 2654435761u) >> 13);
    writeFileAtomically(path, bytes);
    EXPECT_EQ(fs::file_size(path), bytes.size());
    const std::string back = readFile(path);
    ASSERT_EQ(back.size(), bytes.size());
    EXPECT_TRUE(back == bytes);
}

TEST(AtomicFile, FailureLeavesTheOldFileAndNamesThePath)
{
    if (::geteuid() == 0) {
        // Root ignores directory permissions; make the rename fail instead: the target is a
        // non-empty directory, which rename(2) cannot replace with a file.
        const fs::path dir = freshDir("atomic_fails_root");
        const fs::path target = dir / "doc.kinema";
        fs::create_directories(target / "inside");
        try {
            writeFileAtomically(target.string(), "new");
            FAIL() << "replaced a directory";
        } catch (const IoError& e) {
            EXPECT_NE(std::string(e.what()).find(target.string() + ": cannot replace"), std::string::npos) << e.what();
        }
        EXPECT_TRUE(fs::is_directory(target / "inside"));
        EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "a temporary file was left";
        return;
    }
    const fs::path dir = freshDir("atomic_fails");
    const std::string path = (dir / "doc.kinema").string();
    writeFileAtomically(path, "precious");
    ::chmod(dir.c_str(), 0555);
    EXPECT_THROW(writeFileAtomically(path, "new"), IoError);
    ::chmod(dir.c_str(), 0755);
    EXPECT_EQ(readFile(path), "precious");
}

TEST(AtomicFile, MissingFolder)
{
    try {
        writeFileAtomically("/nonexistent-folder/doc.kinema", "x");
        FAIL() << "wrote into a folder that does not exist";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/doc.kinema.tmp-"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
    }
}

std::set<std::string> namesIn(const fs::path& dir)
{
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
    return names;
}

void touch(const fs::path& p) { std::ofstream(p) << "half a document"; }

// A pid that belonged to a process a moment ago and now to none (a child that exited and
// was reaped; pids are not reused at once).
pid_t deadPid()
{
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);
    return child;
}

// What a save killed before its rename leaves behind is removed by the next save of the
// same file; a live process's temporary, another file's and look-alike names stay.
TEST(AtomicFile, TheNextSaveRemovesTheTemporaryOfAKilledSave)
{
    const fs::path dir = freshDir("atomic_stale");
    const std::string path = (dir / "doc.kinema").string();
    const std::string dead = std::to_string(deadPid());
    const std::string live = std::to_string(::getppid());  // the test runner: alive
    const std::set<std::string> kept = {
        "doc.kinema.tmp-" + live + "-0",     // a live process may be saving right now
        "other.kinema.tmp-" + dead + "-0",   // another file's
        "doc.kinema.tmp-" + dead + "-x",     // not the pattern
        "doc.kinema.tmp-" + dead + "-",      // not the pattern
        "doc.kinema.tmp-" + dead,            // not the pattern
        "xdoc.kinema.tmp-" + dead + "-0",    // another file's
        "doc.kinema.tmp-" + dead + "-0.bak", // not the pattern
    };
    for (const auto& name : kept) touch(dir / name);
    touch(dir / ("doc.kinema.tmp-" + dead + "-0"));
    touch(dir / ("doc.kinema.tmp-" + dead + "-17"));
    writeFileAtomically(path, "saved");
    std::set<std::string> expected = kept;
    expected.insert("doc.kinema");
    EXPECT_EQ(namesIn(dir), expected);
    EXPECT_EQ(readFile(path), "saved");
}

}  // namespace
}  // namespace kinema
