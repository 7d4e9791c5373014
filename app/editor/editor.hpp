// editor.hpp: `furlab` with no command: the editor window. A GLFW window with the
// live fur preview behind the ImGui panel (parameters, presets, stats), an orbit
// camera, undo and redo, the in-app shader editor with live reload, screenshots.
// The Editor object holds all of a session's state; frame() runs one frame as one
// update per concern, each in its own file: input and orbit (editor_input.cpp),
// preset actions (editor_presets.cpp), the shader session (editor_shaders.cpp), the
// preview and screenshots (editor_preview.cpp). The window's and ImGui's lifetime is
// editor_window.hpp's; the command line is cmd_editor's (editor_command.cpp).
#pragma once

#include "app/cli/cli_args.hpp"
#include "app/cli/frame_export.hpp"
#include "app/editor/editor_window.hpp"
#include "app/editor/editor_state.hpp"
#include "app/editor/input_queue.hpp"
#include "app/editor/map_browser.hpp"
#include "app/editor/preview_scale.hpp"
#include "live/shader_watch.hpp"
#include "presets/preset.hpp"
#include "renderer/gl_handles.hpp"
#include "assets/image_io.hpp"
#include "geometry/mesh_worker.hpp"
#include "renderer/renderer.hpp"
#include "ui/file_browser.hpp"
#include "ui/export_dialog.hpp"
#include "ui/motion_panel.hpp"
#include "ui/timeline.hpp"
#include "ui/coat_tabs.hpp"
#include "ui/preset_panel.hpp"
#include "ui/quit_dialog.hpp"
#include "ui/shader_editor_panel.hpp"
#include "app/editor/session_file.hpp"
#include "app/editor/told_events.hpp"
#include "ui/restore_dialog.hpp"
#include "ui/stats_panel.hpp"
#include "ui/view_area.hpp"
#include "ui/window_keep.hpp"

#include <glm/glm.hpp>

#include <array>
#include <atomic>
#include <set>
#include <chrono>
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

namespace furlab::cli {

int cmd_editor(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

struct EditorOptions {
    Options cli;               // --model, --set, --preset, --shaders, --size, --frames
    std::string screenshot;    // --screenshot FILE: draw cli.frames frames, save, exit
    std::string edit;          // --edit SHADER
    bool test_events = false;  // --test-events: "furlab-event: ..." lines on stderr
};

class Editor {
public:
    // Opens the window and builds the shaders; null with the exit code in `rc` (and
    // the reason on `err`) when there is no window to draw in.
    static std::unique_ptr<Editor> open(EditorOptions options, const std::filesystem::path& shader_dir,
                                        std::ostream& out, std::ostream& err, int& rc);
    // The frame loop, until the window closes; the exit code.
    int run();

private:
    Editor(EditorOptions options, std::filesystem::path shader_dir, std::unique_ptr<EditorWindow> window,
           std::ostream& out, std::ostream& err);
    // One frame; false when the loop ends.
    bool frame();

    // editor_input.cpp: GLFW callbacks (via the window's user pointer), ImGui's queue, shortcuts, orbit.
    static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
    static void on_char(GLFWwindow* w, unsigned int codepoint);
    static void on_drop(GLFWwindow* w, int count, const char** paths);
    void deliver_input();
    void update_input();
    bool hold_close();

    // editor.cpp: the panel and the small windows.
    PresetAction draw_panel();
    void draw_stats(float scale);
    void draw_help();
    void update_quit_dialog();

    // editor_layout.cpp: where windows start (and Reset layout), kept in view, Escape, the status line.
    void place_next_window(const char* name);
    void update_popups();
    void fit_windows();
    void say(const std::string& text, const std::string& detail = {}, double seconds = 4.0);
    // Shown ahead of say()'s next lines until due (a preset's warning outlasts its model's import).
    void say_warning(const std::string& text, double seconds = 15.0);
    void draw_status(double now);
    void tell_layout();
    void tell_widget_positions();  // "widget KEY at X Y" for every field drawn

    // editor_presets.cpp
    void start_presets();
    void update_presets(PresetAction action);
    void take_preset(const PresetLoad& load, const std::string& path, bool user_file);
    bool save_preset_to(const std::string& path, const std::string& name);
    bool save_preset_as(const std::string& name);
    // To its file, or (with none yet) as a new preset called `name`.
    bool save_look(const std::string& name);
    void rename_preset(const std::string& path, const std::string& name);
    void delete_preset(const std::string& path);
    // editor_preset_list.cpp: the listing off the frame loop, the thumbnails.
    void scan_preset_list();
    void poll_preset_list();
    void tell_preset_list();
    bool write_thumbnail(const std::string& preset_path, std::string& error);

    // editor_session.cpp: the last session back at start, the autosave, the offer of
    // an autosaved look after a crash.
    struct SessionFiles {
        std::filesystem::path session, autosave;  // empty: no session kept (no config, --screenshot)
    };
    SessionFiles session_files() const;
    SessionState session_state() const;
    void apply_session(const SessionState& s);
    void start_session();
    void update_session(double now);
    void end_session();
    // What was refused when the session or config files were read: stderr and the status line.
    void tell_file_warnings(const std::vector<std::string>& warnings);

    // editor_shaders.cpp
    void start_shaders();
    void keep_good_copy();
    // The first save on the shipped shaders copies them (live/shader_folders.hpp) and
    // edits the copy; use_shader_dir moves the editor onto another folder.
    bool shaders_editable(std::string& error);
    void use_shader_dir(const std::filesystem::path& dir);
    void update_shaders(double now);
    void reload_shaders();
    void draw_shader_errors();
    void report_reload();

    // editor_preview.cpp
    float update_preview_scale();
    void update_view(double now);
    void update_fur_reach(const FreeSpan& free);
    void draw_preview(double now, float scale);
    bool map_saved(double now);  // a map's file changed (looked at on a timer)
    void take_preview_screenshot(double now);
    void tell_interaction_stats(float frame_ms);
    void take_window_screenshot();
    void tell_screenshot(bool ok, const std::string& what, const std::string& error);

    // editor_light.cpp: Ctrl+drag places the light; its handle drawn while dragging.
    std::optional<ModelOutline> model_outline(float reach) const;  // (editor_state.hpp)
    void place_light(float mouse_x, float mouse_y);
    void finish_light_drag();
    void draw_light_handle();
    // editor_motion.cpp: the turntable, and the fur's lag behind the model's motion;
    // editor_timeline.cpp: the model's clips played, and a look drawn at the clip's time.
    void update_motion(double now);
    void draw_motion();
    Look at_clip_time(Look shown, double clock) const;
    // editor_groom.cpp: the Groom mode: painting on the model, the brush's circle, the
    // painted maps drawn, undone, saved and autosaved.
    void set_groom_mode(bool on);
    void sync_groom();
    void update_groom_hit(float mouse_x, float mouse_y);
    bool groom_mouse(bool over_view);  // true: the left button paints this frame
    void end_groom_stroke();
    void end_groom_fill(const Stroke& fill);
    void keep_groom_edits();  // the strokes' undo texels within their memory bound
    void apply_groom_steps();
    std::vector<int> groom_targets() const;
    void groom_key(int key);
    void draw_groom_section();
    Look groom_look(const Look& look);           // uploads this frame's changes, then painted_look
    Look painted_look(const Look& look) const;  // the painted maps' fields under their cache keys
    void draw_brush_circle();
    bool save_groom_maps(const std::string& preset_path, std::string& error);
    bool autosave_groom_maps(Look& look, const std::filesystem::path& autosave, std::string& error);
    void reload_groom_sources();

    // editor_coats.cpp: the coat tabs and the chosen coat's settings (while searching:
    // every coat's that match, under its name).
    void draw_coat_settings();

    // editor_model.cpp: "Open model..." (the browser), mesh files dropped on the
    // window, the import on a worker thread with its progress bar and Cancel; the GL
    // upload of a finished mesh here, on the main thread.
    void draw_model_controls();
    // The "..." beside a map field: its browser with a preview; the file chosen is
    // set as one edit (then an undo step). And File > Export UV layout.
    void update_map_browser();
    // `startup`: the model the look already names (the command line, a preset, the
    // session, a restored autosave), taken without an edit when it is in.
    void start_model_load(const std::string& path, bool startup = false);
    void start_look_model();
    // The file name of the look's mesh while it imports (the renderer draws the sphere
    // for it meanwhile: no export or thumbnail then), else "".
    std::string look_model_loading() const;
    void update_model_load();
    void cancel_model_loads();
    void report_model_frame();
    // editor_export.cpp: View > Export turntable... (Ctrl+E): the dialog, and the
    // export run a slice of frames per UI frame into its own target.
    void update_export();
    void open_export_dialog();
    void start_export();
    void step_export();
    void end_export(const std::string& why);
    void tell_export();
    void update_export_preview();
    Look export_look() const;
    Camera export_camera() const;
    std::string export_shader_dir() const;

    // --test-events: one "furlab-event: WHAT" line on stderr, for tests to wait on.
    void test_event(const std::string& what);

    EditorOptions opts_;
    std::filesystem::path shader_dir_;  // the folder drawn with and edited (use_shader_dir moves it)
    const std::filesystem::path config_;
    std::ostream& out_;
    std::ostream& err_;
    // First, so that it goes last: everything below may hold GL objects.
    std::unique_ptr<EditorWindow> window_;
    AssetCache assets_;  // the models and maps the looks name; the renderer reads it
    std::unique_ptr<Renderer> renderer_;
    int exit_code_ = kOk;
    std::string gl_renderer_;

    // Input. Key presses of this frame, in order, for the editor's own shortcuts: ImGui
    // 1.86 reads the keyboard as a state per frame, so a tap shorter than a frame
    // (easy at a few fps on a software rasteriser) would be lost if read from ImGui.
    struct KeyPress {
        int key, mods;
    };
    InputQueue input_;  // ImGui's own keys and characters, paced to its frames
    std::vector<KeyPress> key_presses_;
    std::vector<std::string> dropped_;  // files dropped on the window: meshes are the model, others presets
    struct Requests {                   // what this frame's keys asked for
        bool screenshot_preview = false, screenshot_ui = false, save_shortcut = false;
        bool reframe = false, keys = false, escape = false, find = false;  // Escape; Ctrl+F (to the search box)
        bool export_dialog = false, play = false;  // Ctrl+E, View > Export turntable...; Space
    } asked_;

    // The look and its presets.
    Look params_;
    EditHistory history_;
    PanelState panel_;
    CoatTabsState coats_;  // which coat the panel shows, and the view's solo
    PresetPanelState presets_;
    bool presets_shown_ = false;  // this frame (their header is open)
    Look saved_params_;  // what the unsaved marker compares with
    struct PresetList {
        struct Scan {
            std::vector<PresetEntry> entries;
            std::map<std::string, Image> pictures;  // decoded thumbnails, by path
        };
        std::future<Scan> scan;  // in flight; polled each frame
        bool again = false;      // asked for while one was in flight
        bool tell = false;       // --test-events: say the new list once it is drawn
        int arrived = -1;        // the frame it came in (drawn from the next one)
        std::vector<gl::Texture> textures;  // presets_.thumbnails' ids
    } list_;

    // The shader session.
    struct PendingReload {  // a reload not yet on screen (reported after its first frame)
        double event = -1, detected = 0, validate_ms = 0, build_ms = 0;
        bool from_save = false;  // the shader editor's own save, not a file event
    };
    struct Shaders {
        std::filesystem::path snapshot;  // where the last good copy is kept
        bool on_snapshot = false;        // drawing with it
        std::vector<ShaderDiagnostic> start_errors;
        std::unique_ptr<ShaderWatch> watch;
        std::vector<ShaderDiagnostic> errors;  // of the last failed reload, shown until fixed
        ShaderEditorState editor;
        bool show_editor = false;
        PendingReload pending;
        bool reload_now = false;
        std::filesystem::path switch_to;  // View > Use shipped shaders / Use my shaders: next frame
    } shaders_;

    // The view and the preview.
    struct View {
        Camera camera;
        glm::mat4 model{1.0f};
        std::string framed_model;  // model_key of the model framed ("": frame it)
        float framed_length = 0;    // the fur length at the last framing
        bool fur_past_view = false;  // said in the status line (update_fur_reach)
        double shift_time = 0;  // when the shift last moved towards the free span
        std::optional<Camera> pending_camera;  // a restored session's, taken after the first framing
        std::optional<Look> turn_from, environment_from;  // when a Shift+drag (Shift+right: the environment) began
        std::optional<Look> light_from;   // ... and a Ctrl+drag of the light (editor_light.cpp)
        struct {  // the light's drag as drawn: the model's outline (centre, radius) and the cursor
            bool shown = false;
            float cx = 0, cy = 0, radius = 0, mouse_x = 0, mouse_y = 0;
        } light_handle;
    } view_;
    struct Preview {
        RenderTarget target;
        int asked_w = 0, asked_h = 0;  // the size last asked of target.create()
        bool target_ok = false;        // false: that create() failed; nothing is drawn into it
        PreviewScale scale;
        struct {  // what the target holds
            Look params;
            Camera camera;
            glm::mat4 model{1.0f};
            MotionLag lag;
            uint64_t groom = 0;  // the painted maps' revision
            bool valid = false;
        } drawn;
        int draws = 0;
        bool drew_full = false;  // by the last frame, at the window's size
        std::vector<std::string> notes;  // the renderer's, as last said in the status line
        bool told_scale = false;  // the note on the softer preview, said once a session
        double next_map_poll = 0;  // when map_saved next looks at the maps' files
        bool interacting = false;  // this frame (update_preview_scale)
        float scale_now = 1.0f;
    } preview_;

    // The turntable, the inertia simulation following the model (with its cost), the clips' timeline.
    struct Motion {
        MotionPanelState panel;
        TimelineState timeline;
        FurDynamics dynamics;
        MotionCost cost;
        double last_time = -1;  // of the previous update_motion
        std::string model;      // model_key the simulation follows; another model starts at rest
    } motion_;

    struct Models {
        FileBrowserState browser;
        std::unique_ptr<ModelLoad> loading;            // the one in progress, drawn as a bar
        std::vector<std::unique_ptr<ModelLoad>> cancelled;  // let go, their workers finishing
        WidgetRect open_button{}, cancel_button{};     // for tests
    } models_;
    MapBrowser map_browser_;
    GroomSession groom_;  // the Groom mode (editor_groom.cpp)
    // The turntable export: the dialog, and the export under way (its own target, at
    // the clip's size; never the preview's).
    struct Export {
        ExportDialogState dialog;
        bool opened_once = false;  // the fields keep the artist's values after the first
        std::string folder;        // where the last export went (kept in the session)
        std::unique_ptr<FrameExporter> job;
        RenderTarget target;
        Camera camera;
        std::chrono::steady_clock::time_point start;
        std::string command;  // the running export's `furlab render` line
        struct {  // the dialog's first frame, and what it was drawn of
            RenderTarget target;
            Look look;
            Camera camera;
            int width = 0, height = 0;
            uint64_t groom = 0;  // the painted maps' revision
            bool valid = false;
        } first;
    } export_;

    // The frame.
    int fb_w_ = 0, fb_h_ = 0;
    WidgetRect panel_rect_{};
    FrameStats stats_;
    // Closed at start: at 1280x800 and below no corner of the window is free of the
    // framed model for it; F2 (or View > Stats) opens it in the bottom left corner.
    bool show_stats_ = false;
    WidgetRect stats_rect_{};
    bool show_help_ = false;  // F1, the panel's "?" (ui/help_overlay.hpp)
    WidgetRect help_button_{};  // the panel's "?", for tests
    struct Status {             // the status line at the bottom of the window
        std::string text, detail;  // detail (a full path): its tooltip
        double until = 0;
        std::string warning;  // say_warning's, drawn first
        double warning_until = 0;
    } status_;
    bool reset_layout_ = false;  // View > Reset layout: every window to its first place, this frame
    bool reset_layout_next_ = false;  // asked by the menu, for the next frame
    int frame_ = 0;
    std::chrono::steady_clock::time_point t_prev_;
    double t_start_ = 0;
    QuitDialogState quit_;
    Autosaver autosave_{3.0};  // seconds between autosaves of a changing look
    std::optional<SessionState> restorable_;  // the autosave offered at start
    RestoreDialogState restore_;
    bool quit_confirmed_ = false;

    // --test-events: what was last said (app/editor/told_events.hpp), apart from the
    // product's state above.
    ToldEvents told_;
};

}  // namespace furlab::cli
