// The one way every output is written: under its partial name, renamed when complete.
#include "granclock/atomic_file.hpp"
#include "granclock/errors.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using namespace granclock;
using Catch::Matchers::Contains;

TEST_CASE("an output is written under its partial name and renamed", "[files]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("deep/er/out.txt");
    CHECK(partial_path(path) == path + ".partial");
    write_atomically(path, [&](const std::string& partial) {
        CHECK(partial == partial_path(path));
        std::ofstream(partial) << "complete";
        CHECK_FALSE(std::filesystem::exists(path));
    });
    CHECK_FALSE(std::filesystem::exists(partial_path(path)));
    std::string text;
    std::ifstream(path) >> text;
    CHECK(text == "complete");
}

TEST_CASE("an output that fails leaves neither file", "[files]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("out.txt");
    const auto fail = [](const std::string& partial) {
        std::ofstream(partial) << "half";
        throw RunError(partial + ": disk full");
    };
    CHECK_THROWS_WITH(write_atomically(path, fail), Contains("disk full"));
    CHECK_FALSE(std::filesystem::exists(path));
    CHECK_FALSE(std::filesystem::exists(partial_path(path)));
}

TEST_CASE("a partial file that cannot be renamed is a run error naming both", "[files]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("out.txt");
    CHECK_THROWS_WITH(commit_file(partial_path(path), path),
                      Contains(partial_path(path)) && Contains("cannot rename it to " + path));
    CHECK_THROWS_AS(commit_file(partial_path(path), path), RunError);
    std::ofstream(folder.file("file")) << "a file, not a folder";
    CHECK_THROWS_WITH(make_parent_folders(folder.file("file/out.txt")),
                      Contains("cannot make the folder"));
}
