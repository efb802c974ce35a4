// PNG files through libpng.
#include "granclock/errors.hpp"
#include "granclock/png.hpp"

#include "scratch_folder.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace granclock;

TEST_CASE("a PNG reads back byte for byte") {
    Image image(7, 5);
    for (std::size_t i = 0; i < image.rgba.size(); ++i)
        image.rgba[i] = static_cast<std::uint8_t>(i * 37 % 256);
    const test::ScratchFolder folder("png");
    const std::string path = folder.file("sub/roundtrip.png");
    write_png(image, path);
    CHECK_FALSE(std::filesystem::exists(path + ".partial"));
    const Image back = read_png(path);
    CHECK(back.width == 7);
    CHECK(back.height == 5);
    CHECK(back.rgba == image.rgba);
}

TEST_CASE("missing or broken PNG files are input errors naming the file") {
    const test::ScratchFolder folder("png");
    const std::string missing = folder.file("missing.png");
    CHECK_THROWS_WITH(read_png(missing), Catch::Contains(missing));
    const std::string broken = folder.file("broken.png");
    std::ofstream(broken) << "not a picture";
    CHECK_THROWS_AS(read_png(broken), InputError);
}
