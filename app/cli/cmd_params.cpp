// cmd_params.cpp: `furlab params`: the field table, for people (a text table) and
// for scripts (--json: one array of objects). The parameter table of docs/parameters.md is made
// from this output, so it cannot drift from the code.
#include "app/cli/cli_args.hpp"
#include "app/cli/commands.hpp"
#include "params/field_visit.hpp"
#include "params/param_parse.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace furlab::cli {

namespace {
const char* kHelp =
    "usage: furlab params [--json | --markdown]\n"
    "Lists every parameter: key, what it belongs to (scene, coat, motion, view), group,\n"
    "type, range, default and description. A coat's setting is each coat's own.\n"
    "  --json       one JSON array of objects with key, label, scope, group, type, min, max,\n"
    "               default, options (enums) and description\n"
    "  --markdown   the table docs/parameters.md shows (a test keeps the two equal)\n";

nlohmann::json default_json(const FieldInfo& f) {
    const Look& d = default_params();
    auto array = [](const glm::vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
    return visit_field(f, d, overloaded{
        [](IntCRef k) { return nlohmann::json(k.value); },
        [](FloatCRef k) { return nlohmann::json(k.value); },
        [](BoolCRef k) { return nlohmann::json(k.value); },
        [&](EnumCRef) { return nlohmann::json(format_value(f, d)); },
        [&](ColorCRef k) { return array(k.value); },
        [&](Vec3CRef k) { return array(k.value); },
        [](PathCRef k) { return nlohmann::json(k.value); },
    });
}
}  // namespace

int cmd_params(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    Options opts;
    // --markdown is this command's own flag; the shared parser knows the rest.
    bool markdown = false;
    std::vector<std::string> rest;
    for (const std::string& a : args) {
        if (a == "--markdown") markdown = true;
        else rest.push_back(a);
    }
    int rc = parse_options(rest, {"--json"}, "params", opts, err);
    if (rc != kOk) return rc;
    if (opts.help) {
        out << kHelp;
        return kOk;
    }
    if (opts.json) {
        nlohmann::json list = nlohmann::json::array();
        for (const FieldInfo& f : fields()) {
            nlohmann::json o{{"key", f.key},   {"label", f.label}, {"scope", scope_name(f.scope)}, {"group", f.group},
                             {"type", field_type_name(f.type)}, {"min", f.min}, {"max", f.max},
                             {"default", default_json(f)}, {"description", f.description}};
            if (f.type == FieldType::Enum) o["options"] = f.options;
            list.push_back(o);
        }
        out << list.dump(2) << "\n";
        return kOk;
    }
    if (markdown) {
        // A '|' inside a cell would end it.
        auto cell = [](std::string s) {
            for (size_t i = s.find('|'); i != std::string::npos; i = s.find('|', i + 2)) s.replace(i, 1, "\\|");
            return s;
        };
        out << "| key | of | group | type | default | accepts | description |\n";
        out << "| --- | --- | --- | --- | --- | --- | --- |\n";
        for (const FieldInfo& f : fields()) {
            // An empty default (a map: none) as words: an empty code span shows as two backticks.
            const std::string def = format_value(f, default_params());
            out << "| `" << f.key << "` | " << scope_name(f.scope) << " | " << f.group << " | " << field_type_name(f.type) << " | "
                << (def.empty() ? std::string("(none)") : "`" + def + "`") << " | " << cell(expected_text(f)) << " | "
                << cell(std::string(f.description)) << " |\n";
        }
        return kOk;
    }
    char line[512];
    std::snprintf(line, sizeof line, "%-18s %-6s %-9s %-8s %-22s %s\n", "key", "of", "group", "type", "default",
                  "expected");
    out << line;
    for (const FieldInfo& f : fields()) {
        std::snprintf(line, sizeof line, "%-18s %-6s %-9s %-8s %-22s %s\n", std::string(f.key).c_str(), scope_name(f.scope),
                      std::string(f.group).c_str(), field_type_name(f.type),
                      format_value(f, default_params()).c_str(), expected_text(f).c_str());
        out << line << "    " << f.description << "\n";
    }
    return kOk;
}

}  // namespace furlab::cli
