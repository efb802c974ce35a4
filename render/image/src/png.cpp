#include "granclock/png.hpp"

#include "granclock/atomic_file.hpp"
#include "granclock/errors.hpp"

#include <png.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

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

namespace {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (const int shift : {24, 16, 8, 0})
        out.push_back(static_cast<std::uint8_t>(v >> shift));
}

// The pHYs chunk (pixels per metre on both axes), which the simplified API cannot
// write: inserted after IHDR, which comes first and is 25 bytes after the 8-byte
// signature.
void insert_resolution(std::vector<std::uint8_t>& png, double dpi) {
    const auto per_metre = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
    std::vector<std::uint8_t> chunk;
    put_u32(chunk, 9);
    for (const char c : {'p', 'H', 'Y', 's'})
        chunk.push_back(static_cast<std::uint8_t>(c));
    put_u32(chunk, per_metre);
    put_u32(chunk, per_metre);
    chunk.push_back(1); // the unit: metre
    put_u32(chunk, static_cast<std::uint32_t>(crc32(0, chunk.data() + 4, 13)));
    png.insert(png.begin() + 33, chunk.begin(), chunk.end());
}

std::vector<std::uint8_t> encode(const Image& image, const std::string& path) {
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(image.width);
    png.height = static_cast<png_uint_32>(image.height);
    png.format = PNG_FORMAT_RGBA;
    png_alloc_size_t size = 0;
    if (png_image_write_get_memory_size(png, size, 0, image.rgba.data(), 0, nullptr)) {
        std::vector<std::uint8_t> bytes(size);
        if (png_image_write_to_memory(&png, bytes.data(), &size, 0, image.rgba.data(), 0,
                                      nullptr)) {
            bytes.resize(size);
            return bytes;
        }
    }
    throw RunError(path + ": cannot write PNG (" + png.message + ")");
}

} // namespace

void write_png(const Image& image, const std::string& path, double dpi) {
    std::vector<std::uint8_t> bytes = encode(image, path);
    if (dpi > 0) insert_resolution(bytes, dpi);
    write_atomically(path, [&](const std::string& partial) {
        std::ofstream file(partial, std::ios::binary);
        file.write(reinterpret_cast<const char*>(bytes.data()),
                   static_cast<std::streamsize>(bytes.size()));
        if (!file.flush()) throw RunError(partial + ": cannot write PNG");
    });
}

} // namespace granclock
