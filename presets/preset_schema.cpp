// preset_schema.cpp: the JSON Schema of the preset format, generated from the field
// table (presets/preset.schema.json is its output; a test keeps the two equal). Not
// used to validate: the reader's own checks give better messages.
#include "presets/preset.hpp"

#include "params/coats.hpp"
#include "params/field_visit.hpp"

#include <nlohmann/json.hpp>

namespace furlab {
namespace {

using json = nlohmann::ordered_json;

void three_numbers(json& s, const FieldInfo& f) {
    s["type"] = "array";
    s["items"] = json{{"type", "number"}, {"minimum", f.min}, {"maximum", f.max}};
    s["minItems"] = 3;
    s["maxItems"] = 3;
}


// The schema of each field of `scope` (every field for version 1's /params), by key.
json field_schemas(Scope scope, bool any_scope) {
    json props = json::object();
    for (const FieldInfo& f : fields()) {
        if (!any_scope && f.scope != scope) continue;
        json s{{"description", std::string(f.description)}};
        visit_field(f, default_params(), overloaded{
            [&](IntCRef) { s["type"] = "integer"; s["minimum"] = f.min; s["maximum"] = f.max; },
            [&](FloatCRef) { s["type"] = "number"; s["minimum"] = f.min; s["maximum"] = f.max; },
            [&](BoolCRef) { s["type"] = "boolean"; },
            [&](EnumCRef k) {
                json options = json::array();
                for (auto o : k.options) options.push_back(std::string(o));
                if (f.path_member)  // or a mesh file's path, relative to the preset's folder
                    s["anyOf"] = json::array({json{{"enum", options}}, json{{"type", "string"}, {"minLength", 1}}});
                else
                    s["enum"] = options;
            },
            [&](ColorCRef) { three_numbers(s, f); },
            [&](Vec3CRef) { three_numbers(s, f); },
            [&](PathCRef) { s["type"] = "string"; },  // an image file, relative to the preset's folder; "" none
        });
        props[std::string(f.key)] = s;
    }
    return props;
}

json settings_object(Scope scope, const char* description) {
    return json{{"description", description}, {"type", "object"}, {"properties", field_schemas(scope, false)},
                {"additionalProperties", false}};
}

}  // namespace

std::string preset_schema_json() {
    json coat_props = field_schemas(Scope::coat, false);
    coat_props["name"] = json{{"type", "string"}, {"description", "The coat's name, as its tab shows it."}};
    coat_props["visible"] = json{{"type", "boolean"}, {"description", "Whether the coat is drawn."}};
    json schema{
        {"$schema", "https://json-schema.org/draft/2020-12/schema"},
        {"$id", "https://furlab.invalid/preset.schema.json"},
        {"title", "furlab preset"},
        {"description", "A furlab look (generated from the field table by 'furlab preset schema')."},
        {"type", "object"},
        {"required", json::array({"format", "version"})},
        {"properties",
         {{"format", {{"const", "furlab-preset"}}},
          {"version", {{"type", "integer"}, {"minimum", 1}, {"maximum", kPresetVersion}}},
          {"name", {{"type", "string"}}},
          {"description", {{"type", "string"}}},
          {"shaders", {{"type", "string"}, {"description", "The shader folder the look was made with: shipped, or the "
                                                            "name of a folder of the artist's."}}},
          {"scene", settings_object(Scope::scene, "The scene: the model, how it stands, the background, the light and the comb.")},
          {"view", settings_object(Scope::view, "How the frame is drawn: shells, method, anti-aliasing, silhouettes, "
                                                "blur and the noise field.")},
          {"motion", settings_object(Scope::motion, "Wind, gravity and inertia: one for the whole look.")},
          {"coats",
           {{"description", "The coats, bottom up (an undercoat first, guard hairs after it); each draws over the "
                            "ones below it where its strands are higher."},
            {"type", "array"}, {"minItems", 1}, {"maxItems", kMaxCoats},
            {"items", {{"type", "object"}, {"properties", coat_props}, {"additionalProperties", false}}}}},
          {"params", {{"description", "Version 1 only: every setting, as one coat."}, {"type", "object"},
                      {"properties", field_schemas(Scope::coat, true)}, {"additionalProperties", false}}},
          {"shader_params",
           {{"description", "Values of the shaders' own @param/@color/@toggle uniforms, by uniform name."},
            {"type", "object"},
            {"additionalProperties",
             {{"oneOf", json::array({json{{"type", "number"}}, json{{"type", "boolean"}},
                                     json{{"type", "array"}, {"items", {{"type", "number"}}},
                                          {"minItems", 3}, {"maxItems", 3}}})}}}}}}},
    };
    return schema.dump(2) + "\n";
}

}  // namespace furlab
