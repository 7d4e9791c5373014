// gl_environment.hpp: the GL tests' shared headless context and renderer, made once
// per test binary. A machine where no context can be made fails the GL tests (it does
// not skip them): CI always has Mesa's llvmpipe.
#pragma once

#include "renderer/egl_context.hpp"
#include "renderer/renderer.hpp"

namespace furlab::test {

Renderer& renderer();
// The models and maps the tests' looks name, which the shared renderer reads (and
// every other renderer a test makes): prepare() it before a frame of a look with files.
AssetCache& assets();

// `p` under the one key light the measurements before version 4's defaults were made
// in (no environment, no shadows): for a test of the fur, its methods and its passes,
// whose figures the room's light and the shadows would move.
inline Look seed_lit(Look p = Look{}) {
    p.scene.environment = Environment::none;
    p.scene.shadows = false;
    p.scene.self_shadow = 0.0f;
    return p;
}

}  // namespace furlab::test
