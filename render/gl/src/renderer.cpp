#include "granclock/render.hpp"

#include "frame_key.hpp"

#include "gl_functions.hpp"
#include "shaders.hpp"

#include "granclock/errors.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <string>

namespace granclock::render {
namespace {

using gl::Functions;

constexpr int kFloorVertices = 6; // the floor's two triangles lead the flat buffer

struct Segment {
    Vec3 a, b;
};

std::array<float, 16> to_float(const std::array<double, 16>& m) {
    std::array<float, 16> out{};
    std::transform(m.begin(), m.end(), out.begin(), [](double v) { return static_cast<float>(v); });
    return out;
}

// The container's outline: both compartments' edges, the divider's outline, the hole's
// outline and, when it has moved, the floor's.
std::vector<Segment> container_edges(const Container& c, double floor_height) {
    const double L = c.length(), D = c.depth, H = c.height, X = c.divider_x();
    std::vector<Segment> edges;
    auto rectangle_z = [&](double z) {
        edges.push_back({{0, 0, z}, {L, 0, z}});
        edges.push_back({{L, 0, z}, {L, D, z}});
        edges.push_back({{L, D, z}, {0, D, z}});
        edges.push_back({{0, D, z}, {0, 0, z}});
    };
    auto rectangle_x = [&](double y0, double y1, double z0, double z1) {
        edges.push_back({{X, y0, z0}, {X, y1, z0}});
        edges.push_back({{X, y1, z0}, {X, y1, z1}});
        edges.push_back({{X, y1, z1}, {X, y0, z1}});
        edges.push_back({{X, y0, z1}, {X, y0, z0}});
    };
    rectangle_z(0.0);
    rectangle_z(H);
    if (floor_height != 0.0) rectangle_z(floor_height);
    for (double x : {0.0, L})
        for (double y : {0.0, D})
            edges.push_back({{x, y, 0}, {x, y, H}});
    rectangle_x(0.0, D, 0.0, H);
    rectangle_x(c.hole_y_min(), c.hole_y_max(), c.hole_z_min(), c.hole_z_max());
    return edges;
}

void push_quad_x(std::vector<float>& out, double x, double y0, double y1, double z0, double z1,
                 Rgb colour, float alpha) {
    const double corners[6][2] = {{y0, z0}, {y1, z0}, {y1, z1}, {y0, z0}, {y1, z1}, {y0, z1}};
    for (const auto& yz : corners)
        out.insert(out.end(),
                   {float(x), float(yz[0]), float(yz[1]), colour.r, colour.g, colour.b, alpha});
}

void push_quad_z(std::vector<float>& out, double z, double x1, double y1, Rgb colour) {
    const double corners[6][2] = {{0, 0}, {x1, 0}, {x1, y1}, {0, 0}, {x1, y1}, {0, y1}};
    for (const auto& xy : corners)
        out.insert(out.end(),
                   {float(xy[0]), float(xy[1]), float(z), colour.r, colour.g, colour.b, 1.0f});
}

// The divider at x = compartment_width as four translucent panels around the hole.
void push_divider(std::vector<float>& out, const Container& c, const Colours& colours) {
    const auto alpha = static_cast<float>(colours.wall_opacity);
    const double X = c.divider_x(), D = c.depth, H = c.height;
    push_quad_x(out, X, 0, D, 0, c.hole_z_min(), colours.wall, alpha);
    push_quad_x(out, X, 0, D, c.hole_z_max(), H, colours.wall, alpha);
    push_quad_x(out, X, 0, c.hole_y_min(), c.hole_z_min(), c.hole_z_max(), colours.wall, alpha);
    push_quad_x(out, X, c.hole_y_max(), D, c.hole_z_min(), c.hole_z_max(), colours.wall, alpha);
}

// The values mapped to the ends of colour_map: `asked` unless its ends are equal, else
// the values' own range.
std::array<double, 2> value_range(std::span<const float> values, std::array<double, 2> asked) {
    if (asked[0] != asked[1]) return asked;
    if (values.empty()) return {0.0, 1.0};
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    return {*lo, *hi > *lo ? double(*hi) : *lo + 1.0};
}

void check_frame_view(const FrameView& frame, const RenderOptions& options) {
    if (frame.container == nullptr) throw InputError("render: frame has no container");
    const std::size_t n = frame.species.size();
    if (frame.positions.size() != 3 * n)
        throw InputError("render: frame has " + std::to_string(frame.positions.size()) +
                         " coordinates for " + std::to_string(n) + " spheres (3 each expected)");
    if (options.colours.by == ColourBy::Speed && frame.speeds.size() != n)
        throw InputError("render: colouring by speed needs one speed per sphere");
}

GLuint compile(const Functions& gl, GLenum kind, const char* source) {
    const GLuint shader = gl.CreateShader(kind);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
        throw RunError(std::string("render: shader does not compile: ") + log);
    }
    return shader;
}

GLuint link(const Functions& gl, const char* vertex, const char* fragment) {
    const GLuint program = gl.CreateProgram();
    const GLuint vs = compile(gl, GL_VERTEX_SHADER, vertex);
    const GLuint fs = compile(gl, GL_FRAGMENT_SHADER, fragment);
    gl.AttachShader(program, vs);
    gl.AttachShader(program, fs);
    gl.LinkProgram(program);
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    GLint ok = 0;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
        throw RunError(std::string("render: shaders do not link: ") + log);
    }
    return program;
}

// Attribute `index` of `components` floats at `offset` floats into a record of
// `stride` floats; per instance when `divisor` is 1.
void attribute(const Functions& gl, GLuint index, int components, int stride, int offset,
               GLuint divisor) {
    gl.EnableVertexAttribArray(index);
    gl.VertexAttribPointer(index, components, GL_FLOAT, GL_FALSE,
                           static_cast<GLsizei>(stride * sizeof(float)),
                           reinterpret_cast<const void*>(offset * sizeof(float)));
    gl.VertexAttribDivisor(index, divisor);
}

// How a sample count is met. llvmpipe multisamples only at 4 per pixel (asked for 2 it
// gives 4), so 2, 8 and 16 add passes: the picture drawn `passes` times, the camera
// shifted by a fraction of a pixel each time, and the passes averaged. The shifts put
// every sample in its own row and column of the pixel (n-rooks): within the pixel for
// 2, within the quarter-pixel strata of the 4 multisamples for 8 and 16.
struct Sampling {
    int passes = 1;
    int multisamples = 1;
};

Sampling sampling_for(int samples) {
    switch (samples) {
    case 1:
        return {1, 1};
    case 2:
        return {2, 1};
    case 4:
        return {1, 4};
    case 8:
        return {2, 4};
    case 16:
        return {4, 4};
    default:
        throw InputError("render: samples must be 1, 2, 4, 8 or 16, not " +
                         std::to_string(samples));
    }
}

// The shift of pass k in pixels: x spread evenly over one stratum, y the same reversed.
std::array<double, 2> pass_offset(Sampling sampling, int k) {
    const double stratum = sampling.multisamples == 4 ? 0.25 : 1.0;
    auto spread = [&](int i) {
        return stratum * (2 * i + 1 - sampling.passes) / (2.0 * sampling.passes);
    };
    return {spread(k), spread(sampling.passes - 1 - k)};
}

// `view` moved by (dx, dy) pixels on a width x height picture: normalized device x is
// clip x / clip w, so adding a multiple of the projection's last row to its first
// (second) shifts the whole picture alike.
View shifted(View view, double dx, double dy, int width, int height) {
    auto& m = view.projection; // column-major: element (row, column) at [4 * column + row]
    for (int column = 0; column < 4; ++column) {
        m[4 * column + 0] += 2.0 * dx / width * m[4 * column + 3];
        m[4 * column + 1] += 2.0 * dy / height * m[4 * column + 3];
    }
    return view;
}

// Premultiplied RGBA (what OpenGL leaves over a transparent clear) to straight RGBA.
void unpremultiply(Image& image) {
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
        const unsigned a = image.rgba[i + 3];
        for (std::size_t c = 0; c < 3; ++c)
            image.rgba[i + c] = static_cast<std::uint8_t>(
                a == 0 ? 0 : std::min(255u, (image.rgba[i + c] * 255u + a / 2) / a));
    }
}

// downsample() into `out`, which keeps its storage when it already has the size.
void average_blocks(const Image& image, int factor, Image& out) {
    if (factor < 1 || image.width % factor != 0 || image.height % factor != 0)
        throw InputError("render: cannot average " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " in blocks of " + std::to_string(factor));
    if (out.width != image.width / factor || out.height != image.height / factor)
        out = Image(image.width / factor, image.height / factor);
    const int area = factor * factor;
    std::vector<int> sums(static_cast<std::size_t>(out.width) * 4);
    for (int y = 0; y < out.height; ++y) {
        std::fill(sums.begin(), sums.end(), 0);
        for (int dy = 0; dy < factor; ++dy) {
            const std::uint8_t* row = image.pixel(0, factor * y + dy);
            for (int x = 0; x < image.width; ++x)
                for (int c = 0; c < 4; ++c)
                    sums[4 * (x / factor) + c] += row[4 * x + c];
        }
        std::uint8_t* target = out.pixel(0, y);
        for (std::size_t i = 0; i < sums.size(); ++i)
            target[i] = static_cast<std::uint8_t>((sums[i] + area / 2) / area);
    }
}

} // namespace

Image downsample(const Image& image, int factor) {
    Image out;
    average_blocks(image, factor, out);
    return out;
}

struct Renderer::Impl {
    std::unique_ptr<gl::Context> context;
    GLuint sphere_program = 0, line_program = 0, flat_program = 0;
    GLuint sphere_vao = 0, line_vao = 0, flat_vao = 0;
    GLuint sphere_buffer = 0, line_buffer = 0, flat_buffer = 0;
    GLuint draw_fbo = 0, draw_colour = 0, draw_depth = 0, resolve_fbo = 0, resolve_colour = 0;
    int fbo_width = 0, fbo_height = 0, fbo_samples = 0;
    int max_samples = 1, max_size = 0;
    std::string renderer_name;
    std::vector<float> spheres, lines, flats; // per-frame records, reused
    Image pass;                               // one pass of several (2, 8, 16 samples)
    std::vector<std::uint16_t> sums;          // the passes added up
    std::array<double, 2> scale{0.0, 0.0};    // the last frame's colour scale

    const Functions& gl() const { return context->gl(); }
    void create();
    void ensure_framebuffers(int width, int height, int samples);
    void release_framebuffers();
    // Returns the values at the ends of the colour scale (speed or height), for the key.
    std::array<double, 2> fill_spheres(const FrameView& frame, const Colours& colours);
    void fill_container(const FrameView& frame, const Colours& colours);
    void upload(GLuint buffer, const std::vector<float>& data);
    void render(const View& view, const RenderOptions& options);
    void read_back(Image& out);
    // The mean of sampling.passes pictures, each with the camera shifted (pass_offset).
    void render_passes(const View& view, const RenderOptions& options, Sampling sampling,
                       Image& out);
    ~Impl();
};

void Renderer::Impl::create() {
    context = std::make_unique<gl::Context>();
    const auto& g = gl();
    g.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    g.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    renderer_name = reinterpret_cast<const char*>(g.GetString(GL_RENDERER));
    sphere_program = link(g, shaders::sphere_vertex, shaders::sphere_fragment);
    line_program = link(g, shaders::line_vertex, shaders::flat_fragment);
    flat_program = link(g, shaders::flat_vertex, shaders::flat_fragment);

    auto make_vao = [&](GLuint& vao, GLuint& buffer) {
        g.GenVertexArrays(1, &vao);
        g.BindVertexArray(vao);
        g.GenBuffers(1, &buffer);
        g.BindBuffer(GL_ARRAY_BUFFER, buffer);
    };
    make_vao(sphere_vao, sphere_buffer); // centre + radius, colour: 7 floats per sphere
    attribute(g, 0, 4, 7, 0, 1);
    attribute(g, 1, 3, 7, 4, 1);
    make_vao(line_vao, line_buffer); // p0, p1, rgba: 10 floats per segment
    attribute(g, 0, 3, 10, 0, 1);
    attribute(g, 1, 3, 10, 3, 1);
    attribute(g, 2, 4, 10, 6, 1);
    make_vao(flat_vao, flat_buffer); // position, rgba: 7 floats per vertex
    attribute(g, 0, 3, 7, 0, 0);
    attribute(g, 1, 4, 7, 3, 0);
    g.BindVertexArray(0);
}

void Renderer::Impl::release_framebuffers() {
    if (draw_fbo == 0) return;
    const auto& g = gl();
    g.DeleteFramebuffers(1, &draw_fbo);
    g.DeleteFramebuffers(1, &resolve_fbo);
    const GLuint buffers[] = {draw_colour, draw_depth, resolve_colour};
    g.DeleteRenderbuffers(3, buffers);
    draw_fbo = resolve_fbo = 0;
}

void Renderer::Impl::ensure_framebuffers(int width, int height, int samples) {
    if (draw_fbo != 0 && width == fbo_width && height == fbo_height && samples == fbo_samples)
        return;
    release_framebuffers();
    const auto& g = gl();
    const GLsizei storage_samples = samples > 1 ? samples : 0; // 0: not multisampled
    auto renderbuffer = [&](GLuint& id, GLsizei count, GLenum format) {
        g.GenRenderbuffers(1, &id);
        g.BindRenderbuffer(GL_RENDERBUFFER, id);
        g.RenderbufferStorageMultisample(GL_RENDERBUFFER, count, format, width, height);
    };
    g.GenFramebuffers(1, &draw_fbo);
    g.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo);
    renderbuffer(draw_colour, storage_samples, GL_RGBA8);
    g.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, draw_colour);
    renderbuffer(draw_depth, storage_samples, GL_DEPTH_COMPONENT24);
    g.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, draw_depth);
    if (g.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw RunError("render: OpenGL refuses a " + std::to_string(width) + "x" +
                       std::to_string(height) + " framebuffer with " + std::to_string(samples) +
                       " samples");
    g.GenFramebuffers(1, &resolve_fbo);
    g.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    renderbuffer(resolve_colour, 0, GL_RGBA8);
    g.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              resolve_colour);
    fbo_width = width;
    fbo_height = height;
    fbo_samples = samples;
}

std::array<double, 2> Renderer::Impl::fill_spheres(const FrameView& frame, const Colours& colours) {
    const std::size_t n = frame.species.size();
    std::span<const float> heights;
    std::vector<float> z;
    if (colours.by == ColourBy::Height) {
        z.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            z[i] = frame.positions[3 * i + 2];
        heights = z;
    }
    const auto values = colours.by == ColourBy::Speed ? frame.speeds : heights;
    const auto range = value_range(values, colours.range);
    spheres.resize(7 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const int kind = frame.species[i] == kLarge ? kLarge : kSmall;
        const Rgb colour = colours.by == ColourBy::Species
                               ? (kind == kLarge ? colours.large : colours.small)
                               : colour_map((values[i] - range[0]) / (range[1] - range[0]));
        float* record = &spheres[7 * i];
        std::memcpy(record, &frame.positions[3 * i], 3 * sizeof(float));
        record[3] = static_cast<float>(frame.radius[kind]);
        record[4] = colour.r;
        record[5] = colour.g;
        record[6] = colour.b;
    }
    return range;
}

void Renderer::Impl::fill_container(const FrameView& frame, const Colours& colours) {
    const Container& c = *frame.container;
    lines.clear();
    for (const auto& edge : container_edges(c, frame.floor_height))
        lines.insert(lines.end(), {float(edge.a[0]), float(edge.a[1]), float(edge.a[2]),
                                   float(edge.b[0]), float(edge.b[1]), float(edge.b[2]),
                                   colours.edges.r, colours.edges.g, colours.edges.b, 1.0f});
    flats.clear();
    push_quad_z(flats, frame.floor_height, c.length(), c.depth, colours.floor);
    push_divider(flats, c, colours);
}

void Renderer::Impl::upload(GLuint buffer, const std::vector<float>& data) {
    const auto& g = gl();
    g.BindBuffer(GL_ARRAY_BUFFER, buffer);
    // Orphaning: a fresh store each frame, so no draw still reading the old one waits.
    g.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
                 GL_STREAM_DRAW);
}

void Renderer::Impl::render(const View& view, const RenderOptions& options) {
    const auto& g = gl();
    const Colours& colours = options.colours;
    const Eigen::Map<const Eigen::Matrix4d> v(view.view.data()), p(view.projection.data());
    std::array<float, 16> view_projection{};
    Eigen::Map<Eigen::Matrix4f>(view_projection.data()) = (p * v).cast<float>();
    const auto view_f = to_float(view.view), projection_f = to_float(view.projection);

    g.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo);
    g.Viewport(0, 0, options.width, options.height);
    // Transparent: cleared to zero, so that what is drawn over it (blended, resolved)
    // comes out premultiplied; draw() turns it into straight alpha.
    if (colours.transparent_background)
        g.ClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    else
        g.ClearColor(colours.background.r, colours.background.g, colours.background.b, 1.0f);
    g.Enable(GL_DEPTH_TEST);
    g.DepthFunc(GL_LEQUAL);
    g.DepthMask(GL_TRUE);
    g.Disable(GL_BLEND);
    g.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    // Opaque first: the floor, the spheres, the edges.
    g.UseProgram(flat_program);
    g.UniformMatrix4fv(g.GetUniformLocation(flat_program, "view_projection"), 1, GL_FALSE,
                       view_projection.data());
    g.BindVertexArray(flat_vao);
    g.DrawArrays(GL_TRIANGLES, 0, kFloorVertices);

    const auto sphere_count = static_cast<GLsizei>(spheres.size() / 7);
    if (sphere_count > 0) {
        g.UseProgram(sphere_program);
        g.UniformMatrix4fv(g.GetUniformLocation(sphere_program, "view"), 1, GL_FALSE,
                           view_f.data());
        g.UniformMatrix4fv(g.GetUniformLocation(sphere_program, "projection"), 1, GL_FALSE,
                           projection_f.data());
        g.Uniform1i(g.GetUniformLocation(sphere_program, "orthographic"),
                    view.ortho_half_height > 0.0 ? 1 : 0);
        // A key light above, left of and in front of the viewer, in eye space.
        const Eigen::Vector3f light = Eigen::Vector3f(-0.45f, 0.6f, 0.66f).normalized();
        g.Uniform3f(g.GetUniformLocation(sphere_program, "light"), light.x(), light.y(), light.z());
        g.BindVertexArray(sphere_vao);
        g.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, sphere_count);
    }

    const double edge_width =
        options.edge_width > 0 ? options.edge_width : std::max(1.5, options.height / 500.0);
    g.UseProgram(line_program);
    g.UniformMatrix4fv(g.GetUniformLocation(line_program, "view_projection"), 1, GL_FALSE,
                       view_projection.data());
    g.Uniform2f(g.GetUniformLocation(line_program, "viewport"), 0.5f * options.width,
                0.5f * options.height);
    g.Uniform1f(g.GetUniformLocation(line_program, "width"), static_cast<float>(edge_width));
    g.BindVertexArray(line_vao);
    g.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(lines.size() / 10));

    // Then the translucent divider, tinting what lies behind it, without writing depth.
    g.Enable(GL_BLEND);
    // Alpha "over" too: the divider stays visible on a transparent background.
    g.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    g.DepthMask(GL_FALSE);
    g.UseProgram(flat_program);
    g.BindVertexArray(flat_vao);
    g.DrawArrays(GL_TRIANGLES, kFloorVertices,
                 static_cast<GLsizei>(flats.size() / 7) - kFloorVertices);
    g.BindVertexArray(0);
}

void Renderer::Impl::read_back(Image& out) {
    const auto& g = gl();
    const int w = fbo_width, h = fbo_height;
    if (fbo_samples > 1) {
        g.BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo);
        g.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
        g.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        g.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
    } else {
        g.BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo);
    }
    g.ReadBuffer(GL_COLOR_ATTACHMENT0);
    if (out.width != w || out.height != h) out = Image(w, h);
    g.PixelStorei(GL_PACK_ALIGNMENT, 1);
    g.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
    if (const GLenum error = g.GetError(); error != GL_NO_ERROR)
        throw RunError("render: OpenGL error " + std::to_string(error) + " while drawing");
    // OpenGL's rows run bottom to top, Image's top to bottom.
    const std::size_t row = static_cast<std::size_t>(w) * 4;
    std::vector<std::uint8_t> scratch(row);
    for (int y = 0; y < h / 2; ++y) {
        std::uint8_t* top = out.pixel(0, y);
        std::uint8_t* bottom = out.pixel(0, h - 1 - y);
        std::memcpy(scratch.data(), top, row);
        std::memcpy(top, bottom, row);
        std::memcpy(bottom, scratch.data(), row);
    }
}

void Renderer::Impl::render_passes(const View& view, const RenderOptions& options,
                                   Sampling sampling, Image& out) {
    sums.assign(static_cast<std::size_t>(options.width) * options.height * 4, 0);
    for (int k = 0; k < sampling.passes; ++k) {
        const auto [dx, dy] = pass_offset(sampling, k);
        render(shifted(view, dx, dy, options.width, options.height), options);
        read_back(pass);
        for (std::size_t i = 0; i < sums.size(); ++i)
            sums[i] = static_cast<std::uint16_t>(sums[i] + pass.rgba[i]);
    }
    if (out.width != options.width || out.height != options.height)
        out = Image(options.width, options.height);
    // passes is 2 or 4: a shift, not a division per byte.
    const int shift = std::countr_zero(static_cast<unsigned>(sampling.passes));
    const int half = sampling.passes / 2;
    for (std::size_t i = 0; i < sums.size(); ++i)
        out.rgba[i] = static_cast<std::uint8_t>((sums[i] + half) >> shift);
}

Renderer::Impl::~Impl() {
    if (!context) return;
    context->make_current();
    const auto& g = gl();
    release_framebuffers();
    const GLuint buffers[] = {sphere_buffer, line_buffer, flat_buffer};
    g.DeleteBuffers(3, buffers);
    const GLuint arrays[] = {sphere_vao, line_vao, flat_vao};
    g.DeleteVertexArrays(3, arrays);
    for (GLuint program : {sphere_program, line_program, flat_program})
        g.DeleteProgram(program);
}

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

bool Renderer::has_context() const {
    return impl_ && impl_->context != nullptr;
}
std::string Renderer::gl_renderer() const {
    return has_context() ? impl_->renderer_name : "";
}

void Renderer::draw(const FrameView& frame, const RenderOptions& options, Image& out) {
    check_frame_view(frame, options);
    const Sampling sampling = sampling_for(options.samples);
    Impl& r = *impl_;
    if (!r.context) r.create();
    r.context->make_current();
    if (options.width < 1 || options.height < 1 || options.width > r.max_size ||
        options.height > r.max_size)
        throw InputError("render: picture size " + std::to_string(options.width) + "x" +
                         std::to_string(options.height) + " is outside 1.." +
                         std::to_string(r.max_size) + " per side");
    if (sampling.multisamples > r.max_samples)
        throw InputError("render: " + std::to_string(sampling.multisamples) +
                         " multisamples needed, " + r.renderer_name + " allows " +
                         std::to_string(r.max_samples));

    r.ensure_framebuffers(options.width, options.height, sampling.multisamples);
    const std::array<double, 2> scale = r.fill_spheres(frame, options.colours);
    r.fill_container(frame, options.colours);
    r.upload(r.sphere_buffer, r.spheres);
    r.upload(r.line_buffer, r.lines);
    r.upload(r.flat_buffer, r.flats);
    const View view = make_view(options.camera, *frame.container, options.width, options.height);
    if (sampling.passes == 1) {
        r.render(view, options);
        r.read_back(out);
    } else {
        r.render_passes(view, options, sampling, out);
    }
    r.scale = scale;
    if (options.colours.transparent_background) unpremultiply(out);
    if (options.colours.key) detail::draw_key(out, frame, options, scale);
}

std::array<double, 2> Renderer::colour_scale() const {
    return impl_->scale;
}

Image Renderer::draw(const FrameView& frame, const RenderOptions& options) {
    Image out;
    draw(frame, options, out);
    return out;
}

} // namespace granclock::render
