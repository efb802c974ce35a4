// The off-screen renderer of frames (OSMesa, llvmpipe): spheres as ray-cast impostors,
// the container's edges, the translucent divider with its hole and the floor. No
// display and no GL context until something is drawn. docs/rendering.md has the guide.
#pragma once

#include "granclock/camera.hpp"
#include "granclock/image.hpp"
#include "granclock/system.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace granclock::render {

struct Rgb {
    float r = 0, g = 0, b = 0;
    bool operator==(const Rgb&) const = default;
};

// "#rrggbb" (or "rrggbb") to a colour; throws std::invalid_argument otherwise.
Rgb parse_colour(const std::string& text);
// The colour scale used for speed and height: dark blue (0) through teal and green to
// yellow (1), after matplotlib's viridis; t is clamped to [0, 1].
Rgb colour_map(double t);

enum class ColourBy { Species, Speed, Height };
// The names of the scene key colours.by and of `render --colour-by`, read both ways.
using ColourByName = std::pair<ColourBy, std::string_view>;
inline constexpr std::array<ColourByName, 3> kColourByNames{{
    {ColourBy::Species, "species"},
    {ColourBy::Speed, "speed"},
    {ColourBy::Height, "height"},
}};

struct Colours {
    Rgb background{0.94f, 0.95f, 0.97f};
    // colours.background = "transparent": alpha 0 behind the box (straight RGBA out).
    bool transparent_background = false;
    Rgb small{0.04f, 0.04f, 0.04f}; // Fig. 1: small beads black
    Rgb large{0.96f, 0.96f, 0.96f}; // and large beads white
    Rgb edges{0.10f, 0.12f, 0.16f};
    Rgb wall{0.45f, 0.60f, 0.85f};
    double wall_opacity = 0.22;
    Rgb floor{0.62f, 0.64f, 0.68f};
    ColourBy by = ColourBy::Species;
    // Values mapped to the ends of colour_map for speed or height; equal ends: the
    // frame's own range (fine for stills; movies should fix it to avoid flicker).
    std::array<double, 2> range{0.0, 0.0};
    // A key in the top left corner: the species with their radii, or a colour bar with
    // the values of its ends when colouring by speed or height. A strip puts it in a
    // column of its own left of the panels, clear of every box.
    bool key = true;
};

struct RenderOptions {
    int width = 1280;
    int height = 720;
    // Anti-aliasing samples per pixel: 1 (off), 2, 4, 8 or 16. 4 is one multisampled
    // pass shaded per sample; 2, 8 and 16 average 2, 2 and 4 passes (1, 4 and 4
    // multisamples each) drawn with the camera shifted by a fraction of a pixel.
    int samples = 4;
    Camera camera;
    Colours colours;
    double edge_width = 0.0; // container edges in pixels; 0: height / 500, at least 1.5
    double dpi = 0.0;        // resolution stored in still files (PNG pHYs, PDF page); 0: none
    // A still's or a strip panel's label: "#" becomes the panel's number in a strip
    // (empty: "(b#)", as Fig. 1(b); a still: no label).
    std::string label;
    // " t = T" after the label: unset, on strips and off on stills.
    std::optional<bool> time_stamp;
};

// One frame as the renderer sees it; the spans are only read during draw().
struct FrameView {
    const Container* container = nullptr;
    std::span<const float> positions;       // 3 per sphere: x y z
    std::span<const std::uint8_t> species;  // per sphere: kSmall or kLarge
    std::array<double, 2> radius{1.0, 2.0}; // per species
    double floor_height = 0.0;
    std::span<const float> speeds; // per sphere; needed only for ColourBy::Speed
};

// A frame of `system`'s container and species radii; `system` must outlive the view.
inline FrameView frame_of(const System& system, std::span<const float> positions,
                          std::span<const std::uint8_t> species, double floor_height,
                          std::span<const float> speeds = {}) {
    return {&system.container, positions,
            species,           {system.species[kSmall].radius, system.species[kLarge].radius},
            floor_height,      speeds};
}

// Owns one OSMesa context and its GL objects, created on the first draw and reused for
// every later frame: per frame only the sphere buffer is refilled. Not thread-safe;
// one Renderer per thread.
class Renderer {
  public:
    Renderer();
    Renderer(Renderer&&) noexcept;
    Renderer& operator=(Renderer&&) noexcept;
    ~Renderer();

    // Draws `frame` into `out` (resized as needed; reuse it across frames to avoid
    // reallocating). Throws InputError for options the renderer cannot honour (size,
    // samples) or a malformed frame, RunError when OpenGL fails.
    void draw(const FrameView& frame, const RenderOptions& options, Image& out);
    Image draw(const FrameView& frame, const RenderOptions& options);

    // The values at the ends of the colour scale of the last frame drawn (speed, height).
    std::array<double, 2> colour_scale() const;

    bool has_context() const;        // false until the first draw
    std::string gl_renderer() const; // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"; empty before

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Each factor x factor block of `image` averaged into one pixel (a picture drawn at
// factor times the size, brought down: supersampling). The size must divide by factor.
Image downsample(const Image& image, int factor);

// Panels side by side with a label under each, e.g. "(b1)".."(b5)" as in Fig. 1(b).
// Each panel is options.width x options.height; the label band adds height / 8, the
// key (colours.key) a column of strip_key_width(options) on the left.
Image draw_strip(Renderer& renderer, std::span<const FrameView> frames,
                 const RenderOptions& options, const std::vector<std::string>& labels);
int strip_key_width(const RenderOptions& options);

// The label of panel `number` (1-based; 0: a still) at `time`, from options.label and
// options.time_stamp, e.g. "(b2) t = 1200".
std::string panel_label(const RenderOptions& options, int number, double time);
// A still's label in its bottom left corner (nothing for an empty text).
void draw_still_label(Image& image, const RenderOptions& options, const std::string& text);

// Writes text onto an image (Pango, sans serif), centred at (x, y) in pixels.
void draw_label(Image& image, const std::string& text, double x, double y, double size_px,
                Rgb colour);

} // namespace granclock::render
