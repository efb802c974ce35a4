// The only file that sees OSMesa: <GL/osmesa.h> pulls in <GL/gl.h>, which clashes
// with the <GL/glcorearb.h> typedefs the rest of the renderer uses.
#include "gl_functions.hpp"

#include "granclock/errors.hpp"

#include <GL/osmesa.h>

#include <string>

namespace granclock::render::gl {
namespace {

OSMesaContext as_osmesa(void* context) {
    return static_cast<OSMesaContext>(context);
}

template <class Pointer>
void load(Pointer& pointer, const char* name) {
    pointer = reinterpret_cast<Pointer>(OSMesaGetProcAddress(name));
    if (pointer == nullptr)
        throw RunError(std::string("OSMesa does not provide the OpenGL function ") + name);
}

} // namespace

Context::Context() {
    // Depth and multisampling live in our framebuffer objects, not in OSMesa's buffer.
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              4,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              5,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr)
        throw RunError("OSMesa could not create an OpenGL 4.5 core context (Mesa llvmpipe "
                       "with libosmesa6 is needed)");
    make_current();
#define GRANCLOCK_GL_LOAD(type, name) load(gl_.name, "gl" #name);
    GRANCLOCK_GL_FUNCTIONS(GRANCLOCK_GL_LOAD)
#undef GRANCLOCK_GL_LOAD
}

Context::~Context() {
    OSMesaDestroyContext(as_osmesa(context_));
}

void Context::make_current() {
    if (!OSMesaMakeCurrent(as_osmesa(context_), dummy_pixel_, GL_UNSIGNED_BYTE, 1, 1))
        throw RunError("OSMesa could not make its context current");
}

} // namespace granclock::render::gl
