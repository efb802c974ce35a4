// The pictures committed in media/ are what the program draws today: the README's still,
// a count plot and the flow diagram, made again by their commands (bench/make-media.sh)
// into a scratch folder and compared with the committed files.
#include "cli_support.hpp"

#include "granclock/frame_check.hpp"
#include "granclock/png.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace granclock;
using namespace granclock::test;

namespace {

// Far above what another CPU's rasteriser moves in an edge (the pictures differ by a few
// antialiased pixels then), far below a picture that changed: a sphere moved, a line or
// a label redrawn (a still of the previous camera scored 16.7 dB).
constexpr double kMinPsnr = 35.0;

void check_same_picture(const std::string& made, const std::string& committed) {
    INFO(made << " against " << committed);
    const Image a = read_png(made), b = read_png(committed);
    REQUIRE(a.width == b.width);
    REQUIRE(a.height == b.height);
    const render::Comparison c = render::compare_images(a, b, render::Tolerance{});
    INFO(c.summary());
    CHECK(c.psnr >= kMinPsnr);
}

std::string media(const std::string& name) {
    return GRANCLOCK_SOURCE_DIR "/media/" + name;
}

} // namespace

TEST_CASE("the committed still and count plot are what the sample run draws today", "[media]") {
    const std::string run = in_scratch("osc.h5");
    const Result made = run_granclock("run '" GRANCLOCK_SOURCE_DIR
                                      "/scenes/osc-psi19-vb0.50.toml' --quiet --no-movie --set "
                                      "stills.folder='" +
                                      scratch().string() + "' --out '" + run + "'");
    INFO(made.err);
    REQUIRE(made.exit_code == 0);
    check_same_picture(in_scratch("osc-psi19-vb0.50_t16000.png"),
                       media("osc-psi19-vb0.50_t16000.png"));
    const std::string counts = in_scratch("counts.png");
    REQUIRE(run_granclock("plot '" + run + "' --counts '" + counts + "'").exit_code == 0);
    check_same_picture(counts, media("osc-psi19-vb0.50-counts.png"));
}

TEST_CASE("the committed flow diagram is what the flux model draws today", "[media]") {
    const std::string flow = in_scratch("flow.png");
    REQUIRE(run_granclock("plot --model '" GRANCLOCK_SOURCE_DIR
                          "/scenes/model-psi19.toml' --D 142 --flow '" +
                          flow + "'")
                .exit_code == 0);
    check_same_picture(flow, media("model-fig3-D142.png"));
}
