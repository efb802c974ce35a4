// Exports read by other tools' readers: the H5MD layout field by field through the HDF5 C
// API, extended XYZ through ASE and XDMF through an XML parser (check_exports.py), each
// against the run file itself.
#include "granclock/export.hpp"
#include "granclock/run.hpp"
#include "granclock/scene.hpp"
#include "granclock/scene_keys.hpp"

#include "scratch_folder.hpp"

#include <hdf5.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace granclock;

namespace {

// The tests' scratch folder, with the exports/ folder they write into.
struct Scratch : test::ScratchFolder {
    Scratch() : ScratchFolder("export") { std::filesystem::create_directories(path() / "exports"); }
};

// A short run of 35 spheres with frames every 5 time units.
std::string make_run(const Scratch& scratch) {
    SceneReader reader(default_scene_text(), "<embedded>",
                       {"small.count=30", "large.count=5", "output.duration=40",
                        "output.frame_interval=5", "engine.rebase_interval=20"});
    RunHeader header;
    header.scene = read_scene(reader);
    reader.finish();
    header.scene_text = resolved_scene_text(reader, header.scene);
    header.program_version = "test";
    const std::string path = scratch.file("run.h5");
    Run run = Run::create(header, path);
    REQUIRE(run.execute([] { return false; }, {}).kind == RunOutcome::Kind::Finished);
    return path;
}

// check_exports.py KIND RUN FILE, by the system's Python with h5py and ASE.
int python_check(const std::string& kind, const std::string& run, const std::string& file) {
    const std::string command = "/usr/bin/python3 '" GRANCLOCK_SOURCE_DIR
                                "/tests/export/check_exports.py' " +
                                kind + " '" + run + "' '" + file + "'";
    return std::system(command.c_str());
}

template <class T>
std::vector<T> read_dataset(hid_t file, const char* path, hid_t type, std::size_t count) {
    std::vector<T> values(count);
    const hid_t set = H5Dopen2(file, path, H5P_DEFAULT);
    REQUIRE(set >= 0);
    CHECK(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0);
    H5Dclose(set);
    return values;
}

std::string string_attribute(hid_t file, const char* object, const char* name) {
    const hid_t attribute = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(attribute >= 0);
    const hid_t type = H5Aget_type(attribute);
    std::string value(H5Tget_size(type), '\0');
    H5Aread(attribute, type, value.data());
    H5Tclose(type);
    H5Aclose(attribute);
    return value.substr(0, value.find('\0'));
}

} // namespace

TEST_CASE("the H5MD export holds the frames where the H5MD layout puts them", "[export]") {
    const Scratch scratch;
    const RunReader run(make_run(scratch));
    const std::string path = scratch.file("exports/run.h5md");
    write_h5md(run, path);
    const std::size_t n = run.header().species.size(), frames = run.frame_count();
    REQUIRE(frames == 9);
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(file >= 0);

    std::int32_t version[2] = {0, 0};
    const hid_t version_attribute =
        H5Aopen_by_name(file, "h5md", "version", H5P_DEFAULT, H5P_DEFAULT);
    H5Aread(version_attribute, H5T_NATIVE_INT32, version);
    H5Aclose(version_attribute);
    CHECK(version[0] == 1);
    CHECK(version[1] == 1);
    CHECK(string_attribute(file, "h5md/creator", "name") == "granclock");
    CHECK(string_attribute(file, "h5md/author", "name") == "granclock");

    const Container& box = run.header().scene.system.container;
    CHECK(read_dataset<double>(file, "particles/all/box/edges", H5T_NATIVE_DOUBLE, 3) ==
          std::vector<double>{box.length(), box.depth, box.height});
    const auto step =
        read_dataset<std::int64_t>(file, "particles/all/position/step", H5T_NATIVE_INT64, frames);
    const auto time =
        read_dataset<double>(file, "particles/all/position/time", H5T_NATIVE_DOUBLE, frames);
    const auto value =
        read_dataset<float>(file, "particles/all/position/value", H5T_NATIVE_FLOAT, frames * n * 3);
    CHECK(time == run.frame_times());
    for (std::size_t k = 0; k < frames; ++k) {
        CHECK(step[k] == static_cast<std::int64_t>(k));
        const std::vector<float> stored(value.begin() + k * n * 3, value.begin() + (k + 1) * n * 3);
        CHECK(stored == run.frame(k).positions);
    }
    CHECK(read_dataset<std::uint8_t>(file, "particles/all/species", H5T_NATIVE_UINT8, n) ==
          run.header().species);
    const auto radius = read_dataset<double>(file, "particles/all/radius", H5T_NATIVE_DOUBLE, n);
    for (std::size_t i = 0; i < n; ++i)
        CHECK(radius[i] == run.header().scene.system.species[run.header().species[i]].radius);
    H5Fclose(file);
}

TEST_CASE("ASE reads the extended XYZ export as the run's frames", "[export]") {
    const Scratch scratch;
    const std::string run_path = make_run(scratch);
    const std::string xyz = scratch.file("exports/run.xyz");
    write_extended_xyz(RunReader(run_path), xyz);
    CHECK(python_check("xyz", run_path, xyz) == 0);
    // The check can fail: one coordinate changed is found.
    std::ifstream in(xyz);
    std::stringstream text;
    text << in.rdbuf();
    std::string changed = text.str();
    const auto third_line = changed.find('\n', changed.find('\n') + 1) + 1;
    char& digit = changed[changed.find(' ', third_line) + 1]; // the first sphere's x
    digit = digit == '9' ? '1' : '9';
    std::ofstream(xyz) << changed;
    CHECK(python_check("xyz", run_path, xyz) != 0);
}

TEST_CASE("the XDMF export's data file holds every frame and the container's lines", "[export]") {
    const Scratch scratch;
    const std::string run_path = make_run(scratch);
    const std::string xdmf = scratch.file("exports/run.xdmf");
    write_xdmf(RunReader(run_path), xdmf);
    CHECK(std::filesystem::exists(xdmf_data_path(xdmf)));
    CHECK(python_check("xdmf", run_path, xdmf) == 0);
    // Moved away from its data file, its names no longer lead there.
    const std::string moved = scratch.file("run.xdmf");
    std::filesystem::copy_file(xdmf, moved);
    CHECK(python_check("xdmf", run_path, moved) != 0);
}
