// renderer.hpp: draws one frame of shell fur into a RenderTarget:
//   1. the opaque base surface (writes depth),
//   2. the shells 1..N in one instanced draw (blended, depth-tested, no depth
//      writes, back faces culled), bent by wind and gravity,
//   3. fins on the mesh's silhouette edges, or the seed's background polygon
//      (sphere only),
//   4. post: the Gaussian blur of the whole frame or of its contour only, and the
//      contour filter of `antialias`.
// Every shading field of the table reaches the shaders as the member u_<key> of a
// uniform block (uniform_blocks.hpp), filled by name, so a new parameter needs no
// code here. Knows GL only: no window, no UI, no JSON.
#pragma once

#include "assets/asset_cache.hpp"
#include "renderer/camera.hpp"
#include "geometry/coverage.hpp"
#include "geometry/fur_dynamics.hpp"
#include "params/fur_params.hpp"
#include "renderer/gpu_mesh.hpp"
#include "renderer/map_textures.hpp"
#include "renderer/program_table.hpp"
#include "renderer/render_target.hpp"
#include "renderer/screen_rect.hpp"
#include "renderer/shader_program.hpp"
#include "renderer/pass_timer.hpp"
#include "renderer/uniform_blocks.hpp"
#include "geometry/silhouette_edges.hpp"

#include <glm/mat4x4.hpp>

#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace furlab {

class Renderer {
public:
    // Loads every program from `shader_dir`. nullptr on failure, with the file:line
    // diagnostics in `diagnostics`. The models and maps a look names are read from
    // `assets`, which must outlive the renderer; it never loads a file itself (the
    // owner prepares the cache, AssetCache::prepare) and draws what it finds there.
    static std::unique_ptr<Renderer> create(const std::filesystem::path& shader_dir,
                                            std::vector<ShaderDiagnostic>& diagnostics, const AssetCache& assets);
    ~Renderer();

    // Rebuilds every program from the shader folder (after the artist saved a file).
    // On success the new programs replace the old ones; on failure nothing changes
    // (the last good programs keep drawing) and `diagnostics` says file:line why.
    // The variant `current` selects is rebuilt too, so it cannot fail later; a program
    // whose files (and #includes) did not change is kept as it is.
    bool reload_shaders(const Look& current, std::vector<ShaderDiagnostic>& diagnostics);
    // The same from another folder, which becomes the renderer's folder only if it
    // builds (the editor starts on the last good copy of a folder that does not build,
    // and moves to the folder itself once the artist has fixed it).
    bool reload_shaders(const Look& current, std::vector<ShaderDiagnostic>& diagnostics,
                        const std::filesystem::path& dir);
    // How many of the programs of the table (program_table.hpp: shell, fin, polygon,
    // blur) the last successful reload kept unchanged.
    int programs_kept_by_last_reload() const { return last_reload_kept_; }

    // The camera that frames `model` with its fur at `aspect`.
    Camera default_camera(const Look& params, float aspect);
    // The same from the direction `yaw`, `pitch` (radians), the model turned by `turn`
    // after its orientation (the editor's turntable): a thumbnail of the view.
    Camera framed_camera(const Look& params, float aspect, float yaw, float pitch, const glm::mat4& turn);
    // The bounding sphere of `model` without its fur, turned as it stands (orientation())
    // but before any turn passed to draw() (the fur reaches at most `length` further).
    struct Sphere {
        glm::vec3 center{0.0f};
        float radius = 0.0f;
    };
    Sphere model_sphere(const Look& params);
    // How `params`' model stands: its up axis (as its file states, or as the look
    // says) and model_rotation, as a rotation (geometry/orientation.hpp).
    glm::mat4 orientation(const Look& params);
    // The mesh `params`' frames draw (the sphere while its file imports): what the
    // groom brush picks and paints on.
    const Mesh& cpu_mesh_for(const Look& params);

    // One frame at `time` seconds (the wind's clock). `model_matrix` turns the model
    // after its own orientation() (a rotation about the origin: the turntable). `lag`: the fur's lag behind the model's
    // motion (FurDynamics::lag()), bending the strands by params.motion.inertia; none by default.
    void draw(const Look& params, const Camera& camera, double time, const RenderTarget& target,
              const glm::mat4& model_matrix = glm::mat4(1.0f), const MotionLag& lag = {});

    // Draws `layer_count` shells from `first_layer` of an arbitrary mesh with the given
    // matrices, blending off, into the bound framebuffer: what the GL tests use to
    // compare the shader's fur function with the CPU reference.
    void draw_layers(GpuMesh& mesh, const Look& params, const glm::mat4& view_proj, const glm::vec3& eye,
                     int first_layer, int layer_count, bool blend);

    // Whether a frame of `params` depends on the time passed to draw(): the programs
    // it draws with read u_time (the wind, or an artist's own animation in a shader).
    // A frame that does not can be drawn once and shown until something changes.
    bool animated(const Look& params);

    // A check draw() makes between batches of kStopCheckShells shells (each finished
    // first): when it says stop, the rest of the shells are left out and
    // interrupted() is true until the next draw(). The frame is then not to be used.
    // For Ctrl+C in a long command-line render; none by default (one draw call).
    // (The marched method, one pass, goes in bands of kStopCheckRows rows instead.)
    static constexpr int kStopCheckShells = 4, kStopCheckRows = 128;
    void set_stop_check(std::function<bool()> stop) { stop_ = std::move(stop); }
    bool interrupted() const { return interrupted_; }

    // Things the last draw() could not do as asked (e.g. the background polygon on a
    // model other than the sphere), one line each, for the caller to show.
    const std::vector<std::string>& notes() const { return notes_; }

    // GPU time of each pass of a frame ("base", "shells" or "march", "fins" or
    // "background polygon", "post"), when timing is on (off by default: then no query
    // is issued). pass_times() is the newest frame that has finished, a frame or two
    // behind the one drawn; wait_for_pass_times() waits for the frame just drawn.
    void set_pass_timing(bool on) { timer_.set_enabled(on); }
    const std::vector<PassTime>& pass_times() { return timer_.last(); }
    const std::vector<PassTime>& wait_for_pass_times() { return timer_.wait_for_last(); }

    // The shaders' own annotated uniforms (@param/@color/@toggle) that the programs in
    // use read, in file order, and the malformed annotations (file:line messages),
    // as of the last successful build or reload.
    const std::vector<ShaderParamDecl>& shader_params() const { return shader_params_; }
    const std::vector<std::string>& shader_param_issues() const { return shader_param_issues_; }

    // The GPU mesh a frame of `params` draws: a built-in, or the model file's as the
    // asset cache holds it (uploaded on first use, again when the cache reloaded it);
    // the sphere, with a note, when the cache has none (not loaded, or failed), and
    // the sphere without one while the file is being imported (AssetCache::defer_model).
    GpuMesh& mesh_for(const Look& params);
    // A skinned model's vertices as `params`' clip poses them at `time` (the draw's
    // clock), as the GPU skinned them and read back, and with `drags` each root's drag
    // (renderer_skin.cpp); nullptr when the model is drawn in its bind pose (no
    // skeleton, no clip). For tests.
    const std::vector<Vertex>* posed_vertices(const Look& params, double time,
                                              const std::vector<glm::vec3>** drags = nullptr);
    const std::filesystem::path& shader_dir() const { return shader_dir_; }

    // Side of the noise texture in use (after the auto rule), for tests and stats.
    int noise_texture_size() const { return noise_size_; }

private:
    struct Model;
    // One program per row of the program table (program_table.hpp). A variant's set
    // holds the programs that take the feature #defines; fixed_ holds the others.
    using ProgramSet = std::array<ShaderProgram, kProgramCount>;
    explicit Renderer(const AssetCache& assets);
    // The variant programs `params` selects, compiled on first use; nullptr (with the
    // diagnostics in `diagnostics`) if that variant fails.
    const ProgramSet* programs_for(const Look& params, std::vector<ShaderDiagnostic>& diagnostics);
    ProgramSet build_variant(const Look& params, std::vector<ShaderDiagnostic>& diagnostics) const;
    // A table row's program: from `variant` if it takes the defines, else fixed_.
    const ShaderProgram& program(const ProgramSet& variant, ProgramId id) const;
    Model& model_for(const Look& params);
    // Poses a skinned model for `params`' clip at `time` (renderer_skin.cpp); the bind
    // pose again when no clip plays.
    void pose_model(Model& model, const Look& params, double time);
    // `params` with color_map set to the model's colour texture when it is empty and
    // the model has one (nullopt when nothing changes): what a frame draws with.
    std::optional<Look> with_model_maps(const Look& params, Model& model) const;
    // Binds every map field's texture (white for none) to its unit, noting what fails.
    void bind_maps(const Look& params);
    // The environment (renderer_environment.cpp): its panorama, uploaded when new, bound
    // to kEnvironmentUnit, and its coefficients kept for use(). `params` names one the
    // cache holds (draw() lights without one it lacks).
    void bind_environment(const Look& params);
    // shadows (renderer_shadow.cpp): the model's depth from the key light into
    // shadow_map_, framing `model` as `model_matrix` places it, and shadow_matrix_ to
    // look it up; bound to kShadowUnit. False (with a note) when the map cannot be made.
    bool draw_shadow_map(Model& model, const Look& params, const glm::mat4& model_matrix, double time);
    // The key light's orthographic frame round `model` (and the ground's shadow), into
    // light_ and shadow_matrix_, for the shadow and opacity maps.
    void frame_key_light(Model& model, const Look& params, const glm::mat4& model_matrix);
    // self_shadow (renderer_opacity.cpp): the fur's deep opacity map from the key light,
    // bound to kOpacityFrontUnit and kOpacityUnit. False (with a note) when it cannot be made.
    bool make_opacity_targets();
    void clear_opacity_map();  // no fur in it: nothing shadowed
    bool draw_opacity_map(Model& model, const Look& params, const glm::mat4& model_matrix, double time);
    // The opacity map's four depths below the fur's front (shadow.glsl's u_opacity_bounds).
    glm::vec4 opacity_bounds(const Look& params) const;
    // ground (renderer_ground.cpp): the shadow catcher under the model, over the base.
    void draw_ground(Model& model, const Look& params, const glm::mat4& model_matrix, const glm::vec3& eye);
    // The frame's uniform blocks (renderer/uniform_blocks.hpp): the frame block of
    // `look`, then one coat block per coat drawn, in the layouts of the programs given.
    void upload_frame_block(const ShaderProgram& prog, const Look& look, const glm::mat4& view_proj,
                            const glm::vec3& eye, const glm::mat4& model_matrix);
    void add_coat_block(const ShaderProgram& prog, const Look& coat);
    // Binds `prog` to draw coat block `coat` (its index in this frame's), with the
    // shaders' @param values of `params` and the time.
    void use(const ShaderProgram& prog, size_t coat, const Look& params, double time);
    void update_noise(const Look& params);
    // method=march (renderer_march.cpp): the base depth into base_depth_ (false when
    // that texture cannot be made), and the marched pass over the outermost shell,
    // walking the layers `slab` says with coat block `slab.coat_block`; false when it
    // drew nothing (no depth texture) or was interrupted.
    bool copy_base_depth(const RenderTarget& scene);
    struct MarchSlab {
        size_t coat_block = 0;
        int top = -1;     // the highest layer walked; -1: the coat's outermost
        int bottom = 1;   // the lowest
        bool copy_depth = true;  // the first pass of a frame copies the base's depth
    };
    bool draw_march(Model& model, const ShaderProgram& march, const Look& params, const RenderTarget& scene,
                    const glm::mat4& view_proj, double time, const MarchSlab& slab);
    // `build`: find the silhouette edges for `eye_model` first (false: draw the fins the
    // last call found again, for the next coat).
    void draw_fins(Model& m, const glm::vec3& eye_model, bool build = true);
    // A look of several coats (renderer_coats.cpp): each drawn coat's settings and
    // programs, bottom up; and their shells, every coat's layers in order of height.
    struct CoatPass {
        Look params;  // coat_params() with `shells` this coat's layer count
        const ProgramSet* programs = nullptr;
    };
    std::vector<CoatPass> coat_passes(const Look& look, Model& model);
    // The coat blocks of `coats` are this frame's from index 1 (0 is the look's own).
    void draw_coat_shells(GpuMesh& mesh, const std::vector<CoatPass>& coats, GLsizei front_count, double time);
    // The same coats marched (method=march): one pass per coat and height slab; when
    // a coat's march.frag cannot walk a slab (an artist's copy from before slabs,
    // without u_march_top), coats_marchable notes it and they are drawn as shells.
    bool coats_marchable(const std::vector<CoatPass>& coats);
    void draw_coat_march(Model& model, const std::vector<CoatPass>& coats, const RenderTarget& scene,
                         const glm::mat4& view_proj, double time);
    void draw_background_polygon(const ShaderProgram& polygon, const Look& params, const Camera& camera,
                                 const glm::mat4& model_matrix);
    // Sizes the post passes' two targets like `target`; false with `error` when one
    // cannot be made (then neither is drawn into until a later call succeeds).
    bool prepare_post_targets(const RenderTarget& target, ColorDepth depth, std::string& error);
    // `view_proj`: the camera's, for the environment behind the model (backdrop).
    void post_process(const Look& params, const RenderTarget& scene, const RenderTarget& out,
                      const PixelRect& model_rect, const glm::mat4& view_proj);

    std::filesystem::path shader_dir_;
    std::map<unsigned, ProgramSet> variants_;
    ProgramSet fixed_;
    const AssetCache* assets_;
    std::unique_ptr<Model> sphere_, teapot_;
    // The model files' uploads, by path, with the id of the cache's model uploaded.
    struct FileModel {
        FileModel();
        ~FileModel();  // where Model is complete (renderer.cpp)
        uint64_t id = 0;
        std::unique_ptr<Model> model;
    };
    std::map<std::string, FileModel> files_;
    MapTextures maps_;
    gl::Texture noise_;
    gl::Texture environment_;
    uint64_t environment_id_ = 0;
    std::array<glm::vec3, 9> environment_sh_{};
    gl::Texture shadow_map_;
    gl::Framebuffer shadow_fbo_;
    glm::mat4 shadow_matrix_{1.0f};
    // What the shadow map holds: the model's skin from the key light, drawn again only
    // when one of these changes (a still model under a still light keeps it: 9 ms of a
    // 640x480 frame on llvmpipe). A successful shader reload forgets it.
    struct ShadowDrawn {
        glm::mat4 light{1.0f}, model{1.0f};
        int model_serial = 0, clip = -1;
        double pose_time = 0.0;
        GLuint program = 0;
        bool operator==(const ShadowDrawn&) const = default;
    };
    std::optional<ShadowDrawn> shadow_drawn_;
    struct LightFrame {
        glm::mat4 view_proj{1.0f};
        glm::vec3 from{0.0f};
        float depth_per_unit = 1.0f;  // the maps' depth for a world unit along the light
    } light_;
    gl::Texture opacity_front_, opacity_map_;
    gl::Framebuffer opacity_front_fbo_, opacity_fbo_;
    int noise_size_ = 0, noise_seed_ = -1;
    gl::VertexArray empty_vao_, polygon_vao_;
    gl::Buffer polygon_vbo_;
    RenderTarget scene_, half_blurred_;
    gl::Texture base_depth_;
    gl::Framebuffer base_depth_fbo_;
    int base_depth_w_ = 0, base_depth_h_ = 0;
    std::vector<std::string> notes_;
    PassTimer timer_;
    std::function<bool()> stop_;
    bool interrupted_ = false;
    MotionLag lag_;  // this draw's, in its blocks; zero outside draw()
    UniformBlocks blocks_;
    int last_reload_kept_ = 0;
    std::vector<ShaderParamDecl> shader_params_;
    std::vector<std::string> shader_param_issues_;
    void scan_shader_params(const ProgramSet& variant);
    void upload_shader_params(const ShaderProgram& prog, const Look& p) const;
    // By the parameters they depend on (see add_coat_block()).
    std::map<std::array<float, 10>, SubpixelTables> subpixel_;
};

}  // namespace furlab
