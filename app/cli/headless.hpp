// headless.hpp: what `render` and `bench` share: a headless GL context, a renderer
// built from the shader folder, and a target of the requested size, with every
// failure turned into a one-line message and an exit code.
#pragma once

#include "app/cli/cli_args.hpp"
#include "renderer/egl_context.hpp"
#include "renderer/render_target.hpp"
#include "renderer/renderer.hpp"

#include <memory>
#include <ostream>

namespace furlab::cli {

struct Headless {
    std::unique_ptr<HeadlessContext> context;
    AssetCache assets;  // before the renderer, which reads it
    std::unique_ptr<Renderer> renderer;
    RenderTarget target;
};

// kOk, or kBadInput after writing the reason (shader diagnostics one per line) to `err`.
// The look's model and maps are loaded into `h.assets` (their import's warnings said).
int open_headless(Options& opts, const std::string& command, Headless& h, std::ostream& err);

}  // namespace furlab::cli
