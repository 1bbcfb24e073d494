#pragma once
// Files written so that a crash or a full disk never leaves a half-written document: the
// data goes to a temporary file in the same folder, is flushed to disk, and then renamed
// over the target (rename is atomic on POSIX file systems).
#include <stdexcept>
#include <string>
#include <string_view>

namespace kinema {

struct IoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The temporary file is "<path>.tmp-<pid>-<n>". A save killed before its rename (SIGKILL,
// power cut) leaves one behind; every save first removes those of `path` whose process no
// longer exists, so they never pile up (docs/RELIABILITY.md).
// Throws IoError naming the file and the system's reason; the target is then untouched.
void writeFileAtomically(const std::string& path, std::string_view data);

// Throws IoError naming the file when it cannot be read.
std::string readFile(const std::string& path);

}  // namespace kinema
