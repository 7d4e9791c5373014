// param_search.cpp: case-insensitive word matching over a field's texts (see header).
#include "ui/param_search.hpp"

#include <algorithm>
#include <cctype>

namespace furlab {
namespace {

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

bool contains(std::string_view text, std::string_view word) {
    return std::search(text.begin(), text.end(), word.begin(), word.end(),
                       [](char a, char b) { return lower(a) == lower(b); }) != text.end();
}

}  // namespace

bool field_matches(const FieldInfo& field, std::string_view query) {
    size_t i = 0;
    while (i < query.size()) {
        while (i < query.size() && std::isspace(static_cast<unsigned char>(query[i]))) ++i;
        size_t j = i;
        while (j < query.size() && !std::isspace(static_cast<unsigned char>(query[j]))) ++j;
        if (j > i) {
            const std::string_view word = query.substr(i, j - i);
            if (!contains(field.label, word) && !contains(field.key, word) && !contains(field.group, word) &&
                !contains(field.description, word))
                return false;
        }
        i = j;
    }
    return true;
}

}  // namespace furlab
