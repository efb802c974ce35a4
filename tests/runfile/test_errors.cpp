// Files that are not run files, and what is said about them.
#include "test_support.hpp"

#include <catch2/catch.hpp>
#include <hdf5.h>

#include <fstream>

using namespace granclock;
using Catch::Matchers::Contains;

TEST_CASE("a missing run file is an input error naming it", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("absent.h5");
    const std::string printed = test::captured_stderr([&] {
        CHECK_THROWS_WITH(RunReader(path), Contains(path) && Contains("no such run file"));
        CHECK_THROWS_AS(RunReader(path), InputError);
        CHECK_THROWS_AS(RunWriter::resume(path), InputError);
    });
    CHECK(printed.empty());
}

TEST_CASE("an HDF5 file that is not a run is an input error naming it", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("other.h5");
    H5Fclose(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    const std::string printed = test::captured_stderr([&] {
        CHECK_THROWS_WITH(RunReader(path), Contains(path) && Contains("format attribute missing"));
        CHECK_THROWS_AS(RunReader(path), InputError);
    });
    // HDF5's own error stack is not printed.
    CHECK(printed.empty());
}

TEST_CASE("a file that is not HDF5 at all is an input error naming it", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("text.h5");
    std::ofstream(path) << "name = \"a scene, not a run\"\n";
    const std::string printed = test::captured_stderr([&] {
        CHECK_THROWS_WITH(RunReader(path), Contains(path) && Contains("not a granclock run"));
        CHECK_THROWS_AS(RunReader(path), InputError);
    });
    CHECK(printed.empty());
}

TEST_CASE("resuming a run without a checkpoint is refused", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("run.h5");
    {
        RunWriter writer = RunWriter::create(path, test::make_header());
        writer.append_counts({1.0, {1, 2}, {3, 4}});
    }
    CHECK_THROWS_WITH(RunWriter::resume(path),
                      Contains(path) && Contains("no checkpoint to resume from"));
    CHECK_THROWS_AS(RunWriter::resume(path), InputError);
}

TEST_CASE("mismatched sizes are run errors naming the file", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("run.h5");
    RunWriter writer = RunWriter::create(path, test::make_header());
    CHECK_THROWS_WITH(writer.append_frame({0.0, 0.0, std::vector<float>(5)}),
                      Contains(path) && Contains("/frames/positions"));
    CHECK_THROWS_AS(writer.write_checkpoint(test::make_state(3, 0.0, 1)), RunError);
    RunHeader wrong = test::make_header();
    wrong.species.pop_back();
    CHECK_THROWS_AS(RunWriter::create(folder.file("wrong.h5"), wrong), RunError);
    CHECK_FALSE(std::filesystem::exists(folder.file("wrong.h5.partial")));
}
