// A run of a scene from start to end: its simulator, its run file and the samplers of
// its outputs, driven by run_loop(). A stop request ends the run at the next boundary of
// the rebase grid with a checkpoint there, so that --resume continues it bit for bit.
#pragma once

#include "granclock/run_loop.hpp"
#include "granclock/runfile.hpp"
#include "granclock/simulator.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace granclock {

struct RunOutcome {
    enum class Kind { Finished, Stopped, Failed };
    Kind kind = Kind::Finished;
    std::string failure;              // the RunError that ended a failed run
    double time = 0;                  // simulated time the loop reached (the end, or the stop)
    Counts counts;                    // the populations then
    double checkpoint_time = -1;      // the last checkpoint in the file; -1: none
    bool between_checkpoints = false; // stopped where it was, past the stop grace
    bool damaged = false;             // failed on a damaged file: no resume can help
    double wall_seconds = 0;          // of this session
    std::uint64_t collisions = 0;     // of this session
    std::vector<std::string> files;   // what the samplers wrote beside the run file
};

class Run {
  public:
    // A new run file for `header` (its scene, source and text set; species are filled
    // from the first state).
    static Run create(RunHeader header, const std::string& path);
    // The run stored in `path` (or `path.partial`), continued from its last checkpoint.
    // Throws InputError when there is none.
    static Run resume(const std::string& path);
    // The finished run in `path` continued to the longer `duration` (extend_run_file);
    // a continuation killed on its way goes on from its own checkpoint.
    static Run extend(const std::string& path, double duration);
    Run(Run&&) noexcept;
    Run& operator=(Run&&) noexcept;
    ~Run();

    const RunHeader& header() const;
    const std::string& path() const; // the finished file's name
    const RunLog& log() const;       // the count series, the stored part of a resumed run too
    const Simulator& simulator() const;
    bool resumed() const;

    // Pictures and other samplers beyond the run file's own, captured after those.
    void add_sampler(std::unique_ptr<Sampler> sampler);

    // After a stop request the run goes on to the next rebase boundary to save its state
    // there, for at most this much wall time (default 10 s); past it, it stops where it
    // is and keeps the file's last checkpoint (RunOutcome::between_checkpoints).
    void set_stop_grace(double seconds);

    // Runs to the scene's output.duration. The file is renamed to path() only when the
    // run finished; a stopped or failed run stays resumable in its .partial file.
    RunOutcome execute(const std::function<bool()>& stop_requested,
                       const std::function<void(const Simulator&, const RunLog&)>& on_step);

  private:
    struct Impl;
    explicit Run(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace granclock
