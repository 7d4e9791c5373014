// renderer.cpp: creating the Renderer and drawing a frame (see header): the base
// surface and the shells here, the other passes in their own files (renderer_parts.hpp
// lists them). Which programs exist is the program table's business
// (program_table.hpp), not this file's.
#include "renderer/renderer_parts.hpp"
#include "geometry/orientation.hpp"
#include "assets/image_io.hpp"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>

namespace furlab {

Renderer::Renderer(const AssetCache& assets) : assets_(&assets) {}
Renderer::~Renderer() = default;
Renderer::FileModel::FileModel() = default;
Renderer::FileModel::~FileModel() = default;

std::unique_ptr<Renderer> Renderer::create(const std::filesystem::path& dir,
                                           std::vector<ShaderDiagnostic>& diagnostics, const AssetCache& assets) {
    // An image's header is judged against this GL's texture size too, before the
    // cache decodes it.
    GLint gl_max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &gl_max);
    if (gl_max > 0) set_max_image_side(gl_max);
    std::unique_ptr<Renderer> r(new Renderer(assets));
    r->shader_dir_ = dir;
    // Build the default variant now, so a broken shader is reported at once.
    bool ok = r->programs_for(Look{}, diagnostics) != nullptr;
    for (const ProgramInfo& info : kProgramTable) {
        if (info.variants) continue;
        ShaderProgram& p = r->fixed_[index_of(info.id)];
        p = build_program(info, dir, {}, diagnostics);
        ok &= static_cast<bool>(p);
    }
    if (!ok) return nullptr;
    r->scan_shader_params(r->variants_.begin()->second);

    r->empty_vao_ = gl::make_vertex_array();
    r->polygon_vao_ = gl::make_vertex_array();
    r->polygon_vbo_ = gl::make_buffer();
    glBindVertexArray(r->polygon_vao_.get());
    glBindBuffer(GL_ARRAY_BUFFER, r->polygon_vbo_.get());
    const float corners[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
    glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindVertexArray(0);
    return r;
}

bool Renderer::animated(const Look& asked) {
    std::vector<ShaderDiagnostic> diags;
    // The variant the frame draws with, the model's colour texture included.
    const std::optional<Look> patched = with_model_maps(asked, model_for(asked));
    const Look& params = patched ? *patched : asked;
    const ProgramSet* progs = programs_for(params, diags);
    if (!progs) return false;
    // Fins are drawn for fins, and for the polygon on a model other than the sphere.
    const bool fins = params.view.silhouette != Silhouette::none;
    const bool polygon = params.view.silhouette == Silhouette::background_polygon;
    const bool march = params.view.method == Method::march;
    auto reads_time_in = [&](const ProgramSet& set) {
        auto reads_time = [&](ProgramId id) { return program(set, id).uniform("u_time") >= 0; };
        return reads_time(ProgramId::shell) || (march && reads_time(ProgramId::march)) ||
               (fins && reads_time(ProgramId::fin)) || (polygon && reads_time(ProgramId::background_polygon));
    };
    if (reads_time_in(*progs)) return true;
    // Each further coat has its own variant, which may read the time where the first's does not.
    for (int c = 1; c < coat_count(params); ++c)
        if (const ProgramSet* coat = programs_for(coat_params(params, c), diags); coat && reads_time_in(*coat))
            return true;
    return false;
}

Renderer::Model& Renderer::model_for(const Look& params) {
    // Meshes are built on first use: a render of the sphere never pays for the teapot.
    // A deferred file (being imported on the editor's worker) is the sphere meanwhile.
    const std::string& path = params.scene.model_path;
    if (params.scene.model == furlab::Model::file && !assets_->deferred(path)) {
        if (const ModelAsset* asset = assets_->model(path)) {
            FileModel& slot = files_[path];
            if (!slot.model || slot.id != asset->id) {
                slot.model = std::make_unique<Model>(asset->mesh, SilhouetteEdges::Adjacency(asset->adjacency));
                slot.id = asset->id;
            }
            return *slot.model;
        }
        const std::string* error = assets_->model_error(path);
        notes_.push_back((error ? *error : path + ": not loaded") + "; drawing the sphere");
    }
    if (params.scene.model == furlab::Model::teapot) {
        if (!teapot_) teapot_ = std::make_unique<Model>(make_teapot());
        return *teapot_;
    }
    if (!sphere_) sphere_ = std::make_unique<Model>(make_sphere());
    return *sphere_;
}

GpuMesh& Renderer::mesh_for(const Look& params) { return model_for(params).gpu; }

Camera Renderer::default_camera(const Look& params, float aspect) {
    const Camera c;
    return framed_camera(params, aspect, c.yaw, c.pitch, glm::mat4(1.0f));
}

Camera Renderer::framed_camera(const Look& params, float aspect, float yaw, float pitch, const glm::mat4& turn) {
    const Mesh& m = mesh_for(params).mesh();
    // The model as it stands (up axis, rotation): a model turned on its side is framed
    // as it is seen.
    const glm::mat3 pose(turn * orientation(params));
    std::vector<glm::vec3> tips;
    tips.reserve(m.vertices.size());
    const float reach = fur_reach(params);
    for (const Vertex& v : m.vertices) tips.push_back(pose * (v.position + v.normal * reach));
    return frame_points(tips, aspect, yaw, pitch);
}

Renderer::Sphere Renderer::model_sphere(const Look& params) {
    const Model& m = model_for(params);
    return {glm::vec3(orientation(params) * glm::vec4(m.box.center(), 1.0f)), m.radius};
}

const Mesh& Renderer::cpu_mesh_for(const Look& params) { return model_for(params).gpu.mesh(); }

glm::mat4 Renderer::orientation(const Look& params) {
    return model_orientation(params.scene.up_axis, model_for(params).gpu.mesh().up_axis, params.scene.model_rotation);
}

void Renderer::draw_layers(GpuMesh& mesh, const Look& params, const glm::mat4& view_proj, const glm::vec3& eye,
                           int first_layer, int layer_count, bool blend) {
    update_noise(params);
    std::vector<ShaderDiagnostic> diags;
    const ProgramSet* progs = programs_for(params, diags);
    if (!progs) return;
    bind_maps(params);
    bind_environment(params);
    const ShaderProgram& shell = program(*progs, ProgramId::shell);
    upload_frame_block(shell, params, view_proj, eye, glm::mat4(1.0f));
    add_coat_block(shell, params);
    blocks_.upload_coats();
    use(shell, 0, params, 0.0);
    glUniform1i(shell.uniform("u_pass"), first_layer == 0 ? 0 : 1);
    glUniform1i(shell.uniform("u_first_layer"), first_layer);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    if (blend) glEnable(GL_BLEND);
    else glDisable(GL_BLEND);
    mesh.bind_full();
    glDrawElementsInstanced(GL_TRIANGLES, mesh.full_index_count(), GL_UNSIGNED_INT, nullptr, layer_count);
    glBindVertexArray(0);
}

void Renderer::draw(const Look& asked, const Camera& asked_camera, double time, const RenderTarget& target,
                    const glm::mat4& turn, const MotionLag& lag) {
    notes_.clear();
    interrupted_ = false;
    // Reset on every way out, so draw_layers() and the next draw never see it.
    struct LagScope {
        MotionLag& held;
        ~LagScope() { held = MotionLag{}; }
    } lag_scope{lag_};
    lag_ = lag;
    if (target.width() < 1 || target.height() < 1) {
        // A target never made (or whose create() failed) has no framebuffer to bind.
        notes_.push_back("nothing drawn: the render target has no pixels (" + std::to_string(target.width()) + "x" +
                         std::to_string(target.height()) + ")");
        return;
    }
    // The model first (posed, if it moves): its colour texture can stand in for
    // color_map, which selects the variant.
    Model& model = model_for(asked);
    pose_model(model, asked, time);
    // The look's own orientation (up axis, rotation) first, then the caller's turn.
    const glm::mat4 model_matrix = turn * orientation(asked);
    const Camera camera = with_clip_planes(asked_camera, glm::vec3(model_matrix * glm::vec4(model.box.center(), 1.0f)),
                                           model.radius + fur_reach(asked));
    std::optional<Look> patched = with_model_maps(asked, model);
    if (asked.scene.light_follows_camera) {  // the lights are in the view's space: turned to the world's
        if (!patched) patched = asked;
        const glm::mat3 to_world(glm::inverse(camera.view()));
        patched->scene.light_dir = to_world * asked.scene.light_dir;
        patched->scene.fill_dir = to_world * asked.scene.fill_dir;
        patched->scene.rim_dir = to_world * asked.scene.rim_dir;
    }
    // An environment file the cache does not hold (missing, or not an .hdr): lit by the
    // constant ambient, and the note says why.
    if (std::string error; asked.scene.environment != Environment::none && !assets_->environment(asked, error)) {
        if (!patched) patched = asked;
        patched->scene.environment = Environment::none;
        notes_.push_back(error + "; lighting without the environment");
    }
    const Look& params = patched ? *patched : asked;
    // Several coats, or the one hidden: drawn layer by layer (renderer_coats.cpp). A
    // one-coat look draws as it did before coats.
    const bool stacked = coat_count(params) > 1 || !params.coats[0].visible;
    std::vector<ShaderDiagnostic> diags;
    const ProgramSet* progs = programs_for(params, diags);
    // Every way out of here ends the frame's timing (its open pass).
    timer_.begin_frame();
    struct FrameScope {
        PassTimer& timer;
        ~FrameScope() { timer.end_frame(); }
    } frame_scope{timer_};
    if (!progs) {
        for (const ShaderDiagnostic& d : diags) notes_.push_back(d.to_string());
        target.bind();
        glClearColor(params.scene.background.r, params.scene.background.g, params.scene.background.b, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        return;
    }
    const ShaderProgram& shell = program(*progs, ProgramId::shell);
    GpuMesh& mesh = model.gpu;
    update_noise(params);
    bind_maps(params);
    bind_environment(params);
    // 0. The key light's shadow and opacity maps, before the frame's blocks are uploaded
    //    (the ground catches the model's shadow, shadows on or off).
    const bool self_shadow = params.scene.self_shadow > 0, shadow_map = params.scene.shadows || params.scene.ground;
    if (shadow_map || self_shadow) frame_key_light(model, params, model_matrix);
    if (shadow_map) {
        timer_.begin("shadow");
        draw_shadow_map(model, params, model_matrix, time);
    }
    if (self_shadow) {
        timer_.begin("self-shadow");
        draw_opacity_map(model, params, model_matrix, time);
    }

    // With post-processing the scene goes to an offscreen target whose alpha keeps the
    // model's coverage (cleared to 0) for the contour mask; without, straight to the
    // target, kept opaque. Linear lighting always has one: the grade is its last step.
    const bool linear = params.view.lighting_space == LightingSpace::linear;
    bool post = params.view.blur != Blur::none || params.view.antialias || linear;
    // Anti-aliasing blends the shells in 16 bits a channel (see ColorDepth). The march
    // composites its layers in the shader, in float, and writes each pixel once: 8 bits.
    const bool march = params.view.method == Method::march;
    const ColorDepth depth = linear ? ColorDepth::half_float
                             : params.view.antialias && !march ? ColorDepth::bits16 : ColorDepth::bits8;
    if (std::string err; post && !prepare_post_targets(target, depth, err)) {
        // Drawn straight into the target instead: the frame without its filter beats
        // no frame, and the note says why.
        notes_.push_back("post-processing skipped: cannot make its offscreen targets: " + err);
        post = false;
    }
    const RenderTarget& scene = post ? scene_ : target;
    scene.bind();
    // In linear light the fur is premultiplied over black, and the post pass puts it
    // over the background as the panel shows its colour (renderer_post.cpp).
    const glm::vec3 clear = post && linear ? glm::vec3(0.0f) : params.scene.background;
    glClearColor(clear.r, clear.g, clear.b, post ? 0.0f : 1.0f);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const float aspect = static_cast<float>(target.width()) / static_cast<float>(target.height());
    const glm::mat4 view = camera.view(), projection = camera.projection(aspect);
    const glm::mat4 view_proj = projection * view;
    const glm::vec3 eye = camera.eye();
    const glm::vec3 eye_model = glm::vec3(glm::inverse(model_matrix) * glm::vec4(eye, 1.0f));

    // The frame's blocks: the look's frame block, coat block 0 the look as one coat
    // (its skin, and everything of a one-coat look), then one per coat drawn.
    std::vector<CoatPass> coats;
    upload_frame_block(shell, params, view_proj, eye, model_matrix);
    add_coat_block(shell, params);
    if (stacked) {
        coats = coat_passes(params, model);
        for (const CoatPass& c : coats) add_coat_block(program(*c.programs, ProgramId::shell), c.params);
    }
    blocks_.upload_coats();
    use(shell, 0, params, time);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);

    // 1. Base surface: opaque, writes the depth that rejects every shell fragment
    //    hidden behind the model before it is shaded.
    glDisable(GL_BLEND);
    timer_.begin("base");
    glUniform1i(shell.uniform("u_pass"), 0);
    glUniform1i(shell.uniform("u_first_layer"), 0);
    mesh.bind_full();
    glDrawElements(GL_TRIANGLES, mesh.full_index_count(), GL_UNSIGNED_INT, nullptr);
    // Hand the base to the rasteriser now: on llvmpipe the shells' vertex and binning work
    // (one thread) then overlaps the base's shading; 14 -> 19 fps at 640x480.
    glFlush();

    glEnable(GL_BLEND);
    // Colour blends over; alpha accumulates coverage (1 - product of transparencies).
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    if (params.scene.ground) {
        timer_.begin("ground");
        draw_ground(model, params, model_matrix, eye);
        use(shell, 0, params, time);
    }

    Silhouette silhouette = static_cast<Silhouette>(params.view.silhouette);
    if (silhouette == Silhouette::background_polygon && params.scene.model != furlab::Model::sphere) {
        notes_.push_back("silhouette=background_polygon works on the sphere only (as in the report); "
                         "drawing fins for the " + format_value(*find_field("model"), params));
        silhouette = Silhouette::fins;
    }
    // 2. Shells 1..N: one instanced draw of the front-facing triangles, inner shell
    //    first (GL keeps instance order, so blending composites outwards correctly);
    //    or, marched, one pass over the outermost shell (renderer_march.cpp).
    if (params.view.shells > 0 && march && stacked && coats_marchable(coats)) {
        timer_.begin("march");
        draw_coat_march(model, coats, scene, view_proj, time);
    } else if (params.view.shells > 0 && march) {
        timer_.begin("march");
        draw_march(model, program(*progs, ProgramId::march), params, scene, view_proj, time, MarchSlab{});
    } else if (params.view.shells > 0 && stacked) {
        timer_.begin("shells");
        mesh.bind_front();
        const GLsizei count = mesh.select_front(eye_model, kFrontMargin);
        draw_coat_shells(mesh, coats, count, time);
    } else if (params.view.shells > 0) {
        timer_.begin("shells");
        mesh.bind_front();
        GLsizei count = mesh.select_front(eye_model, kFrontMargin);
        glUniform1i(shell.uniform("u_pass"), 1);
        // With a stop check (a long render from the command line) the shells go in
        // batches, each finished before the check, so Ctrl+C is seen within a batch
        // at any size; the same fragments in the same order, so the same pixels.
        const int batch = stop_ ? kStopCheckShells : params.view.shells;
        for (int first = 1; first <= params.view.shells; first += batch) {
            glUniform1i(shell.uniform("u_first_layer"), first);
            glDrawElementsInstanced(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr,
                                    std::min(batch, params.view.shells - first + 1));
            if (!stop_ || first + batch > params.view.shells) continue;
            glFinish();
            if (stop_()) {
                interrupted_ = true;
                break;
            }
        }
    }

    // 3. The seed's background polygon (its depth is the sphere's centre plane, so the
    //    base hides it except around the contour, where it blends into the shells'
    //    fringe as the fins do), or fins on the silhouette edges.
    if (silhouette == Silhouette::background_polygon) {
        timer_.begin("background polygon");
        // Of several coats, the longest's: the polygon stands for the contour's fur.
        const CoatPass* longest = nullptr;
        size_t longest_coat = 0;
        for (size_t c = 0; c < coats.size(); ++c)
            if (!longest || coats[c].params.coats[0].length > longest->params.coats[0].length) {
                longest = &coats[c];
                longest_coat = 1 + c;
            }
        const Look& with = longest ? longest->params : params;
        const ShaderProgram& polygon = program(longest ? *longest->programs : *progs, ProgramId::background_polygon);
        use(polygon, longest_coat, with, time);
        if (longest) bind_maps(with);
        draw_background_polygon(polygon, with, camera, model_matrix);
    }
    if (silhouette == Silhouette::fins && !stacked) {
        timer_.begin("fins");
        use(program(*progs, ProgramId::fin), 0, params, time);
        draw_fins(model, eye_model);
    } else if (silhouette == Silhouette::fins) {
        // Each coat's fins, shortest first, so the longer coat's stand over them; the
        // silhouette edges are found once.
        timer_.begin("fins");
        std::vector<size_t> by_length;
        for (size_t c = 0; c < coats.size(); ++c) by_length.push_back(c);
        std::stable_sort(by_length.begin(), by_length.end(),
                         [&](size_t a, size_t b) { return coats[a].params.coats[0].length < coats[b].params.coats[0].length; });
        for (size_t i = 0; i < by_length.size(); ++i) {
            const CoatPass& c = coats[by_length[i]];
            use(program(*c.programs, ProgramId::fin), 1 + by_length[i], c.params, time);
            bind_maps(c.params);
            draw_fins(model, eye_model, i == 0);
        }
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glBindVertexArray(0);

    // 4. Post, inside the rectangle the model with its fur (strands bend, they never
    //    reach further than their length) can cover.
    if (post) {
        timer_.begin("post");
        const int w = target.width(), h = target.height();
        const glm::vec3 reach(fur_reach(params));
        const PixelRect box = projected_box(model.box.min - reach, model.box.max + reach, view_proj * model_matrix, w, h);
        const glm::vec3 center_view = glm::vec3(view * model_matrix * glm::vec4(model.box.center(), 1.0f));
        const PixelRect ball = projected_ball(center_view, model.radius + fur_reach(params), projection, w, h);
        post_process(params, scene, target, intersect(box, ball), view_proj);
    }
}

}  // namespace furlab
