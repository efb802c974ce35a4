// What the program says, read as a user reads it: the progress line at a terminal of
// any width, batch means in words, counts with their nouns in the right number, and the
// count series as CSV.
#include "cli_support.hpp"

#include "granclock/runfile.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>
#include <sstream>

using namespace granclock;
using namespace granclock::test;
using Catch::Matchers::Contains;

namespace {

// The texts of the progress line's redraws: "\r", the text, "erase to the end of line".
std::vector<std::string> progress_lines(const std::string& output) {
    static const std::regex redraw("\r([^\r\n\x1b]*)\x1b\\[K");
    std::vector<std::string> lines;
    for (std::sregex_iterator it(output.begin(), output.end(), redraw), end; it != end; ++it)
        lines.push_back((*it)[1].str());
    return lines;
}

std::string model_scene() {
    return std::string(GRANCLOCK_SOURCE_DIR) + "/scenes/model-psi19.toml";
}

} // namespace

TEST_CASE("the progress line shows collisions per second in k or M and fits the terminal",
          "[cli][messages]") {
    for (const unsigned short columns : {200, 40, 12}) {
        INFO(columns << " columns");
        // Long enough (a few seconds) for several redraws, half a second apart.
        const Result r = run_on_terminal("run '" + ci_scene() +
                                             "' --set output.duration=100000 --set "
                                             "output.frame_interval=0 --out '" +
                                             in_scratch("progress.h5") + "'",
                                         columns);
        INFO(r.out);
        REQUIRE(r.exit_code == 0);
        const std::vector<std::string> lines = progress_lines(r.out);
        REQUIRE_FALSE(lines.empty());
        for (const std::string& line : lines)
            CHECK(line.size() < columns); // one column to spare: the line never wraps
        if (columns == 200)
            CHECK(std::regex_search(
                lines.back(), std::regex(R"(t = \d+ / 100000  \d+(\.\d+)? [kM] collisions/s)")));
    }
    const Result quiet =
        run_granclock("run '" + ci_scene() + "' --out '" + in_scratch("progress.h5") + "'");
    CHECK_THAT(quiet.out, !Contains("0.00 M") && Contains(" collisions/s); wrote "));
}

TEST_CASE("analyze says in words what the means' errors come from", "[cli][messages]") {
    const Result r = run_granclock("analyze '" + ci_run() + "'");
    INFO(r.out);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, !Contains("batch means: batches of"));
    // "(errors from 10 batches of 1 514 time units)", or the batches and why they give
    // no error.
    CHECK(std::regex_search(
        r.out,
        std::regex(
            R"(\((errors from|the window holds) \d[\d ]* batch(es)? of \d[\d ]* time units)")));
}

TEST_CASE("counts are printed with their noun in the right number", "[cli][messages]") {
    // D = 142: one fixed point, O, inside a stable limit cycle (docs/flux-model.md).
    const Result one = run_granclock("model fixed-points '" + model_scene() + "' --D 142");
    INFO(one.out << one.err);
    REQUIRE(one.exit_code == 0);
    CHECK_THAT(one.out, Contains("\n1 fixed point\n") && !Contains("fixed points"));
    const Result three = run_granclock("model fixed-points '" + model_scene() + "' --D 192");
    CHECK_THAT(three.out, Contains("\n3 fixed points\n"));
}

TEST_CASE("model scan over D names D once a line", "[cli][messages]") {
    const Result r = run_granclock("model scan '" + model_scene() + "' --scan D=130:131:1");
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("D = 130 ") && Contains("D = 131 "));
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);)
        if (line.starts_with("D = 13")) CHECK(line.find("D =", 1) == std::string::npos);
}

TEST_CASE("export --counts writes the count series as CSV, under a temporary name first",
          "[cli][messages]") {
    const std::string csv = in_scratch("export/counts.csv");
    const Result r = run_granclock("export '" + ci_run() + "' --counts '" + csv + "'");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const std::vector<Counts> counts = RunReader(ci_run()).counts();
    CHECK_THAT(r.out,
               Contains("wrote " + csv + " (" + std::to_string(counts.size()) + " count samples)"));
    CHECK_FALSE(std::filesystem::exists(csv + ".partial"));
    std::istringstream text(read_file(csv));
    std::string line;
    std::getline(text, line);
    CHECK(line == "time,small_left,small_right,large_left,large_right");
    std::size_t rows = 0;
    std::string last_line;
    for (; std::getline(text, line); ++rows) {
        last_line = line;
        REQUIRE(rows < counts.size());
        const Counts& c = counts[rows];
        char expected[128];
        std::snprintf(expected, sizeof expected, "%.17g,%d,%d,%d,%d", c.time, c.left[kSmall],
                      c.right[kSmall], c.left[kLarge], c.right[kLarge]);
        CHECK(line == expected);
    }
    CHECK(rows == counts.size());
    // Each line reads back as numbers that add up to the run's 100 spheres.
    std::istringstream last(last_line);
    double time = 0;
    int n[4] = {};
    char comma = 0;
    last >> time >> comma >> n[0] >> comma >> n[1] >> comma >> n[2] >> comma >> n[3];
    CHECK(time == Approx(200));
    CHECK(n[0] + n[1] + n[2] + n[3] == 100);
    CHECK(run_granclock("export '" + ci_run() + "' --counts '" + in_scratch("c.txt") + "'")
              .exit_code == 2);
}

TEST_CASE("granclock keys prints the scene schema's table and the other parts' tables",
          "[cli][schema]") {
    const Result r = run_granclock("keys");
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("| key | default | allowed | meaning |") &&
                          Contains("| `container.hole_center_y` | container.depth / 2 |") &&
                          Contains("| `drive.vb` | 0.72 | [0, 100] (zero-amplitude)") &&
                          Contains("[camera]: docs/rendering.md") &&
                          Contains("[model]: docs/flux-model.md"));
}
