// Faults: bad input refused before any work, runs gone wrong stopped with their cause,
// a full disk or a file size limit met at a complete checkpoint that resumes exactly.
#include "cli_support.hpp"

#include "granclock/runfile.hpp"

#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

using namespace granclock;
using namespace granclock::test;

namespace {

void require_one_line(const Result& r, int exit_code, const std::vector<std::string>& named) {
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == exit_code);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    for (const std::string& word : named)
        CHECK(r.err.find(word) != std::string::npos);
}

std::string run_ci(const std::string& sets, const std::string& out) {
    return "run '" + ci_scene() + "' --quiet " + sets + " --out '" + out + "'";
}

// The counts and last state of two run files are the same, bit for bit.
void require_same_run(const std::string& a, const std::string& b) {
    const RunReader first(a), second(b);
    const auto ca = first.counts(), cb = second.counts();
    REQUIRE(ca.size() == cb.size());
    for (std::size_t i = 0; i < ca.size(); ++i) {
        CHECK(ca[i].time == cb[i].time);
        CHECK(ca[i].left == cb[i].left);
    }
    CHECK(first.checkpoint().position == second.checkpoint().position);
    CHECK(first.checkpoint().velocity == second.checkpoint().velocity);
}

// A tmpfs of a given size at a folder of the scratch, unmounted at the end.
class SmallDisk {
  public:
    SmallDisk(const std::string& name, const std::string& size) : path_(in_scratch(name)) {
        std::filesystem::create_directories(path_);
        mounted_ = mount("tmpfs", path_.c_str(), "tmpfs", 0, ("size=" + size).c_str()) == 0;
    }
    ~SmallDisk() {
        if (mounted_) umount(path_.c_str());
    }
    bool mounted() const { return mounted_; }
    void resize(const std::string& size) const {
        REQUIRE(mount("tmpfs", path_.c_str(), "tmpfs", MS_REMOUNT, ("size=" + size).c_str()) == 0);
    }
    std::string file(const std::string& name) const { return path_ + "/" + name; }

  private:
    std::string path_;
    bool mounted_ = false;
};

const std::string kLongRun = "--set output.duration=5000";
const std::string kNoDiskCheck = "--set limits.check_disk_space=false";

} // namespace

TEST_CASE("bad input is refused before any work, with one line naming what is wrong", "[cli]") {
    const std::string run = ci_run();
    const std::string out = in_scratch("refused.h5");
    std::filesystem::create_directories(in_scratch("a-folder"));
    const std::string fifo = in_scratch("a-fifo");
    REQUIRE(mkfifo(fifo.c_str(), 0600) == 0); // read, it would block until a writer came
    // Copies, so that an output that did overwrite its input harms no other test.
    const std::string scene = in_scratch("own-scene.toml"), own_run = in_scratch("own-run.h5");
    std::filesystem::copy_file(ci_scene(), scene);
    std::filesystem::copy_file(run, own_run);
    const std::string scene_bytes = read_file(scene), run_bytes = read_file(own_run);
    struct Case {
        std::string args;
        std::vector<std::string> named;
    };
    const std::vector<Case> cases = {
        {"run '" + scratch().string() + "'", {"is a folder"}},
        {"run /dev/zero", {"/dev/zero", "not a regular file"}},
        {"run '" + fifo + "'", {"a-fifo", "not a regular file"}},
        {"analyze '" + fifo + "'", {"a-fifo", "not a regular file"}},
        {"sweep '" + fifo + "'", {"a-fifo", "not a regular file"}},
        {run_ci("--set 'name=\"../escape\"'", out), {"name", "../escape"}},
        {run_ci("--set 'name=\"\"'", out), {"name", "letters, digits"}},
        {run_ci("--set collisions.particle_restitution=0", out),
         {"particle_restitution", "(0, 1]"}},
        {run_ci("--set collisions.wall_restitution=0", out), {"wall_restitution", "(0, 1]"}},
        {run_ci("--set output.duration=1e300", out), {"output.duration", "1e+300"}},
        {run_ci("--set output.frame_interval=1e-9", out), {"limits.check_disk_space", "TiB"}},
        {run_ci("--set limits.energy_growth=0.5", out), {"limits.energy_growth"}},
        {run_ci("--set limits.max_wall_hours=0", out), {"limits.max_wall_hours"}},
        {run_ci("--set 'stills.times=[10, 500]'", out), {"stills.times", "after the run's end"}},
        {run_ci("", in_scratch("a-folder")), {"a-folder", "is a folder"}},
        {"render '" + run + "' --still t=nan --out x.png", {"t=nan", "span t = 0 to 200"}},
        {"render '" + run + "' --still t=1e6 --out x.png", {"t=1e+06", "span"}},
        {"render '" + run + "' --still t=10 --out x.pdf", {"x.pdf", ".png"}},
        {"render '" + run + "' --still t=10 --out x.jpg", {"x.jpg", ".png"}},
        {"render '" + run + "' --strip 0 --out x.png", {"--strip", "1 to 26"}},
        {"check-frame '" + run + "' --frame 1 --reference x.png --tolerance 300",
         {"--tolerance", "0 to 254"}},
        {"check-frame '" + run + "' --frame 1 --reference x.png --tolerance -1",
         {"--tolerance", "0 to 254"}},
        {"model field '" + ci_scene() + "' --out x.csv", {"x.csv", ".h5"}},
        {"rnu", {"rnu", "--help"}},
        // NaN passed CLI11's Range checks, as every comparison with it is false.
        {"analyze '" + run + "' --transient nan", {"--transient", "nan", "finite number"}},
        {"check-frame '" + run + "' --frame 1 --reference x.png --min-psnr nan",
         {"--min-psnr", "finite number"}},
        {"plot '" + run + "' --counts x.png --from nan", {"--from", "finite number"}},
        // An empty path was taken as no flag (the default scene ran); a line break cut a
        // scene key short, or added a line to the job script; a side past INT_MAX wrapped.
        {"run --out ''", {"--out", "empty value"}},
        {"run --resume ''", {"--resume", "empty value"}},
        {"run --set \"$(printf 'drive.vb=0.5\\nsmall.count=3')\"", {"--set", "line break"}},
        {"sweep '" + std::string(GRANCLOCK_SOURCE_DIR) +
             "/scenes/ci-sweep.toml' --slurm --dry-run --sbatch-option=\"$(printf -- "
             "'--x\\n#SBATCH --y')\"",
         {"--sbatch-option", "line break"}},
        {"render '" + run + "' --still t=10 --size 4294967360x48 --out x.png",
         {"--size", "4294967360x48", "1 to 100000"}},
        {"render '" + run + "' --still t=10 --samples 0 --out x.png", {"--samples", "1,2,4,8,16"}},
        // Values with which a run makes no progress (each hung before).
        {run_ci("--set drive.kind=saw-tooth --set drive.amplitude=1e-300", out),
         {"drive.amplitude", ">= 1e-08", "zero-amplitude"}},
        {run_ci("--set drive.kind=sinusoidal --set drive.amplitude=1e-9", out),
         {"drive.amplitude", ">= 0.001"}},
        {run_ci("--set small.radius=1e-5", out), {"small.radius", ">= 0.001"}},
        {run_ci("--set gravity=1e9", out), {"gravity", "(0, 10000]"}},
        {run_ci("--set container.height=1e300", out), {"container.height", "1e+06"}},
        {run_ci("--set engine.rebase_interval=1e6", out),
         {"engine.rebase_interval", "[0.01, 1000]"}},
        {run_ci("--set engine.rebase_interval=1e-300", out), {"engine.rebase_interval"}},
        {run_ci("--set output.count_interval=1e-300 " + kNoDiskCheck, out),
         {"output.count_interval", "pile up"}},
        {run_ci("--set output.checkpoint_interval=1e-300", out),
         {"output.checkpoint_interval", "round-off"}},
        // Outputs onto inputs, by identity: the same file through another spelling too.
        {"run '" + scene + "' --quiet --out '" + scene + "'", {"--out", "overwrite the scene"}},
        {"export '" + own_run + "' --h5md '" + scratch().string() + "/./own-run.h5'",
         {"--h5md", "overwrite the run file"}},
        {"plot '" + own_run + "' --counts '" + own_run + "'", {"--counts", "overwrite"}},
        {"plot '" + own_run + "' --counts x.png --orbit ./x.png", {"--orbit", "the same file"}},
        // Keys and words taken before and ignored, or worse.
        {"render '" + run + "' --still t=10 --out x.png --set small.radius=3",
         {"small.radius", "not a key the renderer reads"}},
        {"render '" + run + "' --still t=10 --out x.png --set colours.smal=1", {"colours.smal"}},
        {"render '" + run + "' --still t=10 --out x.png --set movie.fps=10",
         {"movie.fps", "does nothing for a still"}},
        {"check-frame '" + run + "' --frame 1 --reference x.png --set large.count=3",
         {"large.count", "not a key the renderer reads"}},
        {"run --set 'small={radius=1}'", {"small", "one at a time"}},
        {"-- run", {"\"--\"", "no subcommand"}},
        {"sweep '" + std::string(GRANCLOCK_SOURCE_DIR) +
             "/scenes/ci-sweep.toml' --status --point 0",
         {"--point", "--status"}},
        {"sweep '" + std::string(GRANCLOCK_SOURCE_DIR) + "/scenes/ci-sweep.toml' --partition x",
         {"--partition", "--slurm"}},
        // Flags that did nothing in their combination, silently.
        {"run --resume '" + run + "' --out x.h5", {"--out", "--resume"}},
        {"run --codec ffv1", {"--codec", "--movie"}},
        {"run --until 500", {"--until", "--resume"}},
        {"run --resume '" + run + "' --until 100", {"output.duration", "must be longer"}},
    };
    for (const Case& c : cases) {
        INFO(c.args);
        require_one_line(run_granclock(c.args), 2, c.named);
    }
    CHECK_FALSE(std::filesystem::exists(out));
    CHECK_FALSE(std::filesystem::exists(out + ".partial"));
    CHECK(read_file(scene) == scene_bytes);
    CHECK(read_file(own_run) == run_bytes);
}

TEST_CASE("a runaway energy stops the run with its cause, not as a collapse", "[cli]") {
    const std::string out = in_scratch("runaway.h5");
    const Result r = run_granclock(run_ci("--set collisions.particle_restitution=1 --set "
                                          "collisions.wall_restitution=1 --set "
                                          "limits.energy_growth=10 --set output.duration=3000",
                                          out));
    require_one_line(r, 1, {"runaway", "restitution 1", "limits.energy_growth", "--resume"});
    CHECK(r.err.find("collapse") == std::string::npos);
    CHECK(RunReader(out).has_checkpoint());
}

TEST_CASE("a run that would take too long is stopped early, saying so", "[cli]") {
    const Result r =
        run_granclock(run_ci("--set output.duration=1e11 --set output.count_interval=0 --set "
                             "output.frame_interval=0 --set output.energy_interval=0 --set "
                             "limits.max_wall_hours=0.0001",
                             in_scratch("long.h5")));
    require_one_line(r, 1, {"would take about", "limits.max_wall_hours"});
}

TEST_CASE("a file size limit stops the run at a complete checkpoint that resumes exactly",
          "[cli]") {
    const std::string whole = in_scratch("limit-whole.h5");
    REQUIRE(run_granclock(run_ci(kLongRun, whole)).exit_code == 0);
    // 1000 blocks: 500 KiB (or 1000 KiB): room for the first checkpoints, not the run.
    const std::string limited = "trap '' XFSZ; ulimit -f 1000; ";
    const std::string cut = in_scratch("limit-cut.h5");
    require_one_line(run_granclock(run_ci(kLongRun, cut), limited), 2,
                     {"file size limit", "limits.check_disk_space"});
    require_one_line(run_granclock(run_ci(kLongRun + " " + kNoDiskCheck, cut), limited), 1,
                     {"file size limit", "the checkpoint at t =", "--resume"});
    REQUIRE(std::filesystem::exists(cut + ".partial"));
    // Resumed by the name of the partial file it left: the finished file is the run's own.
    const Result resumed = run_granclock("run --quiet --resume '" + cut + ".partial'");
    INFO(resumed.err);
    REQUIRE(resumed.exit_code == 0);
    CHECK_FALSE(std::filesystem::exists(cut + ".partial"));
    require_same_run(whole, cut);
}

TEST_CASE("a full disk stops the run at a complete checkpoint, and none leaves nothing", "[cli]") {
    const SmallDisk disk("disk", "512k");
    if (!disk.mounted()) {
        WARN("not run: mounting a small tmpfs needs root");
        return;
    }
    const std::string whole = in_scratch("disk-whole.h5");
    REQUIRE(run_granclock(run_ci(kLongRun, whole)).exit_code == 0);
    const std::string cut = disk.file("cut.h5");
    require_one_line(run_granclock(run_ci(kLongRun + " " + kNoDiskCheck, cut)), 1,
                     {"the disk is full", "the checkpoint at t =", "--resume"});
    disk.resize("16m");
    REQUIRE(run_granclock("run --quiet --resume '" + cut + "'").exit_code == 0);
    require_same_run(whole, cut);

    const SmallDisk tiny("tiny", "64k");
    const std::string none = tiny.file("none.h5");
    require_one_line(run_granclock(run_ci(kNoDiskCheck, none)), 1,
                     {"the disk is full", "nothing was written"});
    CHECK(std::filesystem::is_empty(tiny.file("")));
}

TEST_CASE("every writer meets a full disk with an error and leaves no file there", "[cli]") {
    const SmallDisk disk("full", "16k");
    if (!disk.mounted()) {
        WARN("not run: mounting a small tmpfs needs root");
        return;
    }
    const std::string run = ci_run();
    for (const std::string& args :
         {"model field '" + ci_scene() + "' --out '" + disk.file("field.h5") + "'",
          "export '" + run + "' --h5md '" + disk.file("frames.h5md") + "'",
          "export '" + run + "' --xyz '" + disk.file("frames.xyz") + "'",
          "plot '" + run + "' --counts '" + disk.file("counts.png") + "'"}) {
        INFO(args);
        const Result r = run_granclock(args);
        INFO(r.out << r.err);
        CHECK(r.exit_code == 1);
        CHECK(r.out.find("wrote") == std::string::npos);
        CHECK(std::filesystem::is_empty(disk.file("")));
    }
}
