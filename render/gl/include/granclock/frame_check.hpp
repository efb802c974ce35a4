// Comparing a rendered frame with a reference picture, as `granclock check-frame` does:
// tolerant of the small shifts of edges that another Mesa version or CPU may give,
// strict about a missing sphere, a wrong colour or a moved wall.
#pragma once

#include "granclock/image.hpp"

#include <string>

namespace granclock::render {

struct Tolerance {
    // Largest allowed channel difference (0..255) of a pixel from the range of values the
    // other picture takes within `shift` pixels of it (both ways round): an edge moved by
    // part of a pixel stays within its neighbours' range and does not count, a sphere or a
    // wall that is not where it should be, or a wrong colour, does.
    int max_difference = 48;
    int shift = 1;
    double min_psnr = 0.0; // dB over all pixels and RGB channels, no shifts; 0: not checked
};

struct Comparison {
    double psnr = 0.0;          // dB; infinity for identical pictures
    int max_raw_difference = 0; // largest channel difference, same pixel
    int max_difference = 0;     // largest outside the neighbourhood range (Tolerance bounds it)
    long pixels_over = 0;       // pixels whose shifted difference exceeds the tolerance
    bool passed = false;
    Image difference;            // reference dimmed to grey, failing pixels in red
    std::string summary() const; // one line: PSNR, both differences, pixels over
};

// Throws InputError when the sizes differ.
Comparison compare_images(const Image& rendered, const Image& reference,
                          const Tolerance& tolerance);

// compare_images against the PNG at `reference_path` (InputError when missing, not a PNG
// or of another size); on failure the difference image is written to `difference_path`.
Comparison check_frame(const Image& rendered, const std::string& reference_path,
                       const Tolerance& tolerance, const std::string& difference_path);

} // namespace granclock::render
