// fur_params.cpp: the field table (one row per Look member) and the small
// helpers every consumer of the table shares: defaults, formatting, key lookup, and
// the s term's wrapped frequency derived from `frequency`.
#include "params/fur_params.hpp"

#include "params/field_visit.hpp"
#include "params/number_format.hpp"
#include "params/strand_grid.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

namespace furlab {
namespace {

// The units the panel writes after a value (angles say "deg" themselves), by key: a
// short list beside the rows, which would otherwise spell every default before it.
const std::pair<std::string_view, std::string_view> kUnits[] = {
    {"shells", "layers"}, {"length", "units"}, {"thickness", "cells"}, {"clump_size", "cells"},
    {"curl", "turns"}, {"curl_radius", "cells"}, {"noise_distortion", "periods"}, {"noise_size", "texels"},
    {"wind_speed", "Hz"}, {"stiffness", "1/s^2"}, {"damping", "1/s"}, {"blur_radius", "px"}, {"groom_map_size", "texels"},
    {"animation_time", "s"}, {"animation_speed", "x"},
    {"exposure", "EV"}, {"environment_rotation", "deg"},
};

// What a map field with no map samples where it is not white (a factor of 1).
const std::pair<std::string_view, uint8_t> kNoneTexels[] = {{"comb_map", 128}};

// Each row's scope is the struct its member is of (FieldMember's alternatives are in
// the order of Scope), so no row says it and none can say it wrongly; its unit and
// its texel for no map.
std::vector<FieldInfo> with_scopes(std::vector<FieldInfo> rows) {
    for (FieldInfo& f : rows) {
        f.scope = static_cast<Scope>(f.member.index());
        for (const auto& [key, unit] : kUnits)
            if (f.key == key) f.unit = unit;
        for (const auto& [key, texel] : kNoneTexels)
            if (f.key == key) f.none_texel = texel;
        f.color_texels = f.key == "color_map";
    }
    return rows;
}

// Keep rows in panel order; groups appear in the order of their first row.
const std::vector<FieldInfo> kFields = with_scopes({
    {"shells", "Shells", "shells", FieldType::Int, &View::shells, 1, 256,
     "Number of transparent shell layers drawn above the base surface."},
    {"method", "Method", "shells", FieldType::Enum, &View::method, 0, 1,
     "shells: one blended pass per layer (the report's method); march: one pass over the outermost shell whose "
     "pixels walk the view ray down through the same layers, front to back, stopping once opaque (much faster "
     "on many layers; its silhouettes follow the surface's curvature).",
     {"shells", "march"}, false},
    {"antialias", "Anti-aliasing", "shells", FieldType::Bool, &View::antialias, 0, 1,
     "Band-limit the fur function by each pixel's footprint (sub-pixel strands fade to their mean "
     "coverage) and smooth the contour.", {}, false, true},

    {"length", "Fur length", "strands", FieldType::Float, &Coat::length, 0.0, 0.5,
     "Height of the outermost shell above the surface, in model units (model radius 1)."},
    {"pattern", "Pattern", "strands", FieldType::Enum, &Coat::pattern, 0, 1,
     "seed: the report's function abs(sin(f*2*s) + sin(f*t)); strands: one round strand per cell of a "
     "jittered grid (about as many as the seed's), with the strand settings below.",
     {"seed", "strands"}, false, true},
    {"frequency", "Frequency", "strands", FieldType::Float, &Coat::frequency, 10, 2000,
     "f in the fur function abs(sin(f*2*s) + sin(f*t)): strands per unit of texture space "
     "(the s term's f rounded to a multiple of pi, so the pattern closes where s wraps round)."},
    {"sharpness", "Sharpness", "strands", FieldType::Float, &Coat::sharpness, 1.01, 4.0,
     "Upper smoothstep edge as a multiple of the threshold (seed: 1.4); lower is sharper."},
    {"density", "Density", "strands", FieldType::Float, &Coat::density, 0.05, 1.0,
     "How much of each shell is strand: 1 is the seed's coverage, lower gives sparser, thinner strands."},
    {"strand_jitter", "Root jitter", "strands", FieldType::Float, &Coat::strand_jitter, 0, 1,
     "strands: how far a root lies from its grid cell's centre, as a fraction of the cell (0: a square lattice)."},
    {"length_variation", "Length variation", "strands", FieldType::Float, &Coat::length_variation, 0, 1,
     "strands: each strand is 1 - v*random of the full length (never longer than `length`)."},
    {"thickness", "Thickness", "strands", FieldType::Float, &Coat::thickness, 0.02, 0.35,
     "strands: root radius of a strand, in grid cells (0.5 would touch its neighbours)."},
    {"taper", "Taper", "strands", FieldType::Float, &Coat::taper, 0, 1,
     "strands: how much the radius shrinks from root to tip (0: cylinders, 1: pointed tips)."},
    {"clumping", "Clumping", "strands", FieldType::Float, &Coat::clumping, 0, 1,
     "strands: pull of neighbouring strands towards their clump's centre, growing towards the tips "
     "(1: up to 0.4 cells)."},
    {"clump_size", "Clump size", "strands", FieldType::Float, &Coat::clump_size, 1, 16,
     "strands: side of a clump, in grid cells."},
    {"curl", "Curl", "strands", FieldType::Float, &Coat::curl, 0, 4,
     "strands: turns round the root axis over a strand's length; the curled path still ends within `length` "
     "(curly strands reach lower)."},
    {"curl_radius", "Curl radius", "strands", FieldType::Float, &Coat::curl_radius, 0, 0.25,
     "strands: radius of the curl's turns, in grid cells."},
    {"color_variation", "Colour variation", "strands", FieldType::Float, &Coat::color_variation, 0, 1,
     "strands: random shift of value and hue of each strand from the coat colours."},

    {"root_color", "Root colour", "colour", FieldType::Color, &Coat::root_color, 0, 1,
     "Colour at the base of the strands."},
    {"tip_color", "Tip colour", "colour", FieldType::Color, &Coat::tip_color, 0, 1,
     "Colour at the tips; shells blend from root to tip along their height."},

    {"ambient", "Ambient", "lighting", FieldType::Float, &Coat::ambient, 0, 2,
     "Ambient light strength (falls off towards the inner shells)."},
    {"diffuse", "Diffuse", "lighting", FieldType::Float, &Coat::diffuse, 0, 2,
     "Diffuse (Lambert) strength (falls off towards the inner shells)."},
    {"specular", "Specular", "lighting", FieldType::Float, &Coat::specular, 0, 2,
     "Blinn-Phong specular strength (falls off towards the inner shells)."},
    {"shininess", "Shininess", "lighting", FieldType::Float, &Coat::shininess, 1, 256,
     "Blinn-Phong exponent: higher gives a tighter highlight."},
    {"inner_shadow", "Inner shadow", "lighting", FieldType::Float, &Coat::inner_shadow, 0, 1,
     "How much the lighting is attenuated at the innermost shell (0: none, 1: black at the root)."},
    {"normal_tilt", "Normal tilt", "lighting", FieldType::Float, &Coat::normal_tilt, 0, 4,
     "How far strand normals lean along the gradient of the fur function."},
    {"normal_tilt_mode", "Tilt mode", "lighting", FieldType::Enum, &Coat::normal_tilt_mode, 0, 1,
     "analytic: texture-space gradient (same look at any resolution); screen: the seed's dFdx/dFdy.",
     {"analytic", "screen"}},
    {"lighting", "Lighting model", "lighting", FieldType::Enum, &Coat::lighting, 0, 1,
     "blinn_phong: the report's, from the tilted normal (ambient, diffuse, specular, shininess); kajiya_kay: "
     "along each strand's tangent (its lean, curl, wind and gravity), diffuse sin(T, L) and two highlights "
     "shifted along the strand (the primary and secondary settings below).",
     {"blinn_phong", "kajiya_kay"}, false, true},
    {"primary_shift", "Primary shift", "lighting", FieldType::Float, &Coat::primary_shift, -1, 1,
     "kajiya_kay: turns the tangent of the white highlight by atan(shift) towards the half vector, which "
     "moves the highlight along the strand (on standing fur: positive moves it away from where Blinn-Phong's "
     "would be, negative towards it)."},
    {"secondary_shift", "Secondary shift", "lighting", FieldType::Float, &Coat::secondary_shift, -1, 1,
     "kajiya_kay: the same for the coloured highlight (light that has passed through the strand); usually "
     "opposite to the primary's."},
    {"primary_gloss", "Primary gloss", "lighting", FieldType::Float, &Coat::primary_gloss, 1, 512,
     "kajiya_kay: exponent of the white highlight, sin(T', H)^gloss: higher gives a narrower band."},
    {"secondary_gloss", "Secondary gloss", "lighting", FieldType::Float, &Coat::secondary_gloss, 1, 512,
     "kajiya_kay: exponent of the coloured highlight (usually lower: a broader, softer band)."},
    {"primary_strength", "Primary strength", "lighting", FieldType::Float, &Coat::primary_strength, 0, 2,
     "kajiya_kay: strength of the white highlight (falls off towards the inner shells)."},
    {"secondary_strength", "Secondary strength", "lighting", FieldType::Float, &Coat::secondary_strength, 0, 2,
     "kajiya_kay: strength of the highlight tinted by the coat's colour (falls off towards the inner shells)."},

    {"light_dir", "Key direction", "light", FieldType::Vec3, &Scene::light_dir, -1, 1,
     "Direction towards the key light, in world space (in the view's with light_follows_camera); normalised "
     "when used. Ctrl+drag in the view sets it: the light then comes from the point under the cursor."},
    {"key_color", "Key colour", "light", FieldType::Color, &Scene::key_color, 0, 1, "Colour of the key light (sRGB).", {}, false},
    {"key_intensity", "Key intensity", "light", FieldType::Float, &Scene::key_intensity, 0, 8,
     "Strength of the key light: its diffuse light and highlights (not the ambient); 0 is off.", {}, false},
    {"fill_dir", "Fill direction", "light", FieldType::Vec3, &Scene::fill_dir, -1, 1,
     "Direction towards the fill light, which softens the key's shadow side (the same space as light_dir)."},
    {"fill_color", "Fill colour", "light", FieldType::Color, &Scene::fill_color, 0, 1,
     "Colour of the fill light (sRGB); a cool fill against a warm key is the studio's habit.", {}, false},
    {"fill_intensity", "Fill intensity", "light", FieldType::Float, &Scene::fill_intensity, 0, 8, "Strength of the fill light; 0 is off.", {}, false},
    {"rim_dir", "Rim direction", "light", FieldType::Vec3, &Scene::rim_dir, -1, 1,
     "Direction towards the rim light, usually behind the model, so it lights the fur along the contour."},
    {"rim_color", "Rim colour", "light", FieldType::Color, &Scene::rim_color, 0, 1, "Colour of the rim light (sRGB).", {}, false},
    {"rim_intensity", "Rim intensity", "light", FieldType::Float, &Scene::rim_intensity, 0, 8,
     "Strength of the rim light; 0 is off.", {}, false},
    {"environment", "Environment", "environment", FieldType::Enum, &Scene::environment, 0, 2,
     "The light around the model: none (the coat's ambient alone), studio or sky (generated), or the path of "
     "a Radiance .hdr file (an equirectangular panorama). It replaces the constant ambient by the light from "
     "around each strand, and adds highlights from it.", {"none", "studio", "sky"}, false, false,
     &Scene::environment_path},
    {"environment_rotation", "Rotation", "environment", FieldType::Float, &Scene::environment_rotation, -360, 360,
     "Turns the environment about the up axis, in degrees. Shift+right drag in the view turns it."},
    {"environment_intensity", "Intensity", "environment", FieldType::Float, &Scene::environment_intensity, 0, 8,
     "Scales the environment's light (its diffuse light and its highlights)."},
    {"backdrop", "Backdrop", "environment", FieldType::Enum, &Scene::backdrop, 0, 2,
     "What is behind the model: color (the background colour), or the environment as the camera sees it, sharp "
     "or blurred, exposed and tone mapped as the fur is (linear lighting only).",
     {"color", "environment", "environment_blurred"}, false},
    {"shadows", "Shadows", "light", FieldType::Bool, &Scene::shadows, 0, 1,
     "The model casts the key light's shadow onto its own fur and skin (the teapot's spout onto its body); "
     "the fill, the rim and the environment are not shadowed.", {}, false, true},
    {"self_shadow", "Self-shadow", "light", FieldType::Float, &Scene::self_shadow, 0, 1,
     "The fur shadows itself: the key light reaching a strand falls with the fur between it and the light, so the "
     "coat's side away from the light and its depths darken (1: by the fur's own opacity). Inner shadow can then "
     "go to 0."},
    {"ground", "Ground", "light", FieldType::Bool, &Scene::ground, 0, 1,
     "A shadow-catching ground under the model: only the key light's shadow of the model and its fur shows on it, "
     "fading out around it.", {}, false},
    {"light_follows_camera", "Light follows camera", "light", FieldType::Bool, &Scene::light_follows_camera, 0, 1,
     "The light turns with the camera: the light direction is then taken in the view (x right, y up, z towards "
     "you), so the side you look at stays lit while you orbit. Ctrl+drag in the view places the light either way.",
     {}, false},

    {"noise_distortion", "Distortion", "noise", FieldType::Float, &Coat::noise_distortion, 0, 2,
     "How far the noise displaces the texture coordinates of the fur function, in strand periods."},
    {"noise_frequency_variation", "Frequency variation", "noise", FieldType::Float,
     &Coat::noise_frequency_variation, 0, 0.9, "How much the noise varies the frequency across the surface (0.25: +-25%)."},
    {"noise_seed", "Seed", "noise field", FieldType::Int, &View::noise_seed, 0, 1000000,
     "Seed of the Perlin noise: the same seed gives the same irregularity."},
    {"noise_size", "Texture size", "noise field", FieldType::Int, &View::noise_size, 0, 2048,
     "Side of the noise texture in texels; 0 chooses it from the frequency as the seed did "
     "(larger for higher frequencies); 1..15 count as 16.", {}, false},
    {"noise_in_shader", "Noise in shader", "noise field", FieldType::Bool, &View::noise_in_shader, 0, 1,
     "Compute Perlin noise per fragment instead of reading the precomputed texture (the seed's future work).",
     {}, false, true},

    {"wind_strength", "Wind strength", "wind and gravity", FieldType::Float, &Motion::wind_strength, 0, 1,
     "How far the wind bends the strands (1: the tips turn by up to 90 degrees). Strands bend, never stretch."},
    {"wind_direction", "Wind direction", "wind and gravity", FieldType::Vec3, &Motion::wind_direction, -1, 1,
     "Direction the wind blows towards, in world space."},
    {"wind_speed", "Wind speed", "wind and gravity", FieldType::Float, &Motion::wind_speed, 0, 10,
     "How fast the strands sway, in cycles per second."},
    {"wind_turbulence", "Turbulence", "wind and gravity", FieldType::Float, &Motion::wind_turbulence, 0, 1,
     "Gusts that vary over the surface and in time (0: the whole coat sways as one)."},
    {"gravity", "Gravity", "wind and gravity", FieldType::Float, &Motion::gravity, 0, 1,
     "Droop of the strands towards -y, growing towards the tips (the seed's future work)."},

    {"inertia", "Inertia", "motion", FieldType::Float, &Motion::inertia, 0, 1,
     "How much the tips lag behind when the model turns or moves (0: rigid fur, 1: full response); "
     "the outer side of a turn lags most. Strands bend, never stretch.", {}, false},
    {"stiffness", "Stiffness", "motion", FieldType::Float, &Motion::stiffness, 1, 400,
     "How fast lagging strands return to the model, 1/s^2 (a steady turn lags by damping/stiffness "
     "times its speed).", {}, false},
    {"animation", "Clip", "motion", FieldType::Int, &Scene::animation, -1, 255,
     "Which of the model's clips plays (its skin and its nodes' keys; furlab model FILE lists them, from 0). "
     "-1: none, the model in its bind pose. A model without clips ignores it.",
     {}, false},
    {"animation_time", "Clip time", "motion", FieldType::Float, &Scene::animation_time, 0, 3600,
     "Where in the clip the frame is, in seconds, when the clock is at 0; the clip plays on from here as "
     "time runs (the editor, render --frames) and loops.",
     {}, false},
    {"animation_speed", "Clip speed", "motion", FieldType::Float, &Scene::animation_speed, 0, 8,
     "How fast the clip plays: 1 as it was made, 0.5 at half speed, 0 holds it at the clip time (the fur "
     "then hangs still: its lag comes from the clip's motion).",
     {}, false},
    {"damping", "Damping", "motion", FieldType::Float, &Motion::damping, 0.5, 40,
     "How fast the strands stop swinging once the model stops, 1/s (the swing decays at about half "
     "of it per second).", {}, false},

    {"silhouette", "Silhouette fix", "silhouette", FieldType::Enum, &View::silhouette, 0, 2,
     "none; fins: strand-textured fins on the silhouette edges of any mesh; background_polygon: the seed's "
     "camera-facing polygon behind the sphere (sphere only).",
     {"none", "fins", "background_polygon"}, false},
    {"fin_opacity", "Fin opacity", "silhouette", FieldType::Float, &View::fin_opacity, 0, 1,
     "Opacity of the silhouette fins (or the background polygon)."},

    {"blur", "Blur", "post", FieldType::Enum, &View::blur, 0, 2,
     "none; full: the seed's Gaussian blur of the whole frame; edges: blur only along the contour.",
     {"none", "full", "edges"}, false},
    {"blur_radius", "Blur radius", "post", FieldType::Float, &View::blur_radius, 0.3, 8,
     "Gaussian standard deviation of the blur, in pixels."},

    {"lighting_space", "Lighting space", "colour", FieldType::Enum, &View::lighting_space, 0, 1,
     "linear: light is added in linear light (the panel's colours and colour maps are sRGB, converted when "
     "drawn) and the frame is graded by exposure and tonemap to sRGB; display: the seed's, lighting on the "
     "colours as shown, no grading (how presets from before version 3 look).",
     {"display", "linear"}, false},
    {"exposure", "Exposure", "colour", FieldType::Float, &View::exposure, -6, 6,
     "Scales the linear frame by 2^exposure before the tone curve: +1 is twice the light (linear only).",
     {}, false},
    {"tonemap", "Tone mapping", "colour", FieldType::Enum, &View::tonemap, 0, 1,
     "none: linear light clipped at 1, then sRGB; filmic: the ACES curve (Narkowicz's fit, on 0.6 x), with "
     "a soft toe and highlights that roll off instead of clipping (linear only).",
     {"none", "filmic"}, false},

    {"background", "Background", "scene", FieldType::Color, &Scene::background, 0, 1,
     "Clear colour behind the model (with backdrop=color).", {}, false},
    {"model", "Model", "scene", FieldType::Enum, &Scene::model, 0, 1,
     "Which surface grows the fur: a built-in model or the path of a mesh file (OBJ, glTF, FBX, PLY, STL, "
     "Collada).", {"sphere", "teapot"}, false, false, &Scene::model_path},
    {"up_axis", "Up axis", "scene", FieldType::Enum, &Scene::up_axis, 0, 2,
     "Which axis of the model file points up: file (as the file says: FBX's UpAxis, glTF and Collada are "
     "Y-up; y where it says nothing), y, or z (what Blender's STL, PLY and older OBJ exports use).",
     {"file", "y", "z"}, false},
    {"model_rotation", "Model rotation", "scene", FieldType::Vec3, &Scene::model_rotation, -360, 360,
     "How the model is turned once it stands up, in degrees: yaw about the up axis, pitch, roll. Shift+drag "
     "in the view edits it. Applied before framing, and in every render and export.",
     {}, false, false, nullptr, true},

    // Maps: sampled over the model's UVs by the shells and fins (renderer/map_textures).
    {"density_map", "Density map", "maps", FieldType::Path, &Coat::density_map, 0, 0,
     "Image file (PNG or JPEG) over the model's UVs scaling `density`: black grows no strands, white the "
     "panel's density. Empty: none."},
    {"length_map", "Length map", "maps", FieldType::Path, &Coat::length_map, 0, 0,
     "Image file (PNG or JPEG) over the model's UVs scaling `length`: black is bare, white the panel's "
     "length (strands are cut, not squashed). Empty: none."},
    {"color_map", "Colour map", "maps", FieldType::Path, &Coat::color_map, 0, 0,
     "Image file (PNG or JPEG) over the model's UVs by which the coat's colours are scaled, from the "
     "roots to the ends of the strands. Empty: the model's own colour texture if its material has one, else none."},

    // The comb: the scene's (the skin's direction, shared), and how much each coat follows it.
    {"comb_direction", "Comb direction", "comb", FieldType::Vec3, &Scene::comb_direction, -1, 1,
     "Which way the fur lies, in the model's own space (x, y, z; 0,-1,0 combs it down), projected on the "
     "skin at every point. 0,0,0: none (the comb map alone, if any).",
     {}, true, false, nullptr, false, true},
    {"comb_strength", "Comb strength", "comb", FieldType::Float, &Scene::comb_strength, 0, 1,
     "How far the combed strands lean: 0 stands them along the normal, 1 lays them close to the skin "
     "(80 degrees). Wind, gravity and inertia bend them further; none goes under the skin."},
    {"comb_map", "Comb map", "comb", FieldType::Path, &Scene::comb_map, 0, 0,
     "A flow map over the model's UVs (PNG), added to the comb direction: red and green are the direction "
     "along the surface's +s and +t (0..255, 128 is none, as Fast Fur's and ShellFurURP's maps), and the "
     "vector's length scales the strength. Empty: none."},
    {"groom_map_size", "Groom map size", "comb", FieldType::Int, &Scene::groom_map_size, 64, 4096,
     "The side, in texels, of the maps a groom paints anew (furlab groom, the brushes); a map the look "
     "already names is painted at its own size.",
     {}, false},
    {"comb_follow", "Follows the comb", "comb", FieldType::Float, &Coat::comb_follow, 0, 1,
     "How much this coat lies along the comb: 1 fully, 0 stands up whatever the comb (guard hairs that "
     "bristle over a sleek undercoat)."},
});

}  // namespace

std::span<const FieldInfo> fields() { return kFields; }

template <class S> std::span<const FieldInfo* const> field_table() {
    static const std::vector<const FieldInfo*> rows = [] {
        std::vector<const FieldInfo*> out;
        for (const FieldInfo& f : kFields)
            if (f.scope == scope_of<S>()) out.push_back(&f);
        return out;
    }();
    return rows;
}
template std::span<const FieldInfo* const> field_table<Coat>();
template std::span<const FieldInfo* const> field_table<Scene>();
template std::span<const FieldInfo* const> field_table<Motion>();
template std::span<const FieldInfo* const> field_table<View>();

const FieldInfo* find_field(std::string_view key) {
    for (const FieldInfo& f : kFields)
        if (f.key == key) return &f;
    return nullptr;
}

const Look& default_params() {
    static const Look defaults{};
    return defaults;
}

namespace {
// The text of a typed reference; `model_path` is the scene's path for an enum that also
// takes a path (`model`).
struct FormatRef {
    const FieldInfo& field;
    const std::string* model_path;
    static std::string vec(const glm::vec3& v) {
        return format_number(v.x) + "," + format_number(v.y) + "," + format_number(v.z);
    }
    std::string operator()(IntCRef k) const { return std::to_string(k.value); }
    std::string operator()(FloatCRef k) const { return format_number(k.value); }
    std::string operator()(BoolCRef k) const { return k.value ? "true" : "false"; }
    std::string operator()(EnumCRef k) const {
        if (field.path_member && k.value == static_cast<int>(k.options.size())) return *model_path;
        // An index outside the options (never set by the parsers) shows as a number.
        if (k.value >= 0 && k.value < static_cast<int>(k.options.size()))
            return std::string(k.options[static_cast<size_t>(k.value)]);
        return std::to_string(k.value);
    }
    std::string operator()(ColorCRef k) const { return vec(k.value); }
    std::string operator()(Vec3CRef k) const { return vec(k.value); }
    std::string operator()(PathCRef k) const { return k.value; }
};
}  // namespace

std::string format_value(const FieldInfo& field, const Look& p, int coat) {
    return visit_field(field, p, coat, FormatRef{field, field.path_member ? &(p.scene.*field.path_member) : nullptr});
}

std::string model_key(const Look& p) {
    if (p.scene.model == Model::file) return "file:" + p.scene.model_path;
    return p.scene.model == Model::teapot ? "teapot" : "sphere";
}

const std::string* file_path_of(const FieldInfo& field, const Look& p, int coat) {
    const std::string* path = nullptr;
    if (field.type == FieldType::Path)
        path = visit_field(field, p, coat, overloaded{[](PathCRef k) { return &k.value; },
                                                      [](auto) { return static_cast<const std::string*>(nullptr); }});
    else if (field.path_member &&
             visit_field(field, p, overloaded{[&](EnumCRef k) { return k.value == static_cast<int>(field.options.size()); },
                                              [](auto) { return false; }}))
        path = &(p.scene.*field.path_member);
    return path && !path->empty() ? path : nullptr;
}

std::string* file_path_of(const FieldInfo& field, Look& p, int coat) {
    return const_cast<std::string*>(file_path_of(field, static_cast<const Look&>(p), coat));
}

float wrapped_s_frequency(float frequency) {
    const float pi = std::numbers::pi_v<float>;
    return pi * std::max(1.0f, std::round(frequency / pi));
}

}  // namespace furlab
