// The model's files (HDF5, CSV) read back, and the [model] table of a scene.
#include "granclock/flux_io.hpp"
#include "granclock/scene.hpp"

#include "scratch_folder.hpp"

#include <catch2/catch.hpp>

#include <hdf5.h>

#include <filesystem>
#include <fstream>

using namespace granclock;
using namespace granclock::flux;

namespace {

std::vector<double> read_dataset(hid_t file, const std::string& name) {
    const hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
    REQUIRE(set >= 0);
    const hid_t space = H5Dget_space(set);
    std::vector<double> data(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
    H5Sclose(space);
    H5Dclose(set);
    return data;
}

double read_attribute(hid_t file, const std::string& object, const std::string& name) {
    double value = 0;
    const hid_t attr =
        H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(attr >= 0);
    H5Aread(attr, H5T_NATIVE_DOUBLE, &value);
    H5Aclose(attr);
    return value;
}

AttractorRun short_run(const FluxModel& model) {
    AttractorOptions o;
    o.integration.duration = 500;
    o.max_duration = 500;
    return find_attractor(model, {0.6, 0.5}, o);
}

} // namespace

TEST_CASE("the time series reads back from HDF5 with its parameters", "[flux]") {
    const FluxModel model(parameters_of(System{}, 144.0));
    const AttractorRun run = short_run(model);
    const test::ScratchFolder folder("flux");
    const std::string path = folder.file("series.h5");
    write_time_series(path, model, run);
    CHECK_FALSE(std::filesystem::exists(path + ".partial"));
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(file >= 0);
    const auto time = read_dataset(file, "/model/time");
    const auto n1l = read_dataset(file, "/model/n1l");
    const auto n1r = read_dataset(file, "/model/n1r");
    REQUIRE(time.size() == run.trajectory.time.size());
    CHECK(time.back() == Approx(500));
    CHECK(n1l.front() == Approx(0.6));
    for (std::size_t k = 0; k < n1l.size(); ++k)
        CHECK(n1l[k] + n1r[k] == Approx(1));
    CHECK(read_attribute(file, "/model", "D") == Approx(144));
    CHECK(read_attribute(file, "/model", "K") == Approx(model.K()));
    H5Fclose(file);
}

TEST_CASE("the time series as CSV has a header and one row per sample", "[flux]") {
    const FluxModel model(parameters_of(System{}, 144.0));
    const AttractorRun run = short_run(model);
    const test::ScratchFolder folder("flux");
    const std::string path = folder.file("series.csv");
    write_time_series(path, model, run);
    std::ifstream in(path);
    std::string line;
    std::size_t rows = 0;
    bool header = false;
    while (std::getline(in, line)) {
        if (line.starts_with('#')) continue;
        if (line == "time,n1l,n1r,n2l,n2r")
            header = true;
        else
            ++rows;
    }
    CHECK(header);
    CHECK(rows == run.trajectory.time.size());
}

TEST_CASE("the flow diagram: field, nullclines through the fixed points", "[flux]") {
    const FluxModel model(parameters_of(System{}, 148.0));
    ModelSettings s;
    s.attractor.integration.duration = 300;
    const FlowDiagram f = flow_diagram(model, s);
    REQUIRE(f.axis.size() == 21);
    // Both nullclines pass through every fixed point (in the n1r-n2r plane).
    for (const FixedPoint& fp : f.fixed_points)
        for (const auto* line : {&f.small_nullcline, &f.large_nullcline}) {
            double nearest = 1;
            for (const State& p : *line)
                nearest = std::min(nearest, std::hypot(p[0] - (1 - fp.n[0]), p[1] - (1 - fp.n[1])));
            CHECK(nearest < 5e-3);
        }
    // The field agrees with the rates: at (n1r, n2r) = (1, 0), all small ones are right.
    CHECK(f.dn1l_dt[0].back() > 0);
    const test::ScratchFolder folder("flux");
    const std::string path = folder.file("flow.h5");
    write_flow_diagram(path, model, f);
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(file >= 0);
    CHECK(read_dataset(file, "/flow/dn1l_dt").size() == 21 * 21);
    CHECK(read_dataset(file, "/flow/small_nullcline/n1r").size() == f.small_nullcline.size());
    CHECK(read_dataset(file, "/flow/trajectories/0/n2r").size() == f.trajectories[0].n.size());
    H5Fclose(file);
}

TEST_CASE("the [model] table is read and unknown model keys are refused", "[flux]") {
    const std::string scene = "[model]\nduration = 500.0\nmethod = \"stiff\"\n";
    SceneReader reader(scene, "test.toml");
    read_scene(reader);
    const ModelSettings s = read_model_settings(reader);
    reader.finish();
    CHECK(s.attractor.integration.duration == 500);
    CHECK(s.attractor.integration.method == Method::Stiff);
    SceneReader bad("[model]\nduraton = 5.0\n", "bad.toml");
    read_scene(bad);
    read_model_settings(bad);
    CHECK_THROWS_WITH(bad.finish(), Catch::Contains("duraton"));
    SceneReader wrong("[model]\nmethod = \"euler\"\n", "wrong.toml");
    read_scene(wrong);
    CHECK_THROWS_AS(read_model_settings(wrong), InputError);
}
