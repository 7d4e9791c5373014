// egl_context.hpp: a headless OpenGL 3.3 core context through EGL, for `furlab
// render`, `furlab bench` and the GL tests. Tries the EGL device platform first (a
// GPU machine without a display), then Mesa's surfaceless platform (llvmpipe). The
// context renders only into framebuffer objects: it has no default framebuffer.
#pragma once

#include <memory>
#include <string>

namespace furlab {

class HeadlessContext {
public:
    // Creates and makes current a context; on failure returns nullptr and sets
    // `error` to one line naming every platform tried and why each failed.
    static std::unique_ptr<HeadlessContext> create(std::string& error);
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    const std::string& platform() const { return platform_; }  // "EGL device" or "EGL surfaceless"

private:
    HeadlessContext() = default;
    void* display_ = nullptr;
    void* context_ = nullptr;
    // The context that was current before this one, made current again on
    // destruction (a test process may hold a context while a command makes its own).
    void* previous_display_ = nullptr;
    void* previous_context_ = nullptr;
    std::string platform_;
};

}  // namespace furlab
