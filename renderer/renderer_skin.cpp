// renderer_skin.cpp: posing a skinned model once a frame, before any pass draws it.
// The joints' matrices (geometry/skeleton.hpp's pose, on the CPU: a few hundred at most)
// go into a small float texture; skin.vert moves every vertex of the bind pose by
// them, and transform feedback captures the result into the mesh's posed buffer,
// which the shells, the fins, the shadow and opacity maps and the march then read
// (GpuMesh::show_pose). The posed vertices are read back once for what the CPU picks
// each frame from the mesh's shape: the silhouette's fins and the front faces.
// The same clip and time as the last frame pose nothing again.
//
// The fur's inertia on a moving skin: each root's drag is where the skin put it a
// moment ago less where it is now, the clip posed at t - damping / stiffness too. That
// is the lagging frame's own steady lag (geometry/fur_dynamics.hpp: a steady motion
// trails by damping / stiffness times its speed), so a swinging tail's fur trails more
// than the body's, weighted by the skin as the roots are; and, a function of the
// clip's time alone, it is the same bit for bit in every render of that frame. What it
// leaves out is the swing back after a stop.
// Not here: what a clip is or how it is read (geometry/skeleton*.cpp).
#include "renderer/renderer.hpp"
#include "renderer/renderer_parts.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

namespace furlab {

void Renderer::pose_model(Model& model, const Look& params, double time) {
    GpuMesh& gpu = model.gpu;
    if (!gpu.skinned()) return;
    const Skeleton& skeleton = gpu.mesh().skeleton;
    const int clip = params.scene.animation;
    if (clip < 0 || clip >= static_cast<int>(skeleton.clips.size())) {
        if (clip >= 0)
            notes_.push_back("the model has " + std::to_string(skeleton.clips.size()) + " clips: clip " +
                             std::to_string(clip) + " is not one of them; drawn in its bind pose");
        if (gpu.showing_pose()) {
            gpu.show_pose(false);
            gpu.rest_faces();
            model.edges.pose(nullptr, nullptr);
        }
        return;
    }
    const Clip& c = skeleton.clips[static_cast<size_t>(clip)];
    const double speed = params.scene.animation_speed, at = params.scene.animation_time + time * speed;
    const double t = clip_time(c, at, true);
    // The drag's moment ago, in the clip's time (none when it holds still or the fur
    // has no inertia).
    const double behind = params.motion.inertia > 0 && speed > 0
                              ? speed * params.motion.damping / std::max(params.motion.stiffness, 1e-3f)
                              : 0.0;
    const double t_behind = clip_time(c, at - behind, true);
    if (gpu.showing_pose() && model.posed_clip == clip && model.posed_time == t && model.posed_behind == t_behind)
        return;
    const ShaderProgram& skin = fixed_[index_of(ProgramId::skin)];
    if (!skin) {
        notes_.push_back("the skinning program (skin.vert) did not build: the model is drawn in its bind pose");
        return;
    }
    std::vector<glm::mat4> matrices, earlier;
    pose(skeleton, clip, t, matrices);
    pose(skeleton, clip, t_behind, earlier);
    const GLsizei joints = static_cast<GLsizei>(matrices.size());
    matrices.insert(matrices.end(), earlier.begin(), earlier.end());  // rows J..2J-1
    if (!model.joint_matrices) model.joint_matrices = gl::make_texture();
    glActiveTexture(GL_TEXTURE0 + kJointUnit);
    glBindTexture(GL_TEXTURE_2D, model.joint_matrices.get());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, 4, 2 * joints, 0, GL_RGBA, GL_FLOAT,
                 glm::value_ptr(matrices[0]));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glUseProgram(skin.id());
    glUniform1i(skin.uniform("u_joint_matrices"), kJointUnit);
    glUniform1i(skin.uniform("u_joint_count"), joints);
    const GLsizei count = static_cast<GLsizei>(gpu.mesh().vertices.size());
    // A draw needs a complete framebuffer even with the rasterizer off (a surfaceless
    // context has none of its own): a 1x1 one, the caller's bound again after.
    if (!model.skin_fbo) {
        model.skin_fbo = gl::make_framebuffer();
        model.skin_pixel = gl::make_renderbuffer();
        glBindRenderbuffer(GL_RENDERBUFFER, model.skin_pixel.get());
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 1, 1);
        glBindFramebuffer(GL_FRAMEBUFFER, model.skin_fbo.get());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, model.skin_pixel.get());
    }
    GLint caller_fbo = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &caller_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, model.skin_fbo.get());
    glEnable(GL_RASTERIZER_DISCARD);
    glBindVertexArray(gpu.skin_input());
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, gpu.posed_buffer());
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, count);
    glEndTransformFeedback();
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    glDisable(GL_RASTERIZER_DISCARD);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(caller_fbo));
    glBindVertexArray(0);
    std::vector<PosedVertex> read(static_cast<size_t>(count));
    glBindBuffer(GL_ARRAY_BUFFER, gpu.posed_buffer());
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(read.size() * sizeof(PosedVertex)), read.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    model.posed.resize(read.size());
    model.posed_lag.resize(read.size());
    for (size_t i = 0; i < read.size(); ++i) {
        model.posed[i] = read[i].vertex;
        model.posed_lag[i] = read[i].lag;
    }
    gpu.pose_faces(model.posed);
    model.edges.pose(&model.posed, &model.posed_lag);
    gpu.show_pose(true);
    model.posed_clip = clip;
    model.posed_time = t;
    model.posed_behind = t_behind;
}

const std::vector<Vertex>* Renderer::posed_vertices(const Look& params, double time,
                                                    const std::vector<glm::vec3>** drags) {
    Model& model = model_for(params);
    pose_model(model, params, time);
    if (drags) *drags = model.gpu.showing_pose() ? &model.posed_lag : nullptr;
    return model.gpu.showing_pose() ? &model.posed : nullptr;
}

}  // namespace furlab
