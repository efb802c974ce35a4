#include "scratch_folder.hpp"

#include <cerrno>
#include <cstdlib>
#include <system_error>

namespace granclock::test {

ScratchFolder::ScratchFolder(const std::string& purpose) {
    // mkdtemp picks a name no other process holds, whatever runs beside this one.
    std::string name =
        (std::filesystem::temp_directory_path() / ("granclock-" + purpose + "-XXXXXX")).string();
    if (::mkdtemp(name.data()) == nullptr)
        throw std::system_error(errno, std::generic_category(), "mkdtemp " + name);
    path_ = name;
}

ScratchFolder::~ScratchFolder() {
    // A destructor must not throw; a folder that cannot be removed is left, not fatal.
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
}

} // namespace granclock::test
