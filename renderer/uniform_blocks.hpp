// uniform_blocks.hpp: the two std140 uniform blocks the fur programs read
// (shaders/blocks.glsl): FurFrame, what one frame shares (matrices, eye, the light,
// wind and gravity, the noise field), and FurCoat, one coat's settings and what is
// derived from them (its layer count, strand grid, sub-pixel tables, lag). The coat
// blocks of a frame lie one after another in one buffer, an array of coat blocks,
// and each draw binds its coat's range. The blocks are filled by member name: every
// member is either a shading field of the table (u_<key>) or one of the derived
// values listed in the .cpp, so a new coat setting is a member of Look, its row
// in the table and its line in blocks.glsl, and no code here. The layout is the
// driver's std140 one, read back from the linked program, never computed here.
// Also the sampler units every fur program reads (set once per program, at build).
// Not here: the passes' own uniforms (u_pass, u_first_layer, the polygon's, the
// march's, the blur's), the time (a plain uniform: a program that never reads it is
// a frame that can be drawn once) and the shaders' @param uniforms.
#pragma once

#include "params/fur_params.hpp"
#include "renderer/block_layout.hpp"
#include "renderer/gl_handles.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace furlab {

class ShaderProgram;
struct SubpixelTables;

inline constexpr const char* kFrameBlock = "FurFrame";
inline constexpr const char* kCoatBlock = "FurCoat";
inline constexpr GLuint kFrameBinding = 0, kCoatBinding = 1;
// Texture unit of the noise texture, and of the base pass's depth the marched pass
// reads (after the maps', map_textures.hpp).
inline constexpr GLint kNoiseUnit = 1;
inline constexpr GLint kBaseDepthUnit = 8;

// What the frame block holds beyond the look's settings.
struct FrameValues {
    glm::mat4 view_proj{1.0f}, model_matrix{1.0f};
    glm::vec3 eye{0.0f, 0.0f, 5.0f};
    glm::vec3 lag_center{0.0f};  // MotionLag::center
    int noise_cells = 16;        // lattice cells per noise texture tile
    glm::mat4 shadow_matrix{1.0f};  // world to the key light's shadow map (0..1 in x, y, depth)
    glm::vec4 opacity_bounds{1.0f};  // the opacity map's depths below the fur's front
};
// What a coat's block holds beyond its settings (`coat.view.shells` is its layer count).
struct CoatValues {
    glm::vec3 lag_rotation{0.0f}, lag_offset{0.0f};  // already scaled by inertia / length
    float skin_lag = 0.0f;  // inertia / length: what a skinned clip's drag (a_skin_lag) is scaled by
    const SubpixelTables* subpixel = nullptr;        // nullptr: tables of zeros
};

// The bytes of a block laid out as `layout`, every member from `p` and the values.
// Members furlab writes no value for, or of another type than it writes, are
// listed in `problems` ("FurCoat member u_lenght: ...") and left zero.
std::vector<std::byte> pack_frame_block(const BlockLayout& layout, const Look& p, const FrameValues& values,
                                        std::vector<std::string>* problems = nullptr);
std::vector<std::byte> pack_coat_block(const BlockLayout& layout, const Look& coat, const CoatValues& values,
                                       std::vector<std::string>* problems = nullptr);
// What is wrong with a fur program's blocks: members nothing writes, mistyped ones,
// a coat's setting in the frame block (it would be the first coat's for every coat),
// no coat block at all (where `needs_coat`: a program that shades a coat), or a
// setting declared as a plain uniform (an old folder).
std::vector<std::string> block_problems(const ShaderProgram& program, bool needs_coat = true);
// The same from the layouts and the names of the plain (blockless) uniforms, however
// they were found: the driver's (above), or glslang's reflection (`shaders check`).
std::vector<std::string> block_problems(const BlockLayout& frame, const BlockLayout& coat,
                                        const std::vector<std::string>& plain_uniforms, bool needs_coat = true);

// Binds a freshly linked program's blocks to their binding points and its samplers
// (maps, noise, base depth) to their units: once, at build.
void prepare_program(const ShaderProgram& program);

// The GL buffers of the blocks.
class UniformBlocks {
public:
    // The frame block, bound to kFrameBinding.
    void upload_frame(const BlockLayout& layout, const Look& look, const FrameValues& values);
    // The coat blocks, each at the driver's offset alignment: add them in order, then
    // upload; bind_coat(i) makes coat i the one kCoatBinding reads.
    void clear_coats() {
        staged_.clear();
        ranges_.clear();
    }
    void add_coat(const BlockLayout& layout, const Look& coat, const CoatValues& values);
    void upload_coats();
    void bind_coat(size_t index) const;

private:
    gl::Buffer frame_, coats_;
    std::vector<std::byte> staged_;
    std::vector<std::pair<size_t, size_t>> ranges_;  // each coat block's offset and size
    size_t align_ = 0;
};

}  // namespace furlab
