// How much more a file may grow: the free space of its disk, and the size limit the
// process runs under (ulimit -f). Runs check it before they write, so that a full disk
// stops a run at a complete checkpoint instead of in the middle of a write.
#pragma once

#include <cstdint>
#include <string>

namespace granclock {

// Bytes `file` (existing or not) may still grow by; the folder it is in must exist.
std::uint64_t room_for(const std::string& file);

// "512 KiB", "3.2 MiB": a size for messages.
std::string describe_bytes(std::uint64_t bytes);

} // namespace granclock
