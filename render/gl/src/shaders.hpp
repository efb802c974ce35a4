// GLSL 4.50 sources of the renderer's three programs.
#pragma once

namespace granclock::render::shaders {

// Spheres: one camera-facing quad per instance, placed in the plane through the
// sphere's nearest point and just large enough to cover its outline; the fragment
// shader casts the eye ray at the sphere, discards misses and writes the true depth.
// "sample in" makes multisampling shade each sample, so outlines are anti-aliased.
// Orthographic: the rays run along -z from the eye plane, the quad faces them.
inline constexpr const char* sphere_vertex = R"(#version 450 core
layout(location = 0) in vec4 centre_radius;
layout(location = 1) in vec3 colour;
uniform mat4 view;
uniform mat4 projection;
uniform bool orthographic;
sample out vec3 v_point;
flat out vec3 v_centre;
flat out float v_radius;
flat out vec3 v_colour;
void main() {
    vec2 corner = vec2((gl_VertexID & 1) != 0 ? 1.0 : -1.0, (gl_VertexID & 2) != 0 ? 1.0 : -1.0);
    vec3 c = (view * vec4(centre_radius.xyz, 1.0)).xyz;
    float r = centre_radius.w;
    float d = length(c);
    vec3 f = c / d;
    vec3 side = normalize(cross(f, abs(f.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
    vec3 up = cross(side, f);
    float plane = d - r;
    float half_size = plane * r / sqrt(max(d * d - r * r, 1e-12));
    vec3 p = f * plane + (corner.x * side + corner.y * up) * half_size;
    if (orthographic) p = c + vec3(corner * r, r);
    v_point = p;
    v_centre = c;
    v_radius = r;
    v_colour = colour;
    gl_Position = projection * vec4(p, 1.0);
}
)";

inline constexpr const char* sphere_fragment = R"(#version 450 core
sample in vec3 v_point;
flat in vec3 v_centre;
flat in float v_radius;
flat in vec3 v_colour;
uniform mat4 projection;
uniform vec3 light;
uniform bool orthographic;
layout(depth_greater) out float gl_FragDepth;
out vec4 colour;
void main() {
    vec3 origin = orthographic ? vec3(v_point.xy, 0.0) : vec3(0.0);
    vec3 ray = orthographic ? vec3(0.0, 0.0, -1.0) : normalize(v_point);
    vec3 centre = v_centre - origin;
    float along = dot(ray, centre);
    vec3 miss = centre - along * ray;
    float q = v_radius * v_radius - dot(miss, miss);
    if (q < 0.0) discard;
    vec3 hit = origin + ray * (along - sqrt(q));
    vec3 n = (hit - v_centre) / v_radius;
    vec4 clip = projection * vec4(hit, 1.0);
    gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
    float diffuse = max(dot(n, light), 0.0);
    float specular = pow(max(dot(n, normalize(light - ray)), 0.0), 48.0);
    colour = vec4(v_colour * (0.28 + 0.72 * diffuse) + vec3(0.45 * specular), 1.0);
}
)";

// Edges: each segment becomes a screen-aligned quad `width` pixels wide (core
// profiles have no wide lines), pulled slightly towards the eye so that it wins over
// the faces it bounds.
inline constexpr const char* line_vertex = R"(#version 450 core
layout(location = 0) in vec3 p0;
layout(location = 1) in vec3 p1;
layout(location = 2) in vec4 colour;
uniform mat4 view_projection;
uniform vec2 viewport;
uniform float width;
out vec4 v_colour;
void main() {
    vec4 c0 = view_projection * vec4(p0, 1.0);
    vec4 c1 = view_projection * vec4(p1, 1.0);
    bool second = (gl_VertexID & 1) != 0;
    float side = (gl_VertexID & 2) != 0 ? 1.0 : -1.0;
    vec2 s = (c1.xy / c1.w - c0.xy / c0.w) * viewport;
    vec2 along = length(s) > 1e-6 ? normalize(s) : vec2(1.0, 0.0);
    vec2 across = vec2(-along.y, along.x);
    vec2 offset = 0.5 * width * (across * side + along * (second ? 1.0 : -1.0));
    vec4 c = second ? c1 : c0;
    c.xy += offset * 2.0 / viewport * c.w;
    c.z -= 4e-4 * c.w;
    gl_Position = c;
    v_colour = colour;
}
)";

inline constexpr const char* flat_vertex = R"(#version 450 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 colour;
uniform mat4 view_projection;
out vec4 v_colour;
void main() {
    gl_Position = view_projection * vec4(position, 1.0);
    v_colour = colour;
}
)";

inline constexpr const char* flat_fragment = R"(#version 450 core
in vec4 v_colour;
out vec4 colour;
void main() { colour = v_colour; }
)";

} // namespace granclock::render::shaders
