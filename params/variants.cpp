// variants.cpp: the shader variant of a look (declared in fur_params.hpp): the
// `#define`s its switches compile in, and the key that tells variants apart.
#include "params/fur_params.hpp"

#include "params/field_visit.hpp"
#include "params/strand_grid.hpp"

#include <cctype>

namespace furlab {
namespace {
// Whether anything bends the strands: wind, gravity, or the lag of inertia (which
// adds to the same force in wind.glsl, so FURLAB_WIND compiles it in).
bool bends(const Look& p) { return p.motion.wind_strength > 0 || p.motion.gravity > 0 || p.motion.inertia > 0; }
// Whether any map is set: without one the shaders sample none (FURLAB_MAPS 0).
bool any_map(const Look& p) {
    for (const FieldInfo& f : fields())
        if (f.type == FieldType::Path && f.shades && file_path_of(f, p)) return true;
    return false;
}

// The 0 or 1 of a variant field: a Bool, or a two-option Enum's index.
int variant_value(const FieldInfo& f, const Look& p) {
    return visit_field(f, p, overloaded{[](BoolCRef k) { return k.value ? 1 : 0; },
                                        [](EnumCRef k) { return k.value != 0 ? 1 : 0; },
                                        [](auto) { return 0; }});
}

// The strands pattern's smaller search (params/strand_grid.hpp), never for the seed:
// its programs stay the ones they were.
// Whether the rig is more than a white key at 1: a fill or rim light on, or a key
// of another colour or strength. Otherwise the programs are the one light's.
bool rig(const Look& p) {
    const Scene& s = p.scene;
    return s.fill_intensity > 0 || s.rim_intensity > 0 || s.key_intensity != 1.0f || s.key_color != glm::vec3(1.0f);
}

// Whether the environment lights the look (FURLAB_ENV).
bool lit_by_environment(const Look& p) {
    return p.scene.environment != Environment::none && p.scene.environment_intensity > 0;
}

// Whether the fur shadows itself (FURLAB_SELF_SHADOW): the opacity map is drawn.
bool self_shadowed(const Look& p) { return p.scene.self_shadow > 0; }

bool strand_near4(const Look& p) {
    return p.coats[0].pattern == Pattern::strands && strand_grid(p).near4;
}

}  // namespace

std::string variant_defines(const Look& p) {
    // Features that are off when their strengths are zero compile out too.
    std::string out = std::string("#define FURLAB_NOISE ") +
                      (p.coats[0].noise_distortion > 0 || p.coats[0].noise_frequency_variation > 0 ? "1\n" : "0\n") +
                      "#define FURLAB_WIND " + (bends(p) ? "1\n" : "0\n") +
                      "#define FURLAB_MAPS " + (any_map(p) ? "1\n" : "0\n") +
                      "#define FURLAB_RIG " + (rig(p) ? "1\n" : "0\n") +
                      "#define FURLAB_ENV " + (lit_by_environment(p) ? "1\n" : "0\n") +
                      "#define FURLAB_SELF_SHADOW " + (self_shadowed(p) ? "1\n" : "0\n");
    for (const FieldInfo& f : fields()) {
        if (!f.variant) continue;
        std::string name(f.key);
        for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        out += "#define FURLAB_" + name + (variant_value(f, p) ? " 1\n" : " 0\n");
    }
    return out + "#define FURLAB_STRAND_NEAR4 " + (strand_near4(p) ? "1\n" : "0\n");
}

std::vector<std::string> variant_define_names() {
    std::vector<std::string> names{"FURLAB_NOISE", "FURLAB_WIND", "FURLAB_MAPS", "FURLAB_RIG", "FURLAB_ENV",
                                    "FURLAB_SELF_SHADOW"};
    for (const FieldInfo& f : fields()) {
        if (!f.variant) continue;
        std::string name(f.key);
        for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        names.push_back("FURLAB_" + name);
    }
    names.push_back("FURLAB_STRAND_NEAR4");
    return names;
}

unsigned variant_key(const Look& p) {
    unsigned key = (p.coats[0].noise_distortion > 0 || p.coats[0].noise_frequency_variation > 0 ? 1u : 0u) |
                   (bends(p) ? 2u : 0u) | (any_map(p) ? 4u : 0u) | (rig(p) ? 8u : 0u) |
                   (lit_by_environment(p) ? 16u : 0u) | (self_shadowed(p) ? 32u : 0u);
    unsigned bit = 64;
    for (const FieldInfo& f : fields()) {
        if (!f.variant) continue;
        if (variant_value(f, p)) key |= bit;
        bit <<= 1;
    }
    key |= strand_near4(p) ? bit : 0u;
    // The method selects which programs a variant holds (program_table.hpp), not any
    // shader's text: a key bit, no #define (so `shaders check` does not validate every
    // combination twice).
    return key | (p.view.method == Method::march ? bit << 1 : 0u);
}

}  // namespace furlab
