#include "granclock/frame_check.hpp"

#include "granclock/errors.hpp"
#include "granclock/png.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace granclock::render {
namespace {

int channel_difference(const std::uint8_t* a, const std::uint8_t* b) {
    return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

// How far pixel (x, y) of `a` lies outside the range of values that `b` takes within
// `shift` pixels of (x, y), channel by channel. An edge that moved by part of a pixel
// gives values between its neighbours' and so counts nothing.
int outside_neighbourhood(const Image& a, const Image& b, int x, int y, int shift) {
    int low[3] = {255, 255, 255}, high[3] = {0, 0, 0};
    for (int by = std::max(0, y - shift); by <= std::min(b.height - 1, y + shift); ++by)
        for (int bx = std::max(0, x - shift); bx <= std::min(b.width - 1, x + shift); ++bx)
            for (int c = 0; c < 3; ++c) {
                low[c] = std::min<int>(low[c], b.pixel(bx, by)[c]);
                high[c] = std::max<int>(high[c], b.pixel(bx, by)[c]);
            }
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
        const int v = a.pixel(x, y)[c];
        worst = std::max({worst, v - high[c], low[c] - v});
    }
    return worst;
}

std::string size_text(const Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

} // namespace

std::string Comparison::summary() const {
    char line[256];
    std::snprintf(line, sizeof line,
                  "PSNR %.2f dB, largest pixel difference %d (same pixel), %d (outside the "
                  "neighbouring values), %ld pixels over the tolerance",
                  psnr, max_raw_difference, max_difference, pixels_over);
    return line;
}

Comparison compare_images(const Image& rendered, const Image& reference,
                          const Tolerance& tolerance) {
    if (rendered.width != reference.width || rendered.height != reference.height)
        throw InputError("check-frame: the reference is " + size_text(reference) +
                         " but the rendered frame is " + size_text(rendered));
    Comparison result;
    result.difference = Image(reference.width, reference.height);
    double squared = 0.0;
    for (int y = 0; y < reference.height; ++y)
        for (int x = 0; x < reference.width; ++x) {
            const std::uint8_t* a = rendered.pixel(x, y);
            const std::uint8_t* b = reference.pixel(x, y);
            for (int c = 0; c < 3; ++c)
                squared += double(a[c] - b[c]) * (a[c] - b[c]);
            result.max_raw_difference =
                std::max(result.max_raw_difference, channel_difference(a, b));
            const int shifted =
                std::max(outside_neighbourhood(rendered, reference, x, y, tolerance.shift),
                         outside_neighbourhood(reference, rendered, x, y, tolerance.shift));
            result.max_difference = std::max(result.max_difference, shifted);
            const bool over = shifted > tolerance.max_difference;
            result.pixels_over += over ? 1 : 0;
            // The difference image: the reference faded to light grey, failures in red.
            std::uint8_t* d = result.difference.pixel(x, y);
            const auto grey = static_cast<std::uint8_t>(150 + (b[0] + b[1] + b[2]) / 3 * 0.4);
            d[0] = over ? 255 : grey;
            d[1] = over ? 0 : grey;
            d[2] = over ? 0 : grey;
            d[3] = 255;
        }
    const double mse = squared / (3.0 * reference.width * reference.height);
    result.psnr =
        mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
    result.passed = result.pixels_over == 0 && result.psnr >= tolerance.min_psnr;
    return result;
}

Comparison check_frame(const Image& rendered, const std::string& reference_path,
                       const Tolerance& tolerance, const std::string& difference_path) {
    const Image reference = read_png(reference_path);
    if (rendered.width != reference.width || rendered.height != reference.height)
        throw InputError(reference_path + ": the reference is " + size_text(reference) +
                         " but the rendered frame is " + size_text(rendered));
    Comparison result = compare_images(rendered, reference, tolerance);
    if (!result.passed) write_png(result.difference, difference_path);
    return result;
}

} // namespace granclock::render
