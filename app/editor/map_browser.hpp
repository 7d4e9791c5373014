// map_browser.hpp: the file browser of a map field (the "..." beside Density map,
// Length map and Colour map): ui/file_browser's window for images, with a preview of
// the image under the pointer. The image is read through the one reader and decoded
// off the frame loop (a std::async task; an 8k PNG takes a second), shrunk to a
// preview's size there, and becomes a GL texture here, on the editor's side (ui/
// makes no GL calls). And the UV layout an artist paints a map on. Not here: what the
// chosen file does to the look (the field is
// set by the editor, and the renderer loads the map), or the model's browser.
#pragma once

#include "params/fur_params.hpp"
#include "renderer/gl_handles.hpp"
#include "geometry/mesh.hpp"
#include "renderer/render_target.hpp"
#include "ui/file_browser.hpp"

#include <functional>
#include <future>
#include <optional>
#include <string>
#include <utility>

namespace furlab::cli {

// Writes the UV layout of `mesh` (renderer/uv_layout.hpp) at the size of the first
// map `look` sets (else 2048x2048), into that map's folder, else the model file's,
// else `fallback_folder`, as MODEL-uv-layout.png (-2, -3, ... rather than over a file
// there). The path written, or "" with `error`.
std::string write_uv_layout(const Mesh& mesh, const Look& look, const std::string& fallback_folder,
                            std::string& error);

class MapBrowser {
public:
    // Opens the browser for the map field `key`, in the folder of its current file
    // (`current`), else of the model file (`model_path`), else the working directory.
    void open(const std::string& key, const std::string& current, const std::string& model_path);
    // Draws it while open: the file chosen this frame for field(), or "" for "No map".
    // `tell` receives what --test-events says ("map browser open in ...", "map preview
    // FILE WxH", each entry's place once drawn).
    std::optional<std::string> draw(const std::function<void(const std::string&)>& tell);
    const std::string& field() const { return browser_.field; }
    // View > Export UV layout... was chosen: the editor writes it (write_uv_layout).
    void ask_uv_layout() { uv_layout_asked_ = true; }
    bool take_uv_layout_request() { return std::exchange(uv_layout_asked_, false); }
    bool is_open() const { return browser_.open; }
    void close() { browser_.open = false; }

private:
    struct Decoded {
        std::string path;
        std::optional<Image> image;  // shrunk to at most kPreviewSide a side
        std::string error;
        int width = 0, height = 0;  // the file's own size
    };
    static constexpr int kPreviewSide = 256;
    void poll_preview();

    FileBrowserState browser_;
    std::future<Decoded> decoding_;
    std::string decoding_path_;
    gl::Texture texture_;
    bool told_open_ = false, uv_layout_asked_ = false;
    std::string told_entries_, told_preview_;
};

}  // namespace furlab::cli
