// PNG files of Images, through libpng: 8-bit RGBA written, any PNG read.
#pragma once

#include "granclock/image.hpp"

#include <string>

namespace granclock {

// Reads any PNG (grey, palette, RGB, with or without alpha, 8 or 16 bit) as 8-bit RGBA.
// Throws InputError naming the file when it is missing or not a readable PNG.
Image read_png(const std::string& path);

// Writes `image` as an 8-bit RGBA PNG: to its partial path first (atomic_file.hpp),
// renamed when complete; missing parent folders are made. `dpi` > 0 is stored as its
// resolution (pHYs, pixels per metre = dpi / 0.0254), which page layout reads. Throws
// RunError when it cannot be written.
void write_png(const Image& image, const std::string& path, double dpi = 0.0);

} // namespace granclock
