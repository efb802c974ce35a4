// The header: root attributes, /parameters and /particles, checked through the reader and,
// independently, through the HDF5 C API and h5dump.
#include "test_support.hpp"

#include <catch2/catch.hpp>
#include <hdf5.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

using namespace granclock;

namespace {

// "table.key" -> value text, straight from the scene's lines (the test scene is flat TOML).
std::map<std::string, std::string> scene_lines(const std::string& text) {
    std::map<std::string, std::string> keys;
    std::istringstream lines(text);
    std::string line, table;
    while (std::getline(lines, line)) {
        if (line.empty()) continue;
        if (line.front() == '[') {
            table = line.substr(1, line.find(']') - 1) + ".";
            continue;
        }
        const auto equals = line.find(" = ");
        keys[table + line.substr(0, equals)] = line.substr(equals + 3);
    }
    return keys;
}

herr_t collect_name(hid_t, const char* name, const H5A_info_t*, void* names) {
    static_cast<std::vector<std::string>*>(names)->push_back(name);
    return 0;
}

std::vector<std::string> attribute_names(hid_t object) {
    std::vector<std::string> names;
    hsize_t index = 0;
    H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, &index, collect_name, &names);
    return names;
}

std::string string_attribute(hid_t object, const std::string& name) {
    const hid_t attribute = H5Aopen(object, name.c_str(), H5P_DEFAULT);
    const hid_t type = H5Aget_type(attribute);
    std::string value(H5Tget_size(type), '\0');
    H5Aread(attribute, type, value.data());
    H5Tclose(type);
    H5Aclose(attribute);
    return value.substr(0, value.find('\0'));
}

double number_attribute(hid_t object, const std::string& name) {
    const hid_t attribute = H5Aopen(object, name.c_str(), H5P_DEFAULT);
    double value = 0;
    H5Aread(attribute, H5T_NATIVE_DOUBLE, &value);
    H5Aclose(attribute);
    return value;
}

bool is_string(hid_t object, const std::string& name) {
    const hid_t attribute = H5Aopen(object, name.c_str(), H5P_DEFAULT);
    const hid_t type = H5Aget_type(attribute);
    const bool string = H5Tget_class(type) == H5T_STRING;
    H5Tclose(type);
    H5Aclose(attribute);
    return string;
}

std::string write_small_run(const test::ScratchFolder& folder) {
    const std::string path = folder.file("run.h5");
    RunWriter writer = RunWriter::create(path, test::make_header());
    writer.append_counts(test::make_counts(0.5));
    writer.append_energy({0.5, 10.0, 20.0});
    writer.append_frame({0.5, 0.1, std::vector<float>(3 * 36, 1.5f)});
    writer.write_checkpoint(test::make_state(36, 0.5, 3));
    writer.write_event_stats(test::make_state(36, 0.5, 3).stats, 1.25);
    writer.finish();
    return path;
}

} // namespace

TEST_CASE("every scene key is stored under /parameters with the scene's value", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = write_small_run(folder);
    const auto expected = scene_lines(test::kAllKeysScene);

    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(file >= 0);
    const hid_t parameters = H5Gopen2(file, "parameters", H5P_DEFAULT);
    REQUIRE(parameters >= 0);
    std::vector<std::string> stored = attribute_names(parameters);
    for (const std::string& name : stored) {
        INFO(name);
        if (name == "drive.floor_speed") {
            // The scene's vb is the paper's V_b, in units of sqrt(4 g r1); the floor moves
            // at 2 vb (docs/physics.md).
            CHECK(number_attribute(parameters, name) == 2.0 * std::stod(expected.at("drive.vb")));
            continue;
        }
        REQUIRE(expected.count(name) == 1);
        const std::string& value = expected.at(name);
        if (is_string(parameters, name))
            CHECK('"' + string_attribute(parameters, name) + '"' == value);
        else
            CHECK(number_attribute(parameters, name) == std::stod(value));
    }
    // Every key of the scene is there (the name is the root's scene_name).
    for (const auto& [key, value] : expected) {
        INFO(key);
        if (key != "name") CHECK(std::find(stored.begin(), stored.end(), key) != stored.end());
    }
    CHECK(string_attribute(file, "format") == "granclock-run");
    CHECK(number_attribute(file, "format_version") == 1);
    CHECK('"' + string_attribute(file, "scene_name") + '"' == expected.at("name"));
    H5Gclose(parameters);
    H5Fclose(file);
}

TEST_CASE("the reader gives back the header that was written", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = write_small_run(folder);
    const RunHeader written = test::make_header();
    const RunReader reader(path);
    const RunHeader& read = reader.header();

    CHECK(read.program_version == written.program_version);
    CHECK(read.scene_source == written.scene_source);
    CHECK(read.scene_text == written.scene_text);
    CHECK(read.species == written.species);
    const Scene& a = read.scene;
    const Scene& b = written.scene;
    CHECK(a.name == b.name);
    CHECK(a.system.container.hole_center_y == b.system.container.hole_center_y);
    CHECK(a.system.species[kLarge].radius == b.system.species[kLarge].radius);
    CHECK(a.system.species[kLarge].count == b.system.species[kLarge].count);
    CHECK(a.system.restitution.contact_duration == b.system.restitution.contact_duration);
    CHECK(a.system.drive.kind() == DriveKind::SawTooth);
    CHECK(a.system.drive.amplitude() == b.system.drive.amplitude());
    CHECK(a.system.gravity == b.system.gravity);
    CHECK(a.initial.seed == b.initial.seed);
    CHECK(a.outputs.file == b.outputs.file);
    CHECK(a.engine.rebase_interval == b.engine.rebase_interval);
}

TEST_CASE("the particle radii follow the species", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = write_small_run(folder);
    const RunHeader header = test::make_header();

    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t dataset = H5Dopen2(file, "particles/radius", H5P_DEFAULT);
    std::vector<double> radius(header.species.size());
    REQUIRE(H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, radius.data()) >= 0);
    H5Dclose(dataset);
    H5Fclose(file);
    for (std::size_t i = 0; i < radius.size(); ++i)
        CHECK(radius[i] == (header.species[i] == kSmall ? 1.0 : 2.5));
}

TEST_CASE("h5dump reads the whole file", "[runfile]") {
    if (std::system("command -v h5dump > /dev/null 2>&1") != 0) {
        WARN("h5dump is not installed (Debian: hdf5-tools); skipped");
        return;
    }
    const test::ScratchFolder folder;
    const std::string path = write_small_run(folder);
    const std::string dump = folder.file("dump.txt");
    REQUIRE(std::system(("h5dump '" + path + "' > '" + dump + "' 2>&1").c_str()) == 0);
    std::ifstream in(dump);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(text.find("\"granclock-run\"") != std::string::npos);
    for (const char* name :
         {"counts", "energy", "frames", "checkpoint", "statistics", "parameters", "particles"})
        CHECK(text.find("GROUP \"" + std::string(name) + "\"") != std::string::npos);
    CHECK(text.find("DATASET \"positions\"") != std::string::npos);
}
