// cmd_render.cpp: `furlab render`: one frame, headless, to a PNG file; with --frames,
// a turntable or a clip (app/cli/frame_export.hpp).
#include "app/cli/commands.hpp"
#include "app/cli/frame_export.hpp"
#include "app/cli/headless.hpp"
#include "io/atomic_file.hpp"
#include "assets/image_io.hpp"

#include <epoxy/gl.h>
#include <glm/trigonometric.hpp>

#include <unistd.h>

namespace furlab::cli {

namespace {
const char* kHelp =
    "usage: furlab render [--model sphere|teapot|FILE] [--size WxH] [--time SECONDS]\n"
    "                     [--preset FILE] [--animation NAME|INDEX] [--coats N] [--set key=value ...]\n"
    "                     [--shaders DIR] [--view YAW,PITCH[,DISTANCE]] [--target X,Y,Z] --out FILE.png\n"
    "       furlab render --frames N [--fps F] [--turntable DEGREES] --out PATTERN [options above]\n"
    "Renders one frame of fur headless (EGL, no window) and writes it as PNG; with\n"
    "--frames, N frames: a turntable or a clip.\n"
    "  --model M        sphere (default), teapot or a mesh file (OBJ, glTF, FBX, PLY, STL,\n"
    "                   Collada); same as --set model=M\n"
    "  --size WxH       image size in pixels (default 640x480)\n"
    "  --time SECONDS   the moment of the animation to render (default 0)\n"
    "  --animation NAME|INDEX\n"
    "                   play the model's clip (furlab model FILE lists them), from\n"
    "                   --time, or over --frames at --fps; same as --set animation=N\n"
    "  --preset FILE    start from a preset (presets/library/*.json)\n"
    "  --set key=value  set a parameter, on top of the preset; 'furlab params' lists them;\n"
    "                   a coat's setting sets every coat's, coats.N.key only coat N's\n"
    "  --coats N        make the look N coats (1..4): the coats it lacks are added at\n"
    "                   their defaults, for --set coats.N.key=value to tune\n"
    "  --shaders DIR    read shell.vert/shell.frag from DIR instead of the built-in folder\n"
    "  --view YAW,PITCH[,DISTANCE]\n"
    "                   camera direction in degrees (default 20,14; pitch 89 looks down)\n"
    "                   and distance from the target (default: the model framed)\n"
    "  --target X,Y,Z   the point the camera looks at (default: the model's middle);\n"
    "                   the editor's export says the --view and --target of its view\n"
    "  --out FILE.png   where to write the image (required)\n"
    "  --frames N       render N frames, following time at --fps (wind, animation)\n"
    "  --fps F          frames per second of the clip (default 24)\n"
    "  --turntable D    turn the model by D degrees over the N frames (360: a loop)\n"
    "  --out PATTERN    with --frames: out/frame-%03d.png (one PNG a frame) or\n"
    "                   turn.webp (one animated WebP, looping); Ctrl+C leaves only\n"
    "                   complete files\n";
}

int cmd_render(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    Options opts;
    int rc = parse_options(args, {"--model", "--size", "--time", "--set", "--coats", "--preset", "--shaders", "--view", "--target", "--out",
                                  "--frames", "--fps", "--turntable", "--animation"}, "render", opts, err);
    if (rc != kOk) return rc;
    if (opts.help) {
        out << kHelp;
        return kOk;
    }
    if (opts.out.empty()) {
        err << "furlab render: --out FILE.png is required; see 'furlab render --help'\n";
        return kUsage;
    }
    if (!opts.has_frames && (opts.turntable || opts.has_fps)) {
        err << "furlab render: --turntable and --fps need --frames N; see 'furlab render --help'\n";
        return kUsage;
    }
    ExportSettings clip{opts.frames, opts.fps, opts.turntable, opts.turntable_deg, opts.out};
    std::string error;
    if (opts.has_frames && !check_export(clip, error)) {  // said before the shaders build
        err << "furlab render: " << error << "\n";
        return kBadInput;
    }
    if (!opts.has_frames && !check_write_target(opts.out, error)) {  // and before the frame is drawn
        err << "furlab render: " << error << "\n";
        return kBadInput;
    }
    Headless h;
    if ((rc = open_headless(opts, "render", h, err)) != kOk) return rc;
    const float aspect = static_cast<float>(opts.width) / static_cast<float>(opts.height);
    Camera camera = h.renderer->default_camera(opts.params, aspect);
    if (opts.has_view) {
        camera.yaw = glm::radians(opts.view_yaw_deg);
        camera.pitch = glm::radians(opts.view_pitch_deg);
        if (opts.view_distance > 0) camera.distance = opts.view_distance;
    }
    if (opts.has_target) camera.target = opts.view_target;
    if (opts.has_frames) return export_frames(h, opts, clip, camera, out, err, ::isatty(STDERR_FILENO) != 0);
    h.renderer->draw(opts.params, camera, opts.time, h.target);
    for (const std::string& note : h.renderer->notes()) err << "furlab render: warning: " << note << "\n";
    Image img = h.target.read_pixels();
    if (!write_png(opts.out, img, error)) {
        err << "furlab render: " << error << "\n";
        return kBadInput;
    }
    out << "wrote " << opts.out << " (" << opts.width << "x" << opts.height << ", "
        << format_value(*find_field("model"), opts.params) << ", " << opts.params.view.shells << " shells, "
        << reinterpret_cast<const char*>(glGetString(GL_RENDERER)) << ")\n";
    return kOk;
}

}  // namespace furlab::cli
