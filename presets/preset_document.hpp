// preset_document.hpp: internal to presets/: parses preset text into the ordered JSON
// document the reader and migrations work on, in time linear in the text. It exists
// because nlohmann's own ordered_json parser looks each key up by a linear scan (a
// preset with 100,000 keys took seconds) and drops duplicate keys silently; this one
// indexes keys per object and reports each duplicate by its JSON path. It does not
// judge the content: that is preset_read.cpp.
#pragma once

#include "presets/preset.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace furlab::preset_detail {

// Parses `text` as one JSON value into `doc`. A repeated key keeps its first position
// and its last value (as nlohmann does); each repeat adds one to `duplicate_count`,
// and the first `max_paths` append their JSON path to `duplicates`. Syntax errors throw nlohmann's exceptions (parse_error with the byte
// offset, out_of_range for a number too large), as nlohmann::json::parse does.
void parse_document_text(std::string_view text, nlohmann_json_document& doc, std::vector<std::string>& duplicates,
                         size_t max_paths, size_t& duplicate_count);

// JSON pointer escaping of a key (RFC 6901): "~" as "~0", "/" as "~1".
std::string pointer_key(const std::string& key);

}  // namespace furlab::preset_detail
