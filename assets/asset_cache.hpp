// asset_cache.hpp: the models and maps of a session, loaded from the files the looks
// name: a mesh file's model (imported in the worker process, with its silhouette
// edges' adjacency ready), and each map image decoded once and again whenever its
// file changes on disk (a map painted in another program shows at the next frame),
// with a model file's embedded colour texture. The editor and the commands own one
// and load into it (prepare(), or the editor's import worker); the renderer only
// reads it and uploads what it finds, so a frame never waits for a file. Every asset
// has an id that changes when it is loaded again, which is how the renderer knows to
// upload it anew. No GL: what becomes a texture or a buffer is the renderer's.
#pragma once

#include "assets/environment.hpp"
#include "assets/image.hpp"
#include "geometry/mesh.hpp"
#include "geometry/silhouette_edges.hpp"
#include "params/fur_params.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace furlab {

// A mesh file's model, ready for the renderer's upload.
struct ModelAsset {
    std::shared_ptr<const Mesh> mesh;  // shared with the renderer's upload: one copy
    SilhouetteEdges::Adjacency adjacency;
    uint64_t id = 0;  // set by the cache
};

// A map as the shaders sample it: rows bottom first (GL's and assimp's t = 0 is the
// image's bottom), the image's colour in rgb and its luminance (Rec. 709) in alpha,
// which the density and length maps read (white is 255: exactly 1, as no map).
struct MapImage {
    Image image;
    uint64_t id = 0;
    // A map painted in memory (the editor's Groom mode) changes in place: `revision`
    // grows with each change, and `changes` holds the last few as rectangles of the
    // image (rows bottom first, inclusive), so that an upload takes only those texels.
    struct Change {
        uint64_t revision = 0;
        int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    };
    uint64_t revision = 0;
    std::vector<Change> changes;
};

// An environment as a frame lights with it: the panorama and its diffuse light.
struct EnvironmentAsset {
    FloatImage panorama;
    std::array<glm::vec3, 9> sh{};  // irradiance_sh(panorama)
    uint64_t id = 0;                // new whenever the panorama is
};

class AssetCache {
public:
    // A mesh with everything but the upload done (the adjacency: seconds at a million
    // triangles), on any thread: the editor's worker prepares, the frame adds.
    static ModelAsset prepare_model(Mesh mesh);

    // Imports the mesh file `path` now (once: later calls reuse it or its error); true
    // for a path already held. False with `error` ("FILE: what is wrong").
    bool load_model(const std::string& path, std::string& error, std::vector<std::string>* warnings = nullptr);
    // Takes a model imported elsewhere (the editor's worker) in place of what `path`
    // held before.
    void add_model(const std::string& path, ModelAsset&& model);
    // `path` is being imported elsewhere: a look naming it draws the sphere until
    // add_model() or model_failed() settles it.
    void defer_model(const std::string& path) { deferred_.insert(path); }
    void model_failed(const std::string& path, const std::string& error);
    const ModelAsset* model(const std::string& path) const;
    // Why `path` did not load; nullptr when it did, or was never tried.
    const std::string* model_error(const std::string& path) const;
    bool deferred(const std::string& path) const { return deferred_.count(path) > 0; }
    bool holds_model(const std::string& path) const { return models_.count(path) > 0; }
    // Loaded or failed: a look naming it draws without importing anything.
    bool knows_model(const std::string& path) const { return holds_model(path) || errors_.count(path) > 0; }

    // The map image `path` (a file, or a model's embedded texture "FILE#*N"), loaded
    // now, or again when its file changed since. nullptr with `error` ("FILE: what is
    // wrong") when it does not read; tried again once the file changes.
    const MapImage* load_map(const std::string& path, std::string& error);
    // The map as last loaded (nullptr with its error, or "not loaded"): what a frame
    // reads, never touching the file.
    const MapImage* map(const std::string& path, std::string& error) const;
    // A map painted in memory under `key` (no file: "groom:..."), `painted` with rows
    // top first as files have them. With `rect` (x0, y0, x1, y1 inclusive, in
    // `painted`'s rows) only those texels are taken and logged as a change of the map
    // as it was; without it, or at another size, the whole map is taken anew (a new id).
    struct PaintRect {
        int x0, y0, x1, y1;
    };
    void put_map(const std::string& key, const Image& painted, const PaintRect* rect = nullptr);
    void drop_map(const std::string& key) { maps_.erase(key); }
    // Bytes of a texture inside a model file, decoded once under `key`.
    void add_embedded(const std::string& key, std::string_view bytes);
    // Whether any of `paths` changed on disk since it was loaded (or was never
    // loaded): a stat each, for the editor's decision to draw again.
    bool maps_changed(const std::vector<std::string>& paths) const;
    // The same for every map a frame of `look` draws (map_paths).
    bool maps_changed(const Look& look) const { return maps_changed(map_paths(look)); }

    // `look` with color_map set to its model's colour texture when it has none and the
    // model has one (as loaded now; `look` itself when nothing changes).
    Look with_model_maps(const Look& look) const;
    // The colour texture the look's model names ("" for none, or a built-in model).
    std::string model_color_texture(const Look& look) const;
    // Every path whose map a frame of `look` draws (every coat's, the model's texture
    // standing in for an empty color_map).
    std::vector<std::string> map_paths(const Look& look) const;

    // The environment a look names: a generated one (made once), or its .hdr file,
    // loaded now (load_environment: again when the file changed) or as last loaded
    // (environment). nullptr for none, or with `error` ("FILE: what is wrong") when
    // the file does not read: the frame then lights with the constant ambient.
    const EnvironmentAsset* load_environment(const Look& look, std::string& error);
    const EnvironmentAsset* environment(const Look& look, std::string& error) const;

    // What a frame of `look` needs, loaded now: its model file (unless deferred, or
    // `import_models` is false: the editor imports on its worker), the model's
    // embedded texture, every coat's maps and its environment file, again where a
    // file changed.
    // Failures are kept (the frame draws without them and says why); `notes` gets the
    // import's warnings. The first failure of a file the look names, as "FILE: what is
    // wrong", is returned with its field's key in `failed_key` (a map's, or "model");
    // empty when all loaded (a model's own texture that does not read is no failure).
    std::string prepare(const Look& look, std::vector<std::string>* notes = nullptr,
                        std::string* failed_key = nullptr, bool import_models = true);

private:
    struct Stamp {
        bool exists = false;
        std::filesystem::file_time_type time{};
        std::uintmax_t size = 0;
        bool operator==(const Stamp&) const = default;
    };
    struct MapEntry {
        MapImage map;
        Stamp stamp;
        std::string error;
        bool embedded = false, loaded = false;
    };
    static Stamp stamp_of(const std::string& path);
    bool decode(MapEntry& e, const std::string& name, std::string_view bytes, bool from_file);
    std::map<std::string, ModelAsset> models_;
    std::map<std::string, std::string> errors_;
    std::set<std::string> deferred_;
    std::map<std::string, MapEntry> maps_;
    struct EnvironmentEntry {
        EnvironmentAsset asset;
        Stamp stamp;
        std::string error;
    };
    std::map<std::string, EnvironmentEntry> environments_;
    std::set<std::string> embedded_done_;  // model files whose texture was handed over
    uint64_t next_id_ = 1;
};

}  // namespace furlab
