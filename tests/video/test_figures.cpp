// granclock_figures on its own, without the program's command line: the conversions of
// the simulator's and the model's data into the plots' inputs, the nullclines chained,
// and the figures of a count series, of a scene's flux model and of a sweep's results
// written as PNG files.
#include "granclock/errors.hpp"
#include "granclock/figures.hpp"
#include "granclock/png.hpp"
#include "granclock/sweep_figures.hpp"

#include "granclock/model_scene.hpp"
#include "scratch_folder.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

using namespace granclock;

namespace {

const std::string kModelScene = std::string(GRANCLOCK_SOURCE_DIR) + "/scenes/fig5-point.toml";

// A scene read for the model, as the program reads one.
flux::ModelScene model_scene(const std::string& file) {
    return flux::load_model_scene(file, {}, {}, {});
}

// A PNG of `path` of `width_pt` points at 300 dpi.
void check_png(const std::string& path, double width_pt) {
    INFO(path);
    const Image image = read_png(path);
    CHECK(image.width == int(width_pt * 300.0 / 72.0 + 0.5));
}

// An oscillating count series of 101 samples over [0, 100] (100 small, 10 large spheres).
CountSeries oscillation() {
    std::vector<Counts> counts;
    for (int k = 0; k <= 100; ++k) {
        Counts c;
        c.time = k;
        c.left = {50 + int(std::lround(40 * std::sin(k / 8.0))), 5};
        c.right = {100 - c.left[0], 5};
        counts.push_back(c);
    }
    return count_series(counts);
}

// A results file of a sweep over `axes` (a sweep file's [axes] lines) with one replica per
// grid point, each an OSC of period 5000 + 1000 * its grid point.
std::string results_of(const test::ScratchFolder& scratch, const std::string& axes) {
    const std::string file = scratch.file("sweep.toml");
    std::ofstream(file) << "scene = \"" << kModelScene << "\"\nfolder = \"" << scratch.file("sweep")
                        << "\"\n[axes]\n"
                        << axes << "\n[replicas]\n\"initial.seed\" = [1]\n";
    const Sweep sweep = read_sweep(file);
    std::vector<PointResult> results;
    for (const SweepPoint& point : sweep.points) {
        PointResult r;
        r.index = point.index;
        r.name = point.name;
        r.ok = true;
        r.summary.state = "OSC";
        r.summary.period = 5000 + 1000 * point.cell;
        results.push_back(r);
    }
    write_results_table(sweep, results);
    return sweep.folder + "/results.h5";
}

} // namespace

TEST_CASE("counts become fractions, the model's left fractions their complements too",
          "[figures]") {
    Counts c;
    c.time = 5;
    c.left = {30, 2};
    c.right = {70, 8};
    const CountSeries run = count_series(std::vector<Counts>{c});
    REQUIRE(run.size() == 1);
    CHECK(run.n[kN1Left][0] == Approx(0.3));
    CHECK(run.n[kN2Right][0] == Approx(0.8));
    flux::Trajectory model;
    model.time = {0, 1};
    model.n = {{0.25, 0.5}, {0.75, 0.125}};
    const CountSeries fractions = count_series(model);
    CHECK(fractions.time == std::vector<double>{0, 1});
    CHECK(fractions.n[kN1Right] == std::vector<double>{0.75, 0.25});
    CHECK(fractions.n[kN2Left] == std::vector<double>{0.5, 0.125});
}

TEST_CASE("a nullcline's scattered points chain into one line per branch", "[figures]") {
    // Two branches, their points out of order: y = 0.1 and y = 0.9, x from 0 to 0.4.
    const std::vector<flux::State> points{{0.2, 0.1}, {0.0, 0.9}, {0.4, 0.1}, {0.2, 0.9},
                                          {0.0, 0.1}, {0.4, 0.9}, {0.3, 0.1}};
    const std::vector<Polyline> lines = chain_points(points, 0.25);
    REQUIRE(lines.size() == 2);
    for (const Polyline& line : lines) {
        CHECK((line.size() == 4 || line.size() == 3));
        for (std::size_t k = 1; k < line.size(); ++k) {
            CHECK(line[k].y == line[0].y);                             // one branch each
            CHECK(std::abs(line[k].x - line[k - 1].x) <= 0.2 + 1e-12); // neighbours in order
        }
    }
    CHECK(chain_points({{0.5, 0.5}}, 0.25).empty()); // a point alone is no line
}

TEST_CASE("the flow diagram in the n_1r - n_2r plane, fixed points labelled as the paper does",
          "[figures]") {
    flux::FlowDiagram f;
    f.axis = {0.25, 0.75};
    f.dn1l_dt = {{1, 2}, {3, 4}};
    f.dn2r_dt = {{5, 6}, {7, 8}};
    f.trajectories.push_back({{0, 1}, {{0.25, 0.5}, {0.5, 0.5}}, {}, 0});
    f.fixed_points = {{{0.5, 0.5}, {}, flux::Stability::UnstableFocus},
                      {{0.2, 0.9}, {}, flux::Stability::StableNode},
                      {{0.8, 0.1}, {}, flux::Stability::StableNode}};
    const FlowPlot plot = flow_plot_of(f, 401);
    REQUIRE(plot.field.size() == 4);
    CHECK(plot.field[1].at.x == 0.75); // (n_1r index 1, n_2r index 0)
    CHECK(plot.field[1].at.y == 0.25);
    CHECK(plot.field[1].towards.x == -2); // dn_1r/dt = -dn_1l/dt
    CHECK(plot.field[1].towards.y == 6);
    REQUIRE(plot.trajectories.size() == 1);
    CHECK(plot.trajectories[0][0].x == 0.75);
    CHECK(plot.trajectories[0][0].y == 0.5);
    REQUIRE(plot.fixed_points.size() == 3);
    CHECK(plot.fixed_points[0].label == "O");
    CHECK_FALSE(plot.fixed_points[0].stable);
    CHECK(plot.fixed_points[1].label == "A");
    CHECK(plot.fixed_points[2].label == "B");
    CHECK(plot.fixed_points[2].at.x == Approx(0.2));
    CHECK(plot.fixed_points[2].stable);
}

TEST_CASE("a count series' figures: counts and orbit inside the window, as PNG", "[figures]") {
    const test::ScratchFolder scratch("figures-series");
    SeriesFigures request;
    request.counts = scratch.file("counts.png");
    request.orbit = scratch.file("orbit.png");
    request.from = 10;
    request.to = 60;
    const auto written = save_series_figures(request, oscillation(), "a run", 0.02);
    REQUIRE(written.size() == 2);
    CHECK(written[0].path == request.counts);
    CHECK(written[0].holds == "51 samples");
    CHECK(written[1].holds.empty());
    check_png(request.counts, FigureSize{}.width_pt);
    check_png(request.orbit, 252);
    request.from = 60.5;
    request.to = 61;
    CHECK_THROWS_WITH(save_series_figures(request, oscillation(), "a run", 0.02),
                      Catch::Contains("fewer than two samples"));
    request.to = 50;
    CHECK_THROWS_WITH(save_series_figures(request, oscillation(), "a run", 0.02),
                      Catch::Contains("--to must be later than --from"));
}

TEST_CASE("a scene's flux model: its flow diagram, its counts, and Fig. 2 whole", "[figures]") {
    const test::ScratchFolder scratch("figures-model");
    const flux::ModelScene model = model_scene(kModelScene);
    SeriesFigures request;
    request.counts = scratch.file("model-counts.png");
    const auto written = save_model_figures(model, scratch.file("flow.png"), request);
    REQUIRE(written.size() == 2);
    CHECK_THAT(written[0].holds,
               Catch::EndsWith(" fixed point") || Catch::EndsWith(" fixed points"));
    check_png(scratch.file("flow.png"), 252);
    check_png(request.counts, FigureSize{}.width_pt);
    request.counts = scratch.file("fig2.png");
    const WrittenFigure fig2 = save_counts_with_model(request, oscillation(), "a run", model);
    CHECK(fig2.holds == "101 samples and the flux model");
    check_png(request.counts, 360);
}

TEST_CASE("a sweep's figure: a line of states over one axis, Fig. 5 over phi2 and V_b",
          "[figures]") {
    const test::ScratchFolder scratch("figures-sweep");
    int models_read = 0;
    const ModelReader read_model = [&](const std::string& scene) {
        ++models_read;
        CHECK(scene == kModelScene); // the sweep's base scene
        return model_scene(scene);
    };
    const std::string line = results_of(scratch, "\"drive.vb\" = [0.4, 0.5]");
    const WrittenFigure drawn =
        save_sweep_figure(scratch.file("line.png"), line, "", std::nullopt, read_model);
    CHECK(drawn.path == scratch.file("line.png"));
    check_png(drawn.path, 612);
    CHECK(models_read == 0); // one axis: no model to draw
    CHECK_THROWS_WITH(
        save_sweep_figure(scratch.file("no.png"), line, kModelScene, std::nullopt, read_model),
        Catch::Contains("sweeps one axis"));
    const std::string plane =
        results_of(scratch, "phi2 = [0.2, 0.225]\n\"drive.vb\" = [0.45, 0.5]");
    const PhaseFigure figure = phase_figure_of(plane, "", read_model);
    CHECK(models_read == 1);
    CHECK(figure.simulation.marks.size() == 4);
    CHECK(figure.simulation_period.curves.size() == 2); // one per phi2
    CHECK_FALSE(figure.model.marks.empty());
    save_sweep_figure(scratch.file("fig5.png"), plane, "", FigureSize{400, 300}, read_model);
    check_png(scratch.file("fig5.png"), 400);
}
