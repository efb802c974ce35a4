// Every output (run files, model files, pictures, plots, movies) is written under one
// temporary name beside its final path and renamed into place once complete, so that
// the final path holds either nothing, the previous version or a whole file.
#pragma once

#include <functional>
#include <string>

namespace granclock {

// Where `final_path` is written until it is complete: `final_path + ".partial"`.
std::string partial_path(const std::string& final_path);

// The final path a partial file stands for (`run.h5.partial` -> `run.h5`); any other
// path is returned as it is.
std::string final_path_of(const std::string& path);

// Makes the missing folders above `final_path`; throws RunError naming the folder.
void make_parent_folders(const std::string& final_path);

// Renames the complete `partial` to `final_path`, replacing what was there; throws
// RunError naming both files.
void commit_file(const std::string& partial, const std::string& final_path);

// Removes a partial file that will not be completed; a missing one is no error.
void discard_file(const std::string& partial) noexcept;

// The three steps for an output written in one go: makes the folders, calls `fill` with
// the partial path, commits it; when `fill` throws, discards the partial file.
void write_atomically(const std::string& final_path,
                      const std::function<void(const std::string& partial)>& fill);

// One writer of `final_path` at a time: an advisory lock (flock) on `final_path + ".lock"`,
// taken before the writer touches its final or partial file, given up (and the lock file
// removed) when it is destroyed. A second writer of the same path is refused with an
// InputError that names it, having touched nothing; two runs onto one --out would
// otherwise each remove or overwrite the other's partial file.
class OutputLock {
  public:
    explicit OutputLock(const std::string& final_path);
    OutputLock(OutputLock&& other) noexcept;
    OutputLock& operator=(OutputLock&&) = delete;
    OutputLock(const OutputLock&) = delete;
    ~OutputLock();

  private:
    std::string lock_file_;
    int descriptor_ = -1;
};

} // namespace granclock
