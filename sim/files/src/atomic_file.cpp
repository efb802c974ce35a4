#include "granclock/atomic_file.hpp"

#include <string_view>

#include "granclock/errors.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

namespace granclock {
namespace fs = std::filesystem;

std::string partial_path(const std::string& final_path) {
    return final_path + ".partial";
}

std::string final_path_of(const std::string& path) {
    constexpr std::string_view kSuffix = ".partial";
    const bool partial = path.size() > kSuffix.size() && path.ends_with(kSuffix);
    return partial ? path.substr(0, path.size() - kSuffix.size()) : path;
}

void make_parent_folders(const std::string& final_path) {
    const fs::path parent = fs::path(final_path).parent_path();
    if (parent.empty()) return;
    std::error_code error;
    fs::create_directories(parent, error);
    if (error)
        throw RunError(final_path + ": cannot make the folder " + parent.string() + " (" +
                       error.message() + ")");
}

void commit_file(const std::string& partial, const std::string& final_path) {
    std::error_code error;
    fs::rename(partial, final_path, error);
    if (error)
        throw RunError(partial + ": cannot rename it to " + final_path + " (" + error.message() +
                       ")");
}

void discard_file(const std::string& partial) noexcept {
    std::error_code ignored;
    fs::remove(partial, ignored);
}

void write_atomically(const std::string& final_path,
                      const std::function<void(const std::string& partial)>& fill) {
    make_parent_folders(final_path);
    const std::string partial = partial_path(final_path);
    try {
        fill(partial);
        commit_file(partial, final_path);
    } catch (...) {
        discard_file(partial);
        throw;
    }
}

namespace {

// Whether the open `descriptor` is still the file at `path`: a holder that gave up its
// lock removed the file first, so a lock taken on a removed file is no lock.
bool still_at(int descriptor, const std::string& path) {
    struct stat open_file {
    }, named{};
    return fstat(descriptor, &open_file) == 0 && stat(path.c_str(), &named) == 0 &&
           open_file.st_dev == named.st_dev && open_file.st_ino == named.st_ino;
}

} // namespace

OutputLock::OutputLock(const std::string& final_path) : lock_file_(final_path + ".lock") {
    make_parent_folders(final_path);
    for (int attempt = 0; attempt < 3; ++attempt) {
        descriptor_ = open(lock_file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (descriptor_ < 0)
            throw RunError(lock_file_ + ": cannot make the lock file (" + std::strerror(errno) +
                           ")");
        if (flock(descriptor_, LOCK_EX | LOCK_NB) != 0) {
            close(descriptor_);
            descriptor_ = -1;
            throw InputError(final_path +
                             ": another granclock process is writing it now; wait for it to "
                             "finish, or write this one elsewhere with --out");
        }
        if (still_at(descriptor_, lock_file_)) return;
        close(descriptor_); // its holder removed it as we opened it: take the new one
        descriptor_ = -1;
    }
    throw RunError(lock_file_ + ": the lock file keeps being replaced; is another writer looping?");
}

OutputLock::OutputLock(OutputLock&& other) noexcept
    : lock_file_(std::move(other.lock_file_)), descriptor_(std::exchange(other.descriptor_, -1)) {}

OutputLock::~OutputLock() {
    if (descriptor_ < 0) return;
    unlink(lock_file_.c_str()); // before the lock goes, so no one locks a removed file
    close(descriptor_);
}

} // namespace granclock
