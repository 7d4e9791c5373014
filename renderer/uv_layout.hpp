// uv_layout.hpp: a mesh's UV layout as a picture, for painting maps on it elsewhere:
// every face outlined in texture space, filled faintly so that islands read, on a
// transparent background, with t = 0 at the bottom row as the renderer samples the
// maps (renderer/map_textures.cpp). `furlab model FILE --out` and the editor's
// Export UV layout write it at a map's size. Pure CPU: it neither reads nor writes
// files (image_io.hpp writes the PNG), and it never changes the mesh.
#pragma once

#include "geometry/mesh.hpp"
#include "renderer/render_target.hpp"

namespace furlab {

// The layout at `width` x `height` (each 1..8192). A face whose UVs lie outside 0..1
// (a tiling texture) is drawn where the texture repeats it: moved by whole tiles to
// the unit square. Faces with no texture area draw nothing.
Image uv_layout_image(const Mesh& mesh, int width, int height);

// The size of the layout to paint a map of `map_width` x `map_height` on: the map's
// own, or 2048 x 2048 when there is no map (0 x 0).
void uv_layout_size(int map_width, int map_height, int& width, int& height);

}  // namespace furlab
