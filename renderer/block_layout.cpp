// block_layout.cpp: the driver's layout of a uniform block (see header).
#include "renderer/block_layout.hpp"

#include <algorithm>

namespace furlab {

BlockLayout query_block_layout(GLuint program, const char* name) {
    BlockLayout layout;
    const GLuint index = glGetUniformBlockIndex(program, name);
    if (index == GL_INVALID_INDEX) return layout;
    glGetActiveUniformBlockiv(program, index, GL_UNIFORM_BLOCK_DATA_SIZE, &layout.size);
    GLint count = 0;
    glGetActiveUniformBlockiv(program, index, GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS, &count);
    std::vector<GLint> ids(static_cast<size_t>(count));
    if (count > 0) glGetActiveUniformBlockiv(program, index, GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES, ids.data());
    std::vector<GLuint> uids(ids.begin(), ids.end());
    auto query = [&](GLenum what) {
        std::vector<GLint> v(uids.size());
        if (!uids.empty()) glGetActiveUniformsiv(program, static_cast<GLsizei>(uids.size()), uids.data(), what, v.data());
        return v;
    };
    const auto offsets = query(GL_UNIFORM_OFFSET), types = query(GL_UNIFORM_TYPE), sizes = query(GL_UNIFORM_SIZE),
               strides = query(GL_UNIFORM_ARRAY_STRIDE), mstrides = query(GL_UNIFORM_MATRIX_STRIDE);
    for (size_t i = 0; i < uids.size(); ++i) {
        char buf[256] = {};
        GLsizei len = 0;
        glGetActiveUniformName(program, uids[i], sizeof buf, &len, buf);
        std::string n(buf, static_cast<size_t>(len));
        if (n.ends_with("[0]")) n.resize(n.size() - 3);
        layout.members.push_back({n, offsets[i], types[i], sizes[i], strides[i], mstrides[i]});
    }
    std::sort(layout.members.begin(), layout.members.end(),
              [](const BlockMember& a, const BlockMember& b) { return a.offset < b.offset; });
    return layout;
}

}  // namespace furlab
