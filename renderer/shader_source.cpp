// shader_source.cpp: #include expansion with #line bookkeeping (see header).
#include "renderer/shader_source.hpp"

#include "renderer/shader_files.hpp"

#include <algorithm>

namespace furlab {
namespace {

constexpr int kMaxDepth = 8;

bool expand(const std::filesystem::path& path, int depth, ShaderSource& out, std::string& error) {
    if (depth > kMaxDepth) {
        error = path.string() + ": includes nest deeper than " + std::to_string(kMaxDepth) + " (a cycle?)";
        return false;
    }
    auto text = read_text_file(path, error);
    if (!text) return false;
    const int number = static_cast<int>(out.files.size());
    out.files.push_back(path.string());

    int line_no = 0;
    size_t pos = 0;
    while (pos < text->size()) {
        size_t end = text->find('\n', pos);
        if (end == std::string::npos) end = text->size();
        std::string line = text->substr(pos, end - pos);
        pos = end + 1;
        ++line_no;
        size_t first = line.find_first_not_of(" \t");
        if (first != std::string::npos && line.compare(first, 8, "#include") == 0) {
            size_t open = line.find('"', first + 8);
            size_t close = open == std::string::npos ? open : line.find('"', open + 1);
            if (close == std::string::npos || close == open + 1) {
                error = path.string() + ":" + std::to_string(line_no) + ": expected #include \"file\"";
                return false;
            }
            std::filesystem::path inc = path.parent_path() / line.substr(open + 1, close - open - 1);
            if (!expand(inc, depth + 1, out, error)) {
                error = path.string() + ":" + std::to_string(line_no) + ": in this include: " + error;
                return false;
            }
            continue;
        }
        out.text += line;
        out.text += '\n';
        out.lines.push_back({number, line_no});
    }
    return true;
}

}  // namespace

void ShaderSource::insert_after_first_line(const std::string& block) {
    size_t eol = text.find('\n');
    if (eol == std::string::npos || block.empty()) return;
    text.insert(eol + 1, block);
    size_t count = static_cast<size_t>(std::count(block.begin(), block.end(), '\n'));
    SourceLine first = lines.empty() ? SourceLine{0, 1} : lines.front();
    lines.insert(lines.begin() + (lines.empty() ? 0 : 1), count, first);
}

std::optional<ShaderSource> load_shader_source(const std::filesystem::path& path, std::string& error) {
    ShaderSource src;
    if (!expand(path, 0, src, error)) return std::nullopt;
    return src;
}

}  // namespace furlab
