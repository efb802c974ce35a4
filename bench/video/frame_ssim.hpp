// SSIM of pairs of RGBA pictures through libavfilter's ssim filter, both converted to
// planar RGB first (its "All" value: the mean over R, G and B). The encoder quality
// table of bench_movie reports it beside the PSNR.
#pragma once

#include "granclock/image.hpp"

#include <memory>
#include <vector>

namespace granclock::bench {

class SsimMeter {
  public:
    SsimMeter(int width, int height); // one filter graph for pictures of this size
    SsimMeter(const SsimMeter&) = delete;
    SsimMeter& operator=(const SsimMeter&) = delete;
    ~SsimMeter();

    void add(const Image& a, const Image& b); // the next pair, the same size as above
    std::vector<double> finish();             // the SSIM of every pair, in order; 1: equal

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace granclock::bench
