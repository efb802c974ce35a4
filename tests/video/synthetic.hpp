// Synthetic pictures for the movie tests: coloured rectangles that move with the frame
// number over a smooth background, so that every frame differs and codecs have work.
#pragma once

#include "granclock/image.hpp"

#include <cmath>

namespace granclock::testing {

inline Image moving_rectangles(int width, int height, int frame) {
    Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = static_cast<std::uint8_t>(40 + 120 * x / width);
            p[1] = static_cast<std::uint8_t>(60 + 100 * y / height);
            p[2] = 140;
            p[3] = 255;
        }
    const std::uint8_t colours[3][3] = {{230, 40, 40}, {40, 200, 60}, {250, 220, 30}};
    for (int r = 0; r < 3; ++r) {
        const int w = width / 5, h = height / 4;
        const int x0 = (frame * (3 + 2 * r) + r * width / 3) % (width - w);
        const int y0 = (r * height / 4 + frame * (r + 1)) % (height - h);
        for (int y = y0; y < y0 + h; ++y)
            for (int x = x0; x < x0 + w; ++x) {
                std::uint8_t* p = image.pixel(x, y);
                for (int c = 0; c < 3; ++c)
                    p[c] = colours[r][c];
            }
    }
    return image;
}

// Peak signal-to-noise ratio over the RGB channels, in dB.
inline double psnr(const Image& a, const Image& b) {
    double sum = 0;
    long count = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) {
        if (i % 4 == 3) continue;
        const double d = double(a.rgba[i]) - double(b.rgba[i]);
        sum += d * d;
        ++count;
    }
    const double mse = sum / count;
    return mse == 0 ? 1e9 : 10 * std::log10(255.0 * 255.0 / mse);
}

} // namespace granclock::testing
