// Atomic save: the target is either the old file or the new one, never a mix, and no
// temporary file is left behind.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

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

}  // namespace
}  // namespace kinema
