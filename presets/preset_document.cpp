// preset_document.cpp: the linear-time preset document parser (see header): a SAX
// handler that builds the ordered_json document with a key index per open object.
#include "presets/preset_document.hpp"

#include <unordered_map>

namespace furlab::preset_detail {
namespace {

using json = nlohmann_json_document;

class DocumentBuilder {
public:
    DocumentBuilder(json& root, std::vector<std::string>& duplicates, size_t max_paths, size_t& count)
        : root_(root), duplicates_(duplicates), max_paths_(max_paths), count_(count) {}

    bool null() { return put(nullptr); }
    bool boolean(bool v) { return put(v); }
    bool number_integer(json::number_integer_t v) { return put(v); }
    bool number_unsigned(json::number_unsigned_t v) { return put(v); }
    bool number_float(json::number_float_t v, const json::string_t&) { return put(v); }
    bool string(json::string_t& v) { return put(std::move(v)); }
    bool binary(json::binary_t& v) { return put(json::binary(std::move(v))); }

    bool start_object(std::size_t) { return open(json::object()); }
    bool start_array(std::size_t) { return open(json::array()); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }

    bool key(json::string_t& k) {
        Frame& top = stack_.back();
        json::object_t& obj = top.container->get_ref<json::object_t&>();
        auto [it, inserted] = top.index.try_emplace(k, obj.size());
        top.key = k;
        if (inserted) {
            // ordered_map is a vector of pairs: appending directly skips its linear
            // search for an existing key, which the index has already done.
            obj.emplace_back(std::move(k), nullptr);
            top.pending = &obj.back().second;
        } else {
            // The path is built only for the first few: a deep document with many
            // repeats would otherwise cost depth x repeats.
            if (++count_ <= max_paths_) duplicates_.push_back(path_of_stack() + "/" + pointer_key(top.key));
            top.pending = &(obj.begin() + static_cast<std::ptrdiff_t>(it->second))->second;
            *top.pending = nullptr;
        }
        return true;
    }

    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
        // Rethrown as its own type, so the caller handles it as after json::parse.
        if (auto* pe = dynamic_cast<const json::parse_error*>(&e)) throw *pe;
        if (auto* oe = dynamic_cast<const json::out_of_range*>(&e)) throw *oe;
        throw json::other_error::create(501, e.what(), nullptr);
    }

private:
    struct Frame {
        json* container = nullptr;
        // This container's last JSON pointer step ("/params", "/3"), not its whole
        // pointer: a path per frame would cost depth squared on deep nesting.
        std::string step;
        std::string key;  // the member the next value belongs to (objects)
        json* pending = nullptr;
        std::unordered_map<std::string, size_t> index;  // key -> position (objects)
    };

    std::string path_of_stack() const {
        std::string path;
        for (const Frame& f : stack_) path += f.step;
        return path;
    }

    // Where the next value goes; `step` gets its last JSON pointer step.
    json* slot(std::string* step) {
        if (stack_.empty()) return &root_;
        Frame& top = stack_.back();
        if (top.container->is_array()) {
            if (step) *step = "/" + std::to_string(top.container->size());
            top.container->push_back(nullptr);
            return &top.container->back();
        }
        if (step) *step = "/" + pointer_key(top.key);
        return top.pending;
    }

    template <class V> bool put(V&& v) {
        *slot(nullptr) = json(std::forward<V>(v));
        return true;
    }

    bool open(json empty) {
        std::string step;
        json* target = slot(&step);
        *target = std::move(empty);
        // Pointers into the parent stay valid: the parent grows only after this closes.
        Frame frame;
        frame.container = target;
        frame.step = std::move(step);
        stack_.push_back(std::move(frame));
        return true;
    }

    bool close() {
        stack_.pop_back();
        return true;
    }

    json& root_;
    std::vector<std::string>& duplicates_;
    size_t max_paths_;
    size_t& count_;
    std::vector<Frame> stack_;
};

}  // namespace

std::string pointer_key(const std::string& k) {
    std::string out;
    for (char c : k) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

void parse_document_text(std::string_view text, nlohmann_json_document& doc, std::vector<std::string>& duplicates,
                         size_t max_paths, size_t& duplicate_count) {
    DocumentBuilder builder(doc, duplicates, max_paths, duplicate_count);
    json::sax_parse(text.begin(), text.end(), &builder);
}

}  // namespace furlab::preset_detail
