// field_names.cpp: the field table's words: the nearest key to a misspelt one (for
// "did you mean"), and the names of scopes and field types in messages. Not the
// table itself (fur_params.cpp).
#include "params/fur_params.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace furlab {
namespace {

size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1] ? 1u : 0u)});
            diag = up;
        }
    }
    return row[b.size()];
}

}  // namespace

std::string_view nearest_key(std::string_view unknown) {
    std::string_view best;
    size_t best_d = SIZE_MAX;
    for (const FieldInfo& f : fields()) {
        size_t d = edit_distance(unknown, f.key);
        // A key that contains the typed word ("tilt" -> "normal_tilt") is a good hint too.
        if (unknown.size() >= 3 && f.key.find(unknown) != std::string_view::npos) d = std::min(d, size_t{2});
        if (d < best_d) {
            best_d = d;
            best = f.key;
        }
    }
    // Beyond about half the word, a suggestion is noise rather than help.
    if (best_d > std::max<size_t>(2, unknown.size() / 2)) return {};
    return best;
}

const char* scope_name(Scope scope) {
    switch (scope) {
    case Scope::scene: return "scene";
    case Scope::coat: return "coat";
    case Scope::motion: return "motion";
    case Scope::view: return "view";
    }
    return "?";
}

const char* field_type_name(FieldType type) {
    switch (type) {
    case FieldType::Int: return "integer";
    case FieldType::Float: return "number";
    case FieldType::Bool: return "boolean";
    case FieldType::Enum: return "enum";
    case FieldType::Color: return "colour";
    case FieldType::Vec3: return "vec3";
    case FieldType::Path: return "path";
    }
    return "?";
}

}  // namespace furlab
