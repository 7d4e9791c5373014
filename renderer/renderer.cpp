// renderer.cpp: the passes of a frame (see header).
#include "renderer/renderer.hpp"

#include "renderer/coverage.hpp"
#include "renderer/noise.hpp"
#include "renderer/param_uniforms.hpp"
#include "renderer/screen_rect.hpp"
#include "renderer/shader_files.hpp"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace furlab {
namespace {

// Triangles this far (cosine) past edge-on are still submitted for the shells: the
// shell offset can turn a silhouette triangle towards the camera.
constexpr float kFrontMargin = 0.3f;
// Texture units.
constexpr GLint kNoiseUnit = 1;
// The contour filter of `antialias` when no blur is asked for: a Gaussian of this
// sigma along the contour only (the shells' polygon edges alias there).
constexpr float kContourSigma = 0.7f;

}  // namespace

struct Renderer::Model {
    explicit Model(const Mesh& mesh) : gpu(mesh), edges(gpu.mesh()) {
        vao = gl::make_vertex_array();
        vbo = gl::make_buffer();
        glBindVertexArray(vao.get());
        glBindBuffer(GL_ARRAY_BUFFER, vbo.get());
        const auto stride = static_cast<GLsizei>(sizeof(FinVertex));
        auto attr = [&](GLuint loc, GLint n, size_t offset) {
            glEnableVertexAttribArray(loc);
            glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offset));
        };
        attr(0, 3, offsetof(FinVertex, vertex) + offsetof(Vertex, position));
        attr(1, 3, offsetof(FinVertex, vertex) + offsetof(Vertex, normal));
        attr(2, 4, offsetof(FinVertex, vertex) + offsetof(Vertex, tangent));
        attr(3, 2, offsetof(FinVertex, vertex) + offsetof(Vertex, uv));
        attr(4, 1, offsetof(FinVertex, height));
        glBindVertexArray(0);
        box = mesh.bounds();
        for (const Vertex& v : mesh.vertices) radius = std::max(radius, glm::length(v.position - box.center()));
    }
    GpuMesh gpu;
    SilhouetteEdges edges;
    gl::VertexArray vao;  // fins
    gl::Buffer vbo;
    std::vector<FinVertex> fins;
    // The mesh's box and a ball round it, for the post passes' scissor.
    Bounds box;
    float radius = 0.0f;  // of the ball round the box's centre
};

Renderer::~Renderer() = default;

std::unique_ptr<Renderer> Renderer::create(const std::filesystem::path& dir,
                                           std::vector<ShaderDiagnostic>& diagnostics) {
    std::unique_ptr<Renderer> r(new Renderer());
    r->shader_dir_ = dir;
    // Build the default variant now, so a broken shader is reported at once.
    bool ok = r->programs_for(FurParams{}, diagnostics) != nullptr;
    r->polygon_ = ShaderProgram::from_files(dir / "background_polygon.vert", dir / "background_polygon.frag",
                                            diagnostics);
    r->blur_ = ShaderProgram::from_files(dir / "post.vert", dir / "blur.frag", diagnostics);
    if (!ok || !r->polygon_ || !r->blur_) return nullptr;
    const Programs& built = r->variants_.begin()->second;
    r->scan_shader_params(built.shell, built.fin);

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

const Renderer::Programs* Renderer::programs_for(const FurParams& params,
                                                 std::vector<ShaderDiagnostic>& diagnostics) {
    const unsigned key = variant_key(params);
    if (auto it = variants_.find(key); it != variants_.end()) return &it->second;
    Programs p = build_programs(params, diagnostics);
    if (!p.shell || !p.fin) return nullptr;
    return &variants_.emplace(key, std::move(p)).first->second;
}

Renderer::Programs Renderer::build_programs(const FurParams& params, std::vector<ShaderDiagnostic>& diagnostics) const {
    const std::string defines = variant_defines(params);
    Programs p;
    p.shell = ShaderProgram::from_files(shader_dir_ / "shell.vert", shader_dir_ / "shell.frag", diagnostics, {}, defines);
    p.fin = ShaderProgram::from_files(shader_dir_ / "fin.vert", shader_dir_ / "fin.frag", diagnostics, {}, defines);
    return p;
}

bool Renderer::reload_shaders(const FurParams& current, std::vector<ShaderDiagnostic>& diagnostics,
                              const std::filesystem::path& dir) {
    const std::filesystem::path previous = shader_dir_;
    shader_dir_ = dir;
    if (reload_shaders(current, diagnostics)) return true;
    shader_dir_ = previous;  // later variants still build from the last good folder
    return false;
}

bool Renderer::reload_shaders(const FurParams& current, std::vector<ShaderDiagnostic>& diagnostics) {
    // Only the variant in use is built now (the next frame needs it, and the reload's
    // latency is the artist's wait); the others are rebuilt from the new files when
    // next asked for. A program whose files did not change is kept: rebuilding it
    // would cost a compile now and, on llvmpipe, another at its first draw.
    const std::string defines = variant_defines(current);
    auto it = variants_.find(variant_key(current));
    Programs* old = it == variants_.end() ? nullptr : &it->second;
    struct Slot {
        ShaderProgram* old;
        std::filesystem::path vert, frag;
        std::string defines;
        ShaderProgram fresh;
        bool keep = false;
    };
    std::array<Slot, 4> slots{{
        {old ? &old->shell : nullptr, shader_dir_ / "shell.vert", shader_dir_ / "shell.frag", defines, {}},
        {old ? &old->fin : nullptr, shader_dir_ / "fin.vert", shader_dir_ / "fin.frag", defines, {}},
        {&polygon_, shader_dir_ / "background_polygon.vert", shader_dir_ / "background_polygon.frag", "", {}},
        {&blur_, shader_dir_ / "post.vert", shader_dir_ / "blur.frag", "", {}},
    }};
    bool ok = true;
    for (Slot& slot : slots) {
        slot.keep = slot.old && slot.old->built_from(slot.vert, slot.frag, slot.defines);
        if (slot.keep) continue;
        slot.fresh = ShaderProgram::from_files(slot.vert, slot.frag, diagnostics, {}, slot.defines);
        ok &= static_cast<bool>(slot.fresh);
    }
    if (!ok) return false;  // the programs in use stay as they are
    auto take = [](Slot& slot) { return slot.keep ? std::move(*slot.old) : std::move(slot.fresh); };
    Programs fresh{take(slots[0]), take(slots[1])};
    polygon_ = take(slots[2]);
    blur_ = take(slots[3]);
    scan_shader_params(fresh.shell, fresh.fin);
    variants_.clear();
    variants_.emplace(variant_key(current), std::move(fresh));
    last_reload_kept_ = 0;
    for (const Slot& slot : slots) last_reload_kept_ += slot.keep ? 1 : 0;
    return true;
}

bool Renderer::animated(const FurParams& params) {
    std::vector<ShaderDiagnostic> diags;
    const Programs* progs = programs_for(params, diags);
    if (!progs) return false;
    // Fins are drawn for fins, and for the polygon on a model other than the sphere.
    const bool fins = params.silhouette != static_cast<int>(Silhouette::none);
    const bool polygon = params.silhouette == static_cast<int>(Silhouette::background_polygon);
    return progs->shell.uniform("u_time") >= 0 || (fins && progs->fin.uniform("u_time") >= 0) ||
           (polygon && polygon_.uniform("u_time") >= 0);
}

Renderer::Model& Renderer::model_for(const FurParams& params) {
    // Meshes are built on first use: a render of the sphere never pays for the teapot.
    if (params.model == static_cast<int>(furlab::Model::teapot)) {
        if (!teapot_) teapot_ = std::make_unique<Model>(make_teapot());
        return *teapot_;
    }
    if (!sphere_) sphere_ = std::make_unique<Model>(make_sphere());
    return *sphere_;
}

GpuMesh& Renderer::mesh_for(const FurParams& params) { return model_for(params).gpu; }

Camera Renderer::default_camera(const FurParams& params, float aspect) {
    const Mesh& m = mesh_for(params).mesh();
    std::vector<glm::vec3> tips;
    tips.reserve(m.vertices.size());
    for (const Vertex& v : m.vertices) tips.push_back(v.position + v.normal * params.length);
    return frame_points(tips, aspect);
}

void Renderer::update_noise(const FurParams& params) {
    // The texture depends on its size and the seed only; the frequency enters through
    // the size rule, so a frequency drag regenerates it only when the size changes.
    int size = params.noise_size == 0 ? auto_noise_size(params.frequency) : std::max(16, params.noise_size);
    if (noise_ && size == noise_size_ && params.noise_seed == noise_seed_) return;
    NoiseImage img = make_noise(size, static_cast<uint32_t>(params.noise_seed));
    if (!noise_) noise_ = gl::make_texture();
    glActiveTexture(GL_TEXTURE0 + kNoiseUnit);
    glBindTexture(GL_TEXTURE_2D, noise_.get());
    // 8 bits a channel, stored as (n + 1) / 2: llvmpipe filters unorm8 textures several
    // times faster than float ones, and the noise only needs to be smooth (filtering
    // interpolates between texels in more than 8 bits).
    std::vector<uint8_t> texels(static_cast<size_t>(img.size) * img.size * 4, 255);
    for (size_t i = 0, n = static_cast<size_t>(img.size) * img.size; i < n; ++i)
        for (size_t c = 0; c < 3; ++c)
            texels[4 * i + c] = static_cast<uint8_t>(std::lround(std::clamp(img.rgb[3 * i + c] * 0.5f + 0.5f, 0.0f, 1.0f) * 255.0f));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.size, img.size, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glActiveTexture(GL_TEXTURE0);
    noise_size_ = img.size;
    noise_seed_ = params.noise_seed;
}

void Renderer::use(const ShaderProgram& prog, const FurParams& p, const glm::mat4& view_proj, const glm::vec3& eye,
                   const glm::mat4& model_matrix, double time) {
    glUseProgram(prog.id());
    upload_field_uniforms(prog, p);
    upload_shader_params(prog, p);
    // The s term's frequency, rounded so the pattern closes where s wraps (fur.glsl).
    glUniform1f(prog.uniform("u_frequency_s"), wrapped_s_frequency(p.frequency));
    glUniformMatrix4fv(prog.uniform("u_model_matrix"), 1, GL_FALSE, glm::value_ptr(model_matrix));
    glUniformMatrix4fv(prog.uniform("u_view_proj"), 1, GL_FALSE, glm::value_ptr(view_proj));
    glUniform3fv(prog.uniform("u_eye_pos"), 1, glm::value_ptr(eye));
    // Seconds wrap every hour: float time loses the wind's sub-frame precision past that.
    glUniform1f(prog.uniform("u_time"), static_cast<float>(std::fmod(time, 3600.0)));
    glUniform1i(prog.uniform("u_noise_texture"), kNoiseUnit);
    glUniform1i(prog.uniform("u_noise_cells"), noise_cells(noise_size_ > 0 ? noise_size_ : 16));
    // The tables depend on four parameters only: rebuilt when one of them changes, not
    // for every program every frame.
    const std::array<float, 4> key{static_cast<float>(p.shells), p.sharpness, p.density, p.normal_tilt};
    if (key != subpixel_key_) {
        subpixel_ = subpixel_tables(p);
        subpixel_key_ = key;
    }
    const SubpixelTables& sub = subpixel_;
    glUniform1fv(prog.uniform("u_subpixel_alpha"), static_cast<GLsizei>(sub.layer_alpha.size()), sub.layer_alpha.data());
    glUniform1fv(prog.uniform("u_subpixel_mean"), static_cast<GLsizei>(sub.layer_mean.size()), sub.layer_mean.data());
    glUniform1f(prog.uniform("u_tilt_spread"), sub.tilt_spread);
}

void Renderer::scan_shader_params(const ShaderProgram& shell, const ShaderProgram& fin) {
    shader_params_.clear();
    shader_param_issues_.clear();
    for (const auto& file : list_shader_files(shader_dir_)) {
        std::string err;
        auto text = read_text_file(file, err);
        if (!text) continue;
        std::vector<ShaderParamIssue> issues;
        for (ShaderParamDecl& d : parse_shader_params(*text, file.string(), issues)) {
            // Declared but not read by the fur programs (unused, or compiled out):
            // nothing to show.
            if (shell.uniform(d.name) < 0 && fin.uniform(d.name) < 0) continue;
            bool dup = std::any_of(shader_params_.begin(), shader_params_.end(),
                                   [&](const ShaderParamDecl& o) { return o.name == d.name; });
            if (dup) continue;  // an include seen by both stages declares it once
            shader_params_.push_back(std::move(d));
        }
        for (const ShaderParamIssue& i : issues) shader_param_issues_.push_back(i.to_string());
    }
}

void Renderer::upload_shader_params(const ShaderProgram& prog, const FurParams& p) const {
    for (const ShaderParamDecl& d : shader_params_) {
        GLint loc = prog.uniform(d.name);
        if (loc < 0) continue;
        ShaderParamValue v = shader_param_value(d, p.shader_params);
        switch (d.kind) {
        case ShaderParamKind::Float: glUniform1f(loc, v.numbers[0]); break;
        case ShaderParamKind::Color: glUniform3fv(loc, 1, v.numbers.data()); break;
        case ShaderParamKind::Toggle: glUniform1i(loc, v.numbers[0] != 0.0f ? 1 : 0); break;
        }
    }
}

void Renderer::draw_layers(GpuMesh& mesh, const FurParams& params, const glm::mat4& view_proj, const glm::vec3& eye,
                           int first_layer, int layer_count, bool blend) {
    update_noise(params);
    std::vector<ShaderDiagnostic> diags;
    const Programs* progs = programs_for(params, diags);
    if (!progs) return;
    const ShaderProgram& shell = progs->shell;
    use(shell, params, view_proj, eye, glm::mat4(1.0f), 0.0);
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

void Renderer::draw_fins(Model& m, const glm::vec3& eye_model) {
    m.edges.build_fins(eye_model, m.fins);
    if (m.fins.empty()) return;
    glBindVertexArray(m.vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, m.vbo.get());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.fins.size() * sizeof(FinVertex)), m.fins.data(),
                 GL_STREAM_DRAW);
    // Fins are seen from both sides.
    glDisable(GL_CULL_FACE);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(m.fins.size()));
    glEnable(GL_CULL_FACE);
}

void Renderer::draw_background_polygon(const FurParams& params, const Camera& camera, const glm::mat4& model_matrix) {
    const glm::mat4 view = camera.view();
    const glm::vec3 right(view[0][0], view[1][0], view[2][0]);
    const glm::vec3 up(view[0][1], view[1][1], view[2][1]);
    const glm::vec3 center = glm::vec3(model_matrix * glm::vec4(0, 0, 0, 1));
    // The unit sphere plus its fur; seen in perspective its contour lies a little
    // outside that radius in the centre plane.
    const float half = (1.0f + params.length) * 1.1f;
    glUniform3fv(polygon_.uniform("u_polygon_center"), 1, glm::value_ptr(center));
    glUniform3fv(polygon_.uniform("u_polygon_right"), 1, glm::value_ptr(right * half));
    glUniform3fv(polygon_.uniform("u_polygon_up"), 1, glm::value_ptr(up * half));
    glUniform1f(polygon_.uniform("u_polygon_radius"), 1.0f);
    // The model's turn about the view axis and about the vertical: the fringe's sine
    // follows both, as the seed's two rotation variables did.
    glm::vec3 model_x = glm::vec3(model_matrix[0]);
    float phase = std::atan2(glm::dot(model_x, up), glm::dot(model_x, right)) + std::atan2(model_x.z, model_x.x);
    glUniform1f(polygon_.uniform("u_polygon_phase"), phase);
    glm::vec3 view_light = glm::mat3(view) * glm::normalize(params.light_dir);
    glUniform3fv(polygon_.uniform("u_view_light"), 1, glm::value_ptr(view_light));
    glDisable(GL_CULL_FACE);
    glBindVertexArray(polygon_vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glEnable(GL_CULL_FACE);
}

void Renderer::post_process(const FurParams& params, const RenderTarget& scene, const RenderTarget& out,
                            const PixelRect& model_rect) {
    std::string err;
    if (half_blurred_.width() != out.width() || half_blurred_.height() != out.height())
        half_blurred_.create(out.width(), out.height(), err);
    const bool full = params.blur == static_cast<int>(Blur::full);
    const float sigma = params.blur == static_cast<int>(Blur::none) ? kContourSigma : params.blur_radius;
    // Outside the model's rectangle the scene is background, and so is its blur: a
    // clear writes it. The filter runs where its kernel (blur.frag's tap count, and a
    // pixel of bilinear reach) can see the model; the horizontal pass also covers
    // the rows the vertical pass reads.
    const int reach = static_cast<int>(std::ceil(2.5f * std::max(sigma, 0.3f))) + 1;
    const PixelRect final_rect = model_rect.grown(reach, reach, out.width(), out.height());
    const PixelRect first_rect = model_rect.grown(reach, 2 * reach, out.width(), out.height());
    out.bind();
    glDisable(GL_SCISSOR_TEST);
    glClearColor(params.background.r, params.background.g, params.background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (final_rect.empty()) return;
    glEnable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glUseProgram(blur_.id());
    glUniform1f(blur_.uniform("u_blur_radius"), sigma);
    glUniform1i(blur_.uniform("u_edges_only"), full ? 0 : 1);
    glUniform1i(blur_.uniform("u_source"), 0);
    glUniform1i(blur_.uniform("u_sharp"), 2);
    glBindVertexArray(empty_vao_.get());
    // Horizontal pass into the intermediate target.
    half_blurred_.bind();
    glScissor(first_rect.x, first_rect.y, first_rect.width, first_rect.height);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, scene.color_texture());
    glUniform2f(blur_.uniform("u_direction"), 1.0f / static_cast<float>(out.width()), 0.0f);
    glUniform1i(blur_.uniform("u_final"), 0);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    // Vertical pass, mixed with the sharp frame by the mask, into the output.
    out.bind();
    glScissor(final_rect.x, final_rect.y, final_rect.width, final_rect.height);
    glBindTexture(GL_TEXTURE_2D, half_blurred_.color_texture());
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, scene.color_texture());
    glActiveTexture(GL_TEXTURE0);
    glUniform2f(blur_.uniform("u_direction"), 0.0f, 1.0f / static_cast<float>(out.height()));
    glUniform1i(blur_.uniform("u_final"), 1);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_SCISSOR_TEST);
    glBindVertexArray(0);
}

void Renderer::draw(const FurParams& params, const Camera& camera, double time, const RenderTarget& target,
                    const glm::mat4& model_matrix) {
    notes_.clear();
    std::vector<ShaderDiagnostic> diags;
    const Programs* progs = programs_for(params, diags);
    if (!progs) {
        for (const ShaderDiagnostic& d : diags) notes_.push_back(d.to_string());
        target.bind();
        glClearColor(params.background.r, params.background.g, params.background.b, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        return;
    }
    const ShaderProgram& shell = progs->shell;
    Model& model = model_for(params);
    GpuMesh& mesh = model.gpu;
    update_noise(params);

    // With post-processing the scene goes to an offscreen target whose alpha keeps the
    // model's coverage (cleared to 0) for the contour mask; without, straight to the
    // target, kept opaque.
    const bool post = params.blur != static_cast<int>(Blur::none) || params.antialias;
    std::string err;
    // Anti-aliasing blends the shells in 16 bits a channel (see ColorDepth).
    const ColorDepth depth = params.antialias ? ColorDepth::bits16 : ColorDepth::bits8;
    if (post && (scene_.width() != target.width() || scene_.height() != target.height() || scene_.color_depth() != depth))
        scene_.create(target.width(), target.height(), err, depth);
    const RenderTarget& scene = post ? scene_ : target;
    scene.bind();
    glClearColor(params.background.r, params.background.g, params.background.b, post ? 0.0f : 1.0f);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const float aspect = static_cast<float>(target.width()) / static_cast<float>(target.height());
    const glm::mat4 view = camera.view(), projection = camera.projection(aspect);
    const glm::mat4 view_proj = projection * view;
    const glm::vec3 eye = camera.eye();
    const glm::vec3 eye_model = glm::vec3(glm::inverse(model_matrix) * glm::vec4(eye, 1.0f));

    use(shell, params, view_proj, eye, model_matrix, time);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);

    // 1. Base surface: opaque, writes the depth that rejects every shell fragment
    //    hidden behind the model before it is shaded.
    glDisable(GL_BLEND);
    glUniform1i(shell.uniform("u_pass"), 0);
    glUniform1i(shell.uniform("u_first_layer"), 0);
    mesh.bind_full();
    glDrawElements(GL_TRIANGLES, mesh.full_index_count(), GL_UNSIGNED_INT, nullptr);
    // Hand the base to the rasteriser now: on llvmpipe the shells' vertex and binning
    // work (one CPU thread) then overlaps the base's shading (the raster threads)
    // instead of waiting for the end of the frame; measured 14 -> 19 fps at 640x480.
    // On a GPU it only starts the work a little earlier.
    glFlush();

    glEnable(GL_BLEND);
    // Colour blends over; alpha accumulates coverage (1 - product of transparencies).
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);

    Silhouette silhouette = static_cast<Silhouette>(params.silhouette);
    if (silhouette == Silhouette::background_polygon && params.model != static_cast<int>(furlab::Model::sphere)) {
        notes_.push_back("silhouette=background_polygon works on the sphere only (as in the report); "
                         "drawing fins for the " + format_value(*find_field("model"), params));
        silhouette = Silhouette::fins;
    }
    // 2. Shells 1..N: one instanced draw of the front-facing triangles, inner shell
    //    first (GL keeps instance order, so blending composites outwards correctly).
    if (params.shells > 0) {
        mesh.bind_front();
        GLsizei count = mesh.select_front(eye_model, kFrontMargin);
        glUniform1i(shell.uniform("u_pass"), 1);
        glUniform1i(shell.uniform("u_first_layer"), 1);
        glDrawElementsInstanced(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr, params.shells);
    }

    // 3. The seed's background polygon (its depth is the sphere's centre plane, so the
    //    base hides it except around the contour, where it blends into the shells'
    //    fringe as the fins do), or fins on the silhouette edges.
    if (silhouette == Silhouette::background_polygon) {
        use(polygon_, params, view_proj, eye, model_matrix, time);
        draw_background_polygon(params, camera, model_matrix);
    }
    if (silhouette == Silhouette::fins) {
        use(progs->fin, params, view_proj, eye, model_matrix, time);
        draw_fins(model, eye_model);
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glBindVertexArray(0);

    // 4. Post, inside the rectangle the model with its fur (strands bend, they never
    //    reach further than their length) can cover.
    if (post) {
        const int w = target.width(), h = target.height();
        const glm::vec3 reach(params.length);
        const PixelRect box = projected_box(model.box.min - reach, model.box.max + reach, view_proj * model_matrix, w, h);
        const glm::vec3 center_view = glm::vec3(view * model_matrix * glm::vec4(model.box.center(), 1.0f));
        const PixelRect ball = projected_ball(center_view, model.radius + params.length, projection, w, h);
        post_process(params, scene, target, intersect(box, ball));
    }
}

}  // namespace furlab
