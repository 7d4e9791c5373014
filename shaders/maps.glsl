// maps.glsl: the artist's maps over the model's UVs (density_map, length_map,
// color_map; renderer/map_textures.hpp), for the shells and the fins. Compiled in only
// with FURLAB_MAPS 1 (some map is set), so a look without maps samples nothing. A
// field without a map is bound to a white texel: its factor is exactly 1, and a white
// map draws exactly what no map draws. Density and length read the alpha channel,
// which the renderer fills with the image's luminance; the colour map reads rgb.
#ifndef FURLAB_MAPS_GLSL
#define FURLAB_MAPS_GLSL

#include "layers.glsl"

#if FURLAB_MAPS
uniform sampler2D u_density_map;
uniform sampler2D u_length_map;
uniform sampler2D u_color_map;

struct FurMaps {
    float density;  // scales u_density
    float cut;      // the strand's height as a fraction of u_length: above it, none
    vec3 color;     // multiplies the root and tip colours
};

FurMaps fur_maps(vec2 uv) {
    return FurMaps(texture(u_density_map, uv).a, texture(u_length_map, uv).a, texture(u_color_map, uv).rgb);
}

// The layer's threshold with the density scaled by the map. At 0 it is 2/sqrt(f),
// which the fur function (|sum| <= 2) never exceeds: no strand on any layer. Under a
// white texel the vertex stage's own threshold is kept, so the map changes nothing.
float fur_mapped_threshold(float threshold, float layer, float shells, float density_scale) {
    if (density_scale >= 1.0) return threshold;
    float h = (layer - 1.0) / shells;
    return (2.0 / sqrt(u_frequency)) * (1.0 - u_density * density_scale * (1.0 - h));
}
#endif

#endif
