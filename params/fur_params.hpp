// fur_params.hpp: the spine of furlab, the look's data model. Every setting exists
// once, here: as a member of Coat, Scene, Motion or View with its default in-class,
// and as a row of the field table that the shader blocks, the `--set` command line,
// the `params` listing, the editor panel, the presets and the schema iterate. Adding
// a setting means: a member here, a row in fur_params.cpp, and (if it shades) its
// `u_<key>` member in shaders/blocks.glsl (FurCoat for a coat's, FurFrame otherwise).
// This header knows nothing of GL, windows, UI or JSON.
#pragma once

#include "params/shader_params.hpp"

#include <glm/vec3.hpp>

#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace furlab {

// Enumerations are typed (enum class): code compares them by name, never as ints.
// Their spelling lives in the field's `options`, index = value (the table sees them
// as that index through field_visit.hpp's EnumIndex).
// `file`: the mesh file in Scene::model_path (the field's options list only the
// built-ins; a value that is none of them is taken as a path).
enum class Model : int { sphere = 0, teapot = 1, file = 2 };
enum class NormalTiltMode : int { analytic = 0, screen = 1 };
enum class Silhouette : int { none = 0, fins = 1, background_polygon = 2 };
enum class Blur : int { none = 0, full = 1, edges = 2 };
enum class Pattern : int { seed = 0, strands = 1 };
enum class Lighting : int { blinn_phong = 0, kajiya_kay = 1 };
enum class Method : int { shells = 0, march = 1 };
// Which of the model file's axes points up: as the file says (FBX's UpAxis, glTF and
// Collada being Y-up; y where it says nothing), or y or z whatever it says.
enum class UpAxis : int { from_file = 0, y = 1, z = 2 };
// Where lighting is computed (params/color_space.hpp): on the colours as the panel
// shows them (the seed's, and every preset from before version 3), or in linear light,
// with the panel's sRGB colours converted on upload and the frame graded to sRGB.
enum class LightingSpace : int { display = 0, linear = 1 };
// The curve the linear frame is graded through before sRGB encoding: none (clipped at
// 1) or filmic (Narkowicz's fit of the ACES curve: a toe, and highlights that roll off).
enum class Tonemap : int { none = 0, filmic = 1 };
// The light around the model (assets/environment.hpp): none (the constant ambient),
// a generated studio or sky, or a Radiance .hdr file (Scene::environment_path).
enum class Environment : int { none = 0, studio = 1, sky = 2, file = 3 };
// What is behind the model: the background colour, or the environment itself, sharp
// or blurred (renderer_post.cpp; linear lighting only).
enum class Backdrop : int { color = 0, environment = 1, environment_blurred = 2 };

// A look is its scene, a stack of 1..kMaxCoats coats (params/coats.hpp), its motion
// and its view (docs/parameters.md says which setting is whose, and why). Each struct
// has its own rows in the field table; a row's scope is the struct its member is of.

// One coat: what an artist expects to differ between an undercoat and its guard hairs.
struct Coat {
    std::string name = "coat";
    bool visible = true;
    float length = 0.12f;       // fur length, in model units (model radius is 1)
    // strands
    Pattern pattern = Pattern::seed;  // the seed's function, or one strand per jittered cell
    float frequency = 250.0f;   // f in the seed's fur function
    float sharpness = 1.4f;     // the seed's smoothstep factor
    float density = 1.0f;       // 1 = the seed's coverage; lower = fewer, thinner strands
    // the strands pattern (shaders/strands.glsl); lengths and radii in grid cells
    float strand_jitter = 0.8f;     // root offset from the cell centre, fraction of a cell
    float length_variation = 0.3f;  // strands are 1 - v*random of the full length
    float thickness = 0.3f;         // root radius, in cells
    float taper = 0.8f;             // 0: cylinders, 1: pointed tips
    float clumping = 0.3f;          // pull of the strands towards their clump's centre
    float clump_size = 4.0f;        // clump side, in cells
    float curl = 0.0f;              // turns round the root axis over a strand's length
    float curl_radius = 0.1f;       // radius of those turns, in cells
    float color_variation = 0.15f;  // random value and hue shift per strand
    // colour
    glm::vec3 root_color{0.36f, 0.27f, 0.20f};
    glm::vec3 tip_color{0.86f, 0.76f, 0.62f};
    // lighting
    float ambient = 0.25f;
    float diffuse = 0.75f;
    float specular = 0.35f;
    float shininess = 24.0f;
    float inner_shadow = 0.7f;  // how much darker the innermost shell is than the tips
    float normal_tilt = 0.6f;   // strength of the strand normal tilt
    NormalTiltMode normal_tilt_mode = NormalTiltMode::analytic;
    // the strand lighting model (shaders/lighting.glsl): the seed's Blinn-Phong, or
    // Kajiya-Kay along the strand's tangent with two shifted highlights (Scheuermann)
    Lighting lighting = Lighting::blinn_phong;
    float primary_shift = 0.1f;      // tangent turned by atan(shift) for the white highlight
    float secondary_shift = -0.25f;  // ... and for the coloured one
    float primary_gloss = 80.0f;     // exponent of sin(T', H): higher is a narrower band
    float secondary_gloss = 16.0f;
    float primary_strength = 0.35f;  // white
    float secondary_strength = 0.35f;  // tinted by the coat's colour
    // how strongly the skin's noise field (View) disturbs this coat
    float noise_distortion = 0.35f;          // texture-coordinate displacement, in strand periods
    float noise_frequency_variation = 0.25f; // relative change of f across the surface
    // maps: image files (PNG, JPEG) over the model's UVs, as given; empty = no map
    std::string density_map;  // black: no strands; white: `density`
    std::string length_map;   // black: no length; white: `length`
    std::string color_map;    // multiplies the root and tip colours
    float comb_follow = 1.0f;  // how much this coat follows the scene's comb, 0..1
};

// What the fur grows on and is lit by.
struct Scene {
    Model model = Model::sphere;
    std::string model_path;  // the mesh file when model is Model::file, as given
    // How the model stands, applied before framing (geometry/orientation.hpp): its up
    // axis turned to +y, then turned by yaw (about +y), pitch (x) and roll (z), degrees.
    UpAxis up_axis = UpAxis::from_file;
    glm::vec3 model_rotation{0.0f};
    glm::vec3 background{0.10f, 0.10f, 0.12f};
    // Behind the model: `background`, or the environment as the camera sees it (its
    // key stays `background` for the colour, so saved looks and --set keep it).
    Backdrop backdrop = Backdrop::color;
    glm::vec3 light_dir{0.45f, 0.65f, 0.8f};  // towards the key light, world space
    // The rig (shaders/lighting.glsl): the key light along light_dir, and a fill and a
    // rim light, each a colour (sRGB, as picked) times an intensity; 0 is off. A white
    // key at 1 with the other two off draws as the one light did (FURLAB_RIG 0).
    glm::vec3 key_color{1.0f};
    float key_intensity = 1.0f;
    glm::vec3 fill_dir{-0.7f, 0.1f, 0.6f};   // the shadow side, a little low
    glm::vec3 fill_color{0.78f, 0.86f, 1.0f};
    float fill_intensity = 0.0f;
    glm::vec3 rim_dir{-0.3f, 0.5f, -1.0f};   // from behind: it lights the contour
    glm::vec3 rim_color{1.0f};
    float rim_intensity = 0.0f;
    // The environment: diffuse light (spherical harmonics, in place of the constant
    // ambient) and highlights (a mip chain by gloss) from the light around the model,
    // turned about +y by environment_rotation degrees.
    // The studio by default (docs/lighting.md: the defaults); presets from before
    // version 4 load with none where they say nothing.
    Environment environment = Environment::studio;
    std::string environment_path;  // the .hdr file when environment is Environment::file
    float environment_rotation = 0.0f;
    float environment_intensity = 1.0f;
    // The key light's shadow (renderer_shadow.cpp): the model's depth seen from the key
    // light, which darkens the key's light on the fur and skin behind it (the spout's
    // shadow on the teapot's body). FURLAB_SHADOWS compiles it in.
    bool shadows = true;
    // The fur's shadow on itself (renderer_opacity.cpp, deep opacity maps): the key's
    // light on a point of the coat falls with the fur between it and the light, this
    // much (0 off, 1 the fur's own opacity). FURLAB_SELF_SHADOW compiles it in.
    float self_shadow = 1.0f;
    // A shadow-catching ground under the model: invisible but for the key light's
    // shadow of the model and its fur (renderer_ground.cpp).
    bool ground = false;
    // The lights turn with the camera: their directions are then in the camera's space (x
    // right, y up, z towards the viewer), so the side in view stays lit while orbiting.
    bool light_follows_camera = false;
    // The comb (shaders/comb.glsl): which way the fur lies along the skin, shared by
    // every coat (each follows it by its comb_follow). A model-space direction,
    // projected on each point's tangent plane (0,0,0: none), plus the flow map's
    // painted directions; the strength tilts the strands from standing (0) to lying
    // close to the skin (1).
    glm::vec3 comb_direction{0.0f};
    float comb_strength = 0.5f;
    std::string comb_map;  // a flow map over the UVs: R, G along +s, +t; 128 = none
    int groom_map_size = 1024;  // the side of the maps a groom paints anew, texels
    // Which of the model's clips plays (geometry/rig.hpp; -1: none, the bind pose), and
    // where: the clip's time, in seconds, when the frame's clock is 0. A clip plays on
    // with the clock (the editor, render --frames) and loops.
    int animation = -1;
    float animation_time = 0.0f;
    float animation_speed = 1.0f;  // the clip's seconds per second of the clock; 0 holds it
};

// What moves every coat alike: wind, gravity and the lag of inertia.
struct Motion {
    float wind_strength = 0.6f;              // bend of the strands at full gust, 0..1
    glm::vec3 wind_direction{1.0f, 0.0f, 0.3f};
    float wind_speed = 1.2f;                 // sway frequency, Hz
    float wind_turbulence = 0.5f;            // gusts varying over the surface and in time
    float gravity = 0.25f;                   // droop towards -y, growing towards the tips
    // geometry/fur_dynamics.hpp: tips lag behind when the model turns or moves
    float inertia = 0.0f;                    // 0: rigid fur (every render as before), 1: full lag
    float stiffness = 120.0f;                // spring pulling the tips back, 1/s^2
    float damping = 6.0f;                    // drag that stops the swing, 1/s
};

// How the frame is drawn, for every coat: layers, method, filtering, silhouettes,
// blur, and the skin's one noise field.
struct View {
    int shells = 30;            // number of shell layers above the base
    // how the layers are drawn: one blended pass each (the report's), or one pass over
    // the outermost shell that walks the view ray down through the same layers
    Method method = Method::shells;
    // On by default (the seed's final look had no aliasing to speak of at its size);
    // on llvmpipe it costs about a fifth of the frame (docs/speed.md).
    bool antialias = true;      // band-limit the fur function and smooth the contour
    int noise_seed = 1;
    int noise_size = 0;                      // texture side in texels; 0 = from the frequency
    bool noise_in_shader = false;            // evaluate Perlin noise per fragment instead
    Silhouette silhouette = Silhouette::fins;
    float fin_opacity = 0.8f;
    Blur blur = Blur::edges;  // the seed blurred its final look; edges keeps the interior
    float blur_radius = 1.5f;                // Gaussian sigma in pixels
    // Colour (params/color_space.hpp): a new look is lit in linear light and graded
    // through the filmic curve; presets from before version 3 load as display, none.
    LightingSpace lighting_space = LightingSpace::linear;
    float exposure = 0.0f;                   // EV: the linear frame times 2^exposure
    Tonemap tonemap = Tonemap::filmic;
};

struct Look {
    Scene scene;
    // Bottom up (an undercoat first, guard hairs after it); never empty, at most
    // kMaxCoats. One coat draws exactly as a look did before coats.
    std::vector<Coat> coats = std::vector<Coat>(1);
    Motion motion;
    View view;
    // Not in the field table: the values of the shaders' own @param/@color/@toggle
    // uniforms (params/shader_params.hpp), by uniform name.
    ShaderParamValues shader_params;
};

enum class FieldType { Int, Float, Bool, Enum, Color, Vec3, Path };

// What a setting belongs to (docs/parameters.md): the scene (model, pose, background,
// light), a coat (what can differ between an undercoat and its guard hairs), the
// motion (wind, gravity, inertia: one for the whole look), or the view (how the frame
// is drawn: shells, method, anti-aliasing, silhouettes, blur, the noise field).
enum class Scope { scene, coat, motion, view };
const char* scope_name(Scope scope);

// Pointer to the member a field describes, in the struct S it belongs to; the
// alternative matches FieldType (Int uses int, Enum its own enum class, Color and
// Vec3 glm::vec3, Path a string: a file path, empty for none).
template <class S>
using MemberPtr = std::variant<int S::*, float S::*, bool S::*, glm::vec3 S::*, std::string S::*, Model S::*,
                               NormalTiltMode S::*, Silhouette S::*, Blur S::*, Pattern S::*, Lighting S::*,
                               Method S::*, UpAxis S::*, LightingSpace S::*, Tonemap S::*, Environment S::*,
                               Backdrop S::*>;
// A row's member, of whichever struct: the alternatives in the order of Scope, so a
// row's scope is the index of its alternative (set by the table, never by hand).
using FieldMember = std::variant<MemberPtr<Scene>, MemberPtr<Coat>, MemberPtr<Motion>, MemberPtr<View>>;
// The struct of each scope, and back (field_visit.hpp's visit_field<S>).
template <class S> constexpr Scope scope_of();
template <> constexpr Scope scope_of<Scene>() { return Scope::scene; }
template <> constexpr Scope scope_of<Coat>() { return Scope::coat; }
template <> constexpr Scope scope_of<Motion>() { return Scope::motion; }
template <> constexpr Scope scope_of<View>() { return Scope::view; }

struct FieldInfo {
    std::string_view key;        // stable name: presets, --set, uniform u_<key>
    std::string_view label;      // human label for the panel
    std::string_view group;      // panel group
    FieldType type;
    FieldMember member;
    double min;                  // range; for Enum: 0 .. options-1; Color: 0..1 per channel
    double max;
    std::string_view description;
    std::vector<std::string_view> options = {};  // Enum spellings, index = stored value
    bool shades = true;          // uploaded to the shaders as u_<key> (a Path: a sampler, see renderer/maps)
    // A switch that selects a shader variant instead (a Bool, or an Enum of two
    // options): compiled in as `#define FURLAB_<KEY> 0|1`, so a disabled feature costs nothing per fragment
    // (a software rasteriser pays for both sides of a branch it cannot skip).
    bool variant = false;
    // An Enum that also takes a file path (`model`): a value that is none of the
    // options is stored here, and the enum holds the value past them (Model::file).
    std::string Scene::* path_member = nullptr;
    // A Vec3 of angles in degrees (model_rotation), not a direction: zero is allowed.
    bool angles = false;
    // A direction where 0,0,0 means none (comb_direction), so zero is allowed too.
    bool may_be_zero = false;
    // The struct the member is of: set by the table from `member`, never per row.
    Scope scope = Scope::coat;
    // What the panel writes after the value ("units" for model units, "px", "Hz");
    // empty for none. Set by the table from its list of units.
    std::string_view unit = {};
    // A Path field's texel where it names no map: white, a factor of exactly 1; the
    // comb's flow map grey 128, no lean. Set by the table from its short list.
    uint8_t none_texel = 255;
    // A Path field whose texels are colours (color_map): sRGB, decoded to linear light
    // when sampled under the linear lighting space; the other maps are data, never
    // decoded. Set by the table from its short list.
    bool color_texels = false;
};

// The `#define` lines of the variant switches for `p` (plus FURLAB_NOISE and
// FURLAB_WIND, 0 when those features' strengths are all zero; inertia counts for the
// wind, whose force it adds to; FURLAB_MAPS, 1 when a map field names a file; and FURLAB_RIG, 1 when
// the lights are more than a white key at 1; FURLAB_ENV, 1 when an environment lights the look), and a
// key that tells
// variants apart (one bit per define).
std::string variant_defines(const Look& p);
unsigned variant_key(const Look& p);
// The names of those defines, in the order variant_defines writes them
// ("FURLAB_NOISE", "FURLAB_WIND", "FURLAB_MAPS", "FURLAB_RIG", "FURLAB_ENV", then FURLAB_<KEY> of each `variant` field):
// what the shader check combines into every variant.
std::vector<std::string> variant_define_names();

// The file path a field holds, if any: a Path field's string, or an Enum's path_member
// when the value is a path (the `model` mesh); nullptr otherwise (or when empty).
// What presets resolve and make relative (preset_paths.cpp).
// For a coat's setting, coat `coat`'s.
std::string* file_path_of(const FieldInfo& field, Look& p, int coat = 0);
const std::string* file_path_of(const FieldInfo& field, const Look& p, int coat = 0);

// Which model `p` grows on, as one name: "sphere", "teapot", or "file:" and the mesh
// file's path (so that a file called "sphere" is not the sphere).
// Two files are two models (`model` itself says only Model::file): what reframing and
// the fur's motion compare to see that the model changed.
std::string model_key(const Look& p);

// The table, in display (and preset) order.
std::span<const FieldInfo> fields();
// The field table of one struct of the look (Coat, Scene, Motion, View): its rows, in
// display order.
template <class S> std::span<const FieldInfo* const> field_table();
const FieldInfo* find_field(std::string_view key);

// The default value of a field, from a default-constructed Look: the in-class
// defaults are the only place defaults are written.
const Look& default_params();

// A field's value in `p`, as text the command line accepts back ("30", "1.4", "true",
// "teapot", "0.5,0.5,0.5").
// For a coat's setting, coat `coat`'s.
std::string format_value(const FieldInfo& field, const Look& p, int coat = 0);

// Whether every field of the table and every shader parameter of `a` and `b` is
// exactly equal (not as formatted): what decides whether the editor must draw its
// preview again.
bool exactly_equal(const Look& a, const Look& b);
// Whether `a` and `b` read the same as a preset would save them (every field as
// formatted text, shader parameters exactly): what decides whether a look is unsaved
// and whether an edit is an undo step. A drag below the saved precision is neither.
bool equal_as_saved(const Look& a, const Look& b);

// The scene's settings: which model grows the fur and how it stands (model, up_axis,
// model_rotation). They are saved in presets and sessions like the rest, but they are
// not an edit to the look: choosing or turning a model does not make a look
// unsaved, and loading a preset that grows on the sphere keeps the model on screen.
bool is_scene_field(const FieldInfo& field);
// equal_as_saved, the scene's settings left out: whether the look itself is unsaved.
bool same_look(const Look& a, const Look& b);
// `preset` as loaded over `current`: a preset on the sphere (the library's, or one
// saved on it) takes `current`'s model and its pose; one that names the teapot or a
// mesh file brings its own scene.
Look keeping_scene(Look preset, const Look& current);

// Nearest known key by edit distance, for "did you mean" messages; empty if nothing
// is reasonably close.
std::string_view nearest_key(std::string_view unknown);

const char* field_type_name(FieldType type);

// The frequency of the fur function's s term, sin(2 f_s s): `frequency` rounded to a
// whole multiple of pi (at least pi), so that 2 f_s s advances by a whole number of
// turns over one unit of s. Every mesh whose s goes round with period 1 (the sphere's
// meridian s = 0/1, the teapot's rings and tubes) then shows no seam where s wraps;
// the noise texture tiles with period 1 too. The t term keeps `frequency` itself.
// Computed here once per frame and uploaded as u_frequency_s: no per-fragment cost.
float wrapped_s_frequency(float frequency);

}  // namespace furlab
