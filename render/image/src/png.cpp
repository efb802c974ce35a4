#include "granclock/png.hpp"

#include "granclock/atomic_file.hpp"
#include "granclock/errors.hpp"

#include <png.h>

#include <filesystem>

// libpng's simplified API (png_image, libpng >= 1.6) does the format conversion and
// keeps its setjmp error handling inside libpng, away from C++ frames.
namespace granclock {

Image read_png(const std::string& path) {
    if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": PNG file not found");
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&png, path.c_str()))
        throw InputError(path + ": not a readable PNG (" + png.message + ")");
    png.format = PNG_FORMAT_RGBA;
    Image image(static_cast<int>(png.width), static_cast<int>(png.height));
    if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
        const std::string message = png.message;
        png_image_free(&png);
        throw InputError(path + ": not a readable PNG (" + message + ")");
    }
    return image;
}

void write_png(const Image& image, const std::string& path) {
    write_atomically(path, [&](const std::string& partial) {
        png_image png{};
        png.version = PNG_IMAGE_VERSION;
        png.width = static_cast<png_uint_32>(image.width);
        png.height = static_cast<png_uint_32>(image.height);
        png.format = PNG_FORMAT_RGBA;
        if (!png_image_write_to_file(&png, partial.c_str(), 0, image.rgba.data(), 0, nullptr))
            throw RunError(partial + ": cannot write PNG (" + png.message + ")");
    });
}

} // namespace granclock
