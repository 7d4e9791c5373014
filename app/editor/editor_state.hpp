// editor_state.hpp: parts of the Editor's state that are whole concerns of their
// own: a model file being imported on a worker (editor_model.cpp), the model's outline
// on screen (editor_light.cpp) and the Groom mode's document, surface and brush
// (editor_groom.cpp). Plain data the Editor owns;
// no behaviour here.
#pragma once

#include "assets/asset_cache.hpp"
#include "geometry/mesh_pick.hpp"
#include "geometry/mesh_worker.hpp"
#include "groom/groom_document.hpp"
#include "ui/groom_panel.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include <array>
#include <atomic>
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>

namespace furlab::cli {

// A model file being imported off the frame loop. The worker writes `mesh` or
// `error` and then sets `done`; the main thread reads them only after `done`.
struct ModelLoad {
    std::string path;
    std::atomic<float> progress{0.0f};
    std::atomic<bool> cancel{false}, done{false};
    std::optional<ModelAsset> mesh;  // imported and prepared on the worker
    std::string error;
    ImportDetails details;  // warnings (a texture outside the model's folder, ...) and timings
    double started = 0;
    int start_frame = 0;
    bool startup = false;  // the look's own model (start_look_model), drawn as the sphere meanwhile
    std::jthread worker;  // last: joined before the rest goes
};

// The model's bounding sphere grown by a reach, as seen (Editor::model_outline): its
// centre and radius in window pixels, for the light's handle and the groom's tests.
struct ModelOutline {
    float cx, cy, radius;
};

// The Groom mode: the painted maps beside the look, the surface the brush paints on.
struct GroomSession {
    bool on = false;
    GroomPanelState panel;
    GroomDocument doc;
    std::string model;  // model_key the document and surface are of ("": start over)
    int size = 0;       // the maps' side
    std::shared_ptr<const TexelSurface> surface;
    std::future<std::shared_ptr<const TexelSurface>> surface_job;
    std::string surface_for;  // the model and size the job makes it for
    std::optional<MeshHit> hit;  // under the cursor, in the model's space
    glm::mat4 to_screen{1.0f};   // the model's space to clip space, as `hit` was cast
    glm::vec2 hit_at{0.0f};      // the pointer `hit` was cast from
    bool hit_valid = false;      // `hit` is for to_screen and hit_at (else: cast again)
    std::map<uint64_t, GroomEdit> edits;  // each stroke's texels, by its history serial
    // The file each map was read from, and every (map, file) read or written: a
    // field naming one of those again (an undo) is not read over the strokes.
    std::array<std::array<std::string, 4>, 4> sources;
    std::array<std::array<std::filesystem::file_time_type, 4>, 4> source_times{};
    std::set<std::string> known;
    bool whole_upload = false;  // next frame: every map uploaded whole (a stroke's end)
    double stroke_start = 0;
    bool told_undo_limit = false;
    bool picked = false;
    bool orbiting = false;  // the left button went down off the model: it orbits until it is up  // the left button went down to pick a fill's point: no stroke until it is up
    std::string scratch;
};

}  // namespace furlab::cli
