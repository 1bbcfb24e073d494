#pragma once
// The fuzzers' common part: the input written to a file of this process's own (importGltf
// reads a path, as the CLI and the editor do), and the only exceptions a reader may throw.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace kinema::fuzz {

// A path in /dev/shm (memory) when there is one, named after the process.
inline std::string writeInput(const std::uint8_t* data, std::size_t size, const char* extension)
{
    static const std::string path = [&] {
        FILE* probe = std::fopen("/dev/shm/.kinema-fuzz-probe", "w");
        const std::string folder = probe ? "/dev/shm" : "/tmp";
        if (probe) std::fclose(probe);
        return folder + "/kinema-fuzz-" + std::to_string(::getpid()) + extension;
    }();
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) __builtin_trap();
    if (size) std::fwrite(data, 1, size, f);
    std::fclose(f);
    return path;
}

}  // namespace kinema::fuzz
