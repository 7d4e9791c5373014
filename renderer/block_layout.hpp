// block_layout.hpp: how a linked program lays out one of its uniform blocks, as the
// driver reports it (offsets, types, strides): what the blocks are packed by
// (uniform_blocks.hpp). Only the query: nothing here knows which blocks exist.
#pragma once

#include <epoxy/gl.h>

#include <string>
#include <vector>

namespace furlab {

// One member of a linked program's uniform block, as the driver lays it out.
struct BlockMember {
    std::string name;  // without "[0]" for an array
    GLint offset = 0, type = 0, count = 1, array_stride = 0, matrix_stride = 0;
    bool operator==(const BlockMember&) const = default;
};
struct BlockLayout {
    GLint size = 0;  // 0: the program has no such block
    std::vector<BlockMember> members;
    bool operator==(const BlockLayout&) const = default;
    explicit operator bool() const { return size > 0; }
};
// The layout of block `name` in `program` (empty when it has none).
BlockLayout query_block_layout(GLuint program, const char* name);

}  // namespace furlab
