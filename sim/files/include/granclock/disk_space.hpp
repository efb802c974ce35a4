// How much more a file may grow: the free space of its disk, and the size limit the
// process runs under (ulimit -f). Runs check it before they write, so that a full disk
// stops a run at a complete checkpoint instead of in the middle of a write.
#pragma once

#include <cstdint>
#include <string>

namespace granclock {

struct Room {
    std::uint64_t bytes = 0;   // what `file` may still grow by
    bool size_limited = false; // the process's file size limit, not the disk, sets it
    // "the disk at out/ is full" or "the file size limit of this process is reached".
    std::string shortage(const std::string& file) const;
};

// The folder `file` is in: "." for a bare name.
std::string folder_of(const std::string& file);

// The room of `file` (existing or not); the folder it is in must exist.
Room room_for(const std::string& file);

// "512 KiB", "3.2 MiB": a size for messages.
std::string describe_bytes(std::uint64_t bytes);

} // namespace granclock
