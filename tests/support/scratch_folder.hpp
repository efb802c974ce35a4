// The tests' one temporary folder: made fresh under the system's temporary folder and
// removed, with everything in it, when the object goes. A test that writes files makes
// one of these rather than naming its own paths, so that nothing it wrote outlives it and
// two test processes (ctest -j) never share a file.
#pragma once

#include <filesystem>
#include <string>

namespace granclock::test {

class ScratchFolder {
  public:
    // The folder is named granclock-<purpose>-XXXXXX, so that one left behind by a test
    // that was killed says which test made it.
    explicit ScratchFolder(const std::string& purpose = "test");
    ~ScratchFolder();
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;

    const std::filesystem::path& path() const { return path_; }
    // A path inside the folder; nothing is created there.
    std::string file(const std::string& name) const { return (path_ / name).string(); }

  private:
    std::filesystem::path path_;
};

} // namespace granclock::test
