// groom_fixtures.hpp: the brush tests' model and surface, made once per test binary:
// the built-in sphere, and its texels' surface points at a map size. Shared by the
// groom unit tests; not a test itself.
#pragma once

#include "groom/texel_surface.hpp"

#include <map>
#include <memory>

namespace furlab::test {

inline const Mesh& groom_sphere() {
    static const Mesh m = make_sphere();
    return m;
}

inline const TexelSurface& sphere_surface(int size) {
    static std::map<int, std::unique_ptr<TexelSurface>> made;
    std::unique_ptr<TexelSurface>& s = made[size];
    if (!s) s = std::make_unique<TexelSurface>(groom_sphere(), size);
    return *s;
}

}  // namespace furlab::test
