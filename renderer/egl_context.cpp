// egl_context.cpp: EGL platform probing and context creation (see header).
#include "renderer/egl_context.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdio>
#include <vector>

namespace furlab {
namespace {

const char* egl_error_name(EGLint e) {
    switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error";
    }
}

bool has_client_extension(const char* name) {
    const char* exts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!exts) return false;
    std::string all = std::string(" ") + exts + " ";
    return all.find(std::string(" ") + name + " ") != std::string::npos;
}

// Initialises `dpy` and creates a current 3.3 core context on it; "" on success.
std::string try_display(EGLDisplay dpy, EGLContext& ctx_out) {
    if (dpy == EGL_NO_DISPLAY) return "no display";
    EGLint major = 0, minor = 0;
    if (!eglInitialize(dpy, &major, &minor)) return std::string("eglInitialize: ") + egl_error_name(eglGetError());
    if (!eglBindAPI(EGL_OPENGL_API)) {
        eglTerminate(dpy);
        return std::string("eglBindAPI(OpenGL): ") + egl_error_name(eglGetError());
    }
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                              EGL_NONE};
    EGLContext ctx = eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (ctx == EGL_NO_CONTEXT) {
        std::string e = std::string("eglCreateContext(3.3 core): ") + egl_error_name(eglGetError());
        eglTerminate(dpy);
        return e;
    }
    if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
        std::string e = std::string("eglMakeCurrent: ") + egl_error_name(eglGetError());
        eglDestroyContext(dpy, ctx);
        eglTerminate(dpy);
        return e;
    }
    ctx_out = ctx;
    return {};
}

}  // namespace

std::unique_ptr<HeadlessContext> HeadlessContext::create(std::string& error) {
    std::unique_ptr<HeadlessContext> hc(new HeadlessContext());
    hc->previous_display_ = eglGetCurrentDisplay();
    hc->previous_context_ = eglGetCurrentContext();
    std::string tried;
    EGLContext ctx = EGL_NO_CONTEXT;

    // 1. EGL device platform: a GPU's own driver, no display server needed. Mesa's
    //    software device is skipped here so that the surfaceless path below (the
    //    documented one for llvmpipe) names what runs.
    if (has_client_extension("EGL_EXT_platform_device") && has_client_extension("EGL_EXT_device_enumeration")) {
        EGLint count = 0;
        eglQueryDevicesEXT(0, nullptr, &count);
        std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count > 0 ? count : 0));
        if (count > 0) eglQueryDevicesEXT(count, devices.data(), &count);
        int hardware = 0;
        for (EGLDeviceEXT dev : devices) {
            const char* dev_exts = eglQueryDeviceStringEXT(dev, EGL_EXTENSIONS);
            if (dev_exts && std::string(dev_exts).find("EGL_MESA_device_software") != std::string::npos) continue;
            ++hardware;
            EGLDisplay dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, dev, nullptr);
            std::string why = try_display(dpy, ctx);
            if (why.empty()) {
                hc->display_ = dpy;
                hc->context_ = ctx;
                hc->platform_ = "EGL device";
                return hc;
            }
            tried += (tried.empty() ? "" : "; ") + std::string("EGL device platform: ") + why;
        }
        if (hardware == 0) tried += "EGL device platform: no GPU device";
    } else {
        tried += "EGL device platform: extension missing";
    }

    // 2. Mesa's surfaceless platform: software rendering (llvmpipe) or a Mesa GPU driver.
    if (has_client_extension("EGL_MESA_platform_surfaceless")) {
        EGLDisplay dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        std::string why = try_display(dpy, ctx);
        if (why.empty()) {
            hc->display_ = dpy;
            hc->context_ = ctx;
            hc->platform_ = "EGL surfaceless";
            return hc;
        }
        tried += "; EGL surfaceless platform: " + why;
    } else {
        tried += "; EGL surfaceless platform: extension missing";
    }

    error = "no headless OpenGL 3.3 core context (tried " + tried +
            "); install libegl-mesa0 and libgl1-mesa-dri, or a GPU driver with EGL";
    return nullptr;
}

HeadlessContext::~HeadlessContext() {
    auto dpy = static_cast<EGLDisplay>(display_);
    if (!dpy) return;
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy, static_cast<EGLContext>(context_));
    if (previous_context_ != EGL_NO_CONTEXT) {
        eglMakeCurrent(static_cast<EGLDisplay>(previous_display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                       static_cast<EGLContext>(previous_context_));
    }
    // No eglTerminate: EGL hands out one display per platform and process, shared with
    // any other context on it, and terminating it unloads the driver, after which leak
    // checkers can no longer name the driver's own one-time allocations.
}

}  // namespace furlab
