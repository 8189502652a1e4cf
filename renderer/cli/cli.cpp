#include "cli/cli.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "base/error.hpp"
#include "base/number_text.hpp"
#include "cli/align_command.hpp"
#include "cli/devices_command.hpp"
#include "cli/json_output.hpp"
#include "cli/render_command.hpp"
#include "cli/rotate_benchmark.hpp"
#include "cli/rotation_commands.hpp"
#include "cli/sequence_command.hpp"
#include "cli/view_command.hpp"
#include "gpu/context.hpp"

namespace orbit::cli {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitRuntime = 1;
constexpr int kExitBadInput = 2;

const char* const kSpecHelp =
    "quat:w,x,y,z | matrix:r00,r01,r02,r10,r11,r12,r20,r21,r22 (row by row) | "
    "axis-angle:x,y,z,DEG | rotvec:x,y,z (radians) | euler:SEQ:A,B,C (degrees; SEQ as in "
    "scipy: xyz..zyz extrinsic, XYZ..ZYZ intrinsic)";

/// One readable line, whatever the message holds: a newline in user input must not split the
/// error, other control bytes (quoted from a binary file) must not reach a terminal, and a
/// message that quotes a huge input (a 10 MB line) is cut in the middle.
std::string oneLine(std::string s) {
  for (char& c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n' || c == '\r' || c == '\t') {
      c = ' ';
    } else if (u < 0x20 || u == 0x7f) {
      c = '?';
    }
  }
  constexpr std::size_t kHead = 600, kTail = 300;
  if (s.size() > kHead + kTail + 100)
    s = s.substr(0, kHead) + " [... " + std::to_string(s.size() - kHead - kTail) + " characters ...] " +
        s.substr(s.size() - kTail);
  return s;
}

void fail(const std::string& message) { std::fprintf(stderr, "orbit: %s\n", oneLine(message).c_str()); }

struct BenchRotateArgs {
  std::string vertices = "4000000";
  std::string repeat = "10";
  std::string device;
  bool json = false;
};

void runBenchRotate(const BenchRotateArgs& args) {
  RotateBenchmarkOptions options;
  options.vertices = base::parseWholeNumber(args.vertices, "--vertices", 1, 4'000'000'000ull);
  options.repeat = static_cast<unsigned>(base::parseWholeNumber(args.repeat, "--repeat", 1, 10'000));
  const gpu::Context context(gpu::contextOptionsFromEnvironment(args.device));
  const RotateBenchmarkResult result = runRotateBenchmark(context, options);
  emit(args.json ? formatJson(result) : formatTable(result));
}

/// The render and camera options every rendering command shares (docs/design.md).
/// With `camera` false (orbit views, which places its own cameras), the picture's options only.
void addRenderOptions(CLI::App& cmd, RenderOverrides& o, bool camera = true) {
  cmd.add_option("--size", o.size, "Image size WxH, e.g. 1024x768");
  cmd.add_option("--samples", o.samples, "Samples per pixel: 1 or 4 (MSAA)");
  cmd.add_option("--aa", o.aa, "Antialiasing: none, msaa4 (the default) or edge (one sample and an edge filter)");
  cmd.add_option("--background", o.background, "#rrggbb (sRGB) or transparent (writes RGBA)");
  cmd.add_option("--gltf-scene", o.gltfScene, "Which scene of a glTF file to show (default: the file's default scene)");
  cmd.add_option("--animation", o.animation,
                 "Which animation of a glTF file plays: NAME, INDEX or none (default: its first)");
  if (!camera) return;
  cmd.add_option("--azimuth", o.azimuth, "Camera azimuth in degrees (0: on +Z; positive toward +X)");
  cmd.add_option("--elevation", o.elevation, "Camera elevation in degrees, -90 to 90");
  cmd.add_option("--distance", o.distance, "Camera distance from the target (default: fit the scene)");
  cmd.add_option("--orientation", o.orientation, "Camera-to-world rotation w,x,y,z (replaces azimuth/elevation)");
}

/// The outputs beside the colour picture (render/surface_outputs.hpp).
void addSurfaceOptions(CLI::App& cmd, SurfaceArgs& s) {
  cmd.add_option("--outputs", s.outputs,
                 "What to write beside the colour PNG: color,depth,normal,mask (any of them; colour is always "
                 "written)");
  cmd.add_option("--depth", s.depth, "Depth maps hold the distance along the optical axis (axis, default) or the ray");
  cmd.add_option("--normals", s.normals, "Normal maps in world space (world, default) or the camera's axes (camera)");
  cmd.add_option("--depth-png-scale", s.depthPngScale,
                 "Also a 16-bit depth PNG holding round(depth*S), 0 where nothing is seen (1000: millimetres)");
  cmd.add_option("--exr-compression", s.exrCompression,
                 "Lossless compression of the EXR maps: rle (default), zip (smaller, slower) or none");
}

/// What the sequence commands (turntable, flythrough, views) share: SCENE, -o DIR, the render options
/// and the sequence ones; views places its own cameras, so `cameraOptions` false leaves theirs out.
void addSequenceOptions(CLI::App& cmd, SequenceArgs& a, bool cameraOptions = true) {
  cmd.add_option("SCENE", a.scene, "A scene file (.json), an OBJ file, or nothing for the built-in default scene");
  cmd.add_option("-o,--output", a.output, "Directory for frame_0000.png onward and the poses (created when missing)")
      ->required();
  addRenderOptions(cmd, a.overrides, cameraOptions);
  addSurfaceOptions(cmd, a.surface);
  cmd.add_option("--device", a.device, "Vulkan device: index or part of its name (orbit devices)");
  cmd.add_option("--poses", a.poses,
                 "Camera poses to write: colmap (DIR/colmap/*.txt), nerf (DIR/transforms.json), colmap,nerf "
                 "(default) or none");
  cmd.add_option("--frames-range", a.framesRange,
                 "Render frames A to B-1 only (A:B, A: or :B), named and posed as in the whole run");
  cmd.add_flag("--resume", a.resume, "Skip frames already written whole");
  cmd.add_flag("-q,--quiet", a.quiet, "No progress bar and no summary line");
  cmd.add_flag("--timings", a.timings, "Print where the time went, with per-frame medians, on stderr");
}

/// Each subcommand registers itself: its options, bound to arguments it owns, and what runs
/// once the command line has been parsed (CLI11 calls the callback of the subcommand given).
template <typename Args>
std::shared_ptr<Args> withCallback(CLI::App* cmd, void (*run)(const Args&)) {
  auto args = std::make_shared<Args>();
  cmd->callback([args, run] { run(*args); });
  return args;
}

void addRenderCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a scene (JSON), an OBJ mesh or the built-in default scene offscreen to a PNG");
  auto a = withCallback<RenderArgs>(cmd, runRender);
  cmd->add_option("SCENE", a->scene, "A scene file (.json), an OBJ file, or nothing for the built-in default scene");
  cmd->add_option("-o,--output", a->output,
                  "PNG to write (default: SCENE's name with .png, in the working directory; - for stdout)");
  addRenderOptions(*cmd, a->overrides);
  addSurfaceOptions(*cmd, a->surface);
  cmd->add_option("--device", a->device, "Vulkan device: index or part of its name (orbit devices)");
  cmd->add_option("--camera", a->camera, "A camera of the scene's glTF file, by name or index: the picture from it");
  cmd->add_option("--time", a->time, "Scene time in seconds: where glTF animations and spins are (default 0)");
  cmd->add_option("--posing", a->posing,
                  "Who poses the vertices: gpu (the compute shader, default) or cpu (the reference)");
  cmd->add_flag("--timings", a->timings, "Print where the time went, on stderr");
  cmd->footer(
      "Examples:\n"
      "  orbit render -o default.png\n"
      "  orbit render scenes/primitives.json --size 512x512 --samples 4 -o primitives.png\n"
      "  orbit render bunny.obj --azimuth 90 --elevation 30 --background transparent -o - > bunny.png\n"
      "Options on the command line override the scene.");
}

void addTurntableCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "turntable", "Render frames around the scene's up axis, with their camera poses (COLMAP, NeRF)");
  auto a = withCallback<SequenceArgs>(cmd, runTurntable);
  addSequenceOptions(*cmd, *a);
  cmd->add_option("--frames", a->frames,
                  "Number of frames in the full turn (default 36, or as many as a glTF animation's clock gives)");
  cmd->add_option("--fps", a->fps, "Frames per second of a glTF animation's clock (default 30)");
  cmd->footer(
      "Examples:\n"
      "  orbit turntable bunny.obj -o bunny-turn --frames 36 --elevation 20 --size 512x512\n"
      "  orbit turntable scene.json -o turn --frames 360 --frames-range 0:90   # one of four slices\n"
      "The camera starts where the scene puts it and turns 360/N degrees per frame about the\n"
      "world up axis through its target; the scene stays at time 0, or plays its glTF animation\n"
      "at --fps (frame k at the animation's start + k/fps).");
}

void addFlythroughCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("flythrough",
                                     "Render the scene's keyframed camera path, with the camera poses (COLMAP, NeRF)");
  auto a = withCallback<SequenceArgs>(cmd, runFlythrough);
  addSequenceOptions(*cmd, *a);
  cmd->add_option("--fps", a->fps, "Frames per second of scene time (default 30)");
  cmd->add_option("--interp", a->interp, "Orientation interpolation: slerp, squad or euler:SEQ (default: the scene's)");
  cmd->add_option("--camera", a->camera,
                  "Follow a camera of the scene's glTF file (name or index) over its animation instead");
  cmd->footer(
      "Examples:\n"
      "  orbit flythrough -o fly                      # the default scene's path\n"
      "  orbit flythrough scenes/flythrough.json -o fly --fps 24 --interp squad\n"
      "Frames are sampled at t = t0 + k/fps from the first key to the last. A scene with no\n"
      "fly-through that plays a glTF animation is rendered from its camera over the animation.");
}

void addViewsCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "views", "Render views from cameras sampled on a sphere around the target, with their poses (COLMAP, NeRF)");
  auto a = withCallback<SequenceArgs>(cmd, runViews);
  addSequenceOptions(*cmd, *a, /*cameraOptions=*/false);
  ViewsArgs& v = a->views;
  cmd->add_option("--count", v.count, "Number of views")->required();
  cmd->add_option("--sampling", v.sampling, "fibonacci (default: an even lattice), uniform (random) or grid");
  cmd->add_option("--elevation", v.elevation, "Elevations MIN:MAX in degrees (default -90:90; 0:90 a hemisphere)");
  cmd->add_option("--distance", v.distance, "D or MIN:MAX from the target (default: the scene camera's)");
  cmd->add_option("--roll-jitter", v.rollJitter, "Roll each view by up to this many degrees about its axis");
  cmd->add_option("--target-jitter", v.targetJitter, "Move each view's target by up to this distance");
  cmd->add_option("--seed", v.seed, "Seed of the random choices (default 0): the same seed, the same views");
  cmd->footer(
      "Examples:\n"
      "  orbit views bunny.obj -o bunny-views --count 100 --elevation 0:90\n"
      "  orbit views scene.json -o pose-data --count 1000 --sampling uniform --seed 7 --distance 2:4 \\\n"
      "      --roll-jitter 15 --target-jitter 0.05\n"
      "Every view looks at its target with the scene's up axis (the orbit camera's convention).");
}

void addViewCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("view", "Open the orbit-camera viewer: a window on Vulkan with arcball input");
  auto a = withCallback<ViewArgs>(cmd, runView);
  cmd->add_option("SCENE", a->scene, "A scene file (.json), an OBJ file, or nothing for the built-in default scene");
  addRenderOptions(*cmd, a->overrides);
  cmd->add_option("--device", a->device, "Vulkan device: index or part of its name (orbit devices)");
  cmd->add_option("--script", a->script,
                  "Replay input from FILE: drag X0 Y0 X1 Y1 [left|right|middle] [steps N] [shift], "
                  "scroll DY, key NAME, wait FRAMES, screenshot PATH, quit");
  cmd->add_flag("--timings", a->timings, "Print the frames drawn and frames/s at the end, on stderr");
  cmd->add_option("--align", a->align,
                  "Show SOURCE and TARGET (OBJ files) and register one onto the other: N steps ICP")
      ->expected(2);
  cmd->add_option("--align-method", a->alignMethod, "With --align: icp (point-to-point, default) or icp-plane");
  cmd->footer(
      "Keys and mouse:\n"
      "  left drag  arcball (Shift: about the nearest camera axis)   right/middle drag  pan\n"
      "  scroll     zoom        T  turntable/arcball    F  frame all      R  reset\n"
      "  Space      play/pause the fly-through (or the glTF animation)   1-9  fly to a bookmark, Ctrl+1-9  save one\n"
      "  E          next Euler sequence in the readout  H  readout on/off  P  screenshot\n"
      "  N          one more ICP iteration (--align)    V  lit, depth, normals, ids\n"
      "  Esc, Q     quit\n"
      "Example:\n"
      "  orbit view ../shared/models/stanford-bunny.obj --size 1280x720");
}

void addRotationCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("rotation",
                                     "Convert a rotation into every form: quaternion, matrix, axis/angle, rotation "
                                     "vector and (with --to) Euler angles; prints JSON");
  auto a = withCallback<RotationArgs>(cmd, runRotation);
  cmd->add_option("SPEC", a->spec, kSpecHelp)->required();
  cmd->add_option("--to", a->to, "Also print Euler angles: euler:SEQ (all 24 sequences)");
  cmd->footer(
      "Example:\n"
      "  orbit rotation euler:XYZ:0,30,0 --to euler:zyx\n"
      "prints quat_wxyz (w >= 0), matrix (row by row), axis_angle (degrees), rotvec (radians)\n"
      "and euler (degrees, with gimbal_lock) as one JSON object.");
}

void addSlerpCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "slerp", "Spherical linear interpolation between two rotations; prints {\"quat_wxyz\": [...]}");
  auto a = withCallback<SlerpArgs>(cmd, runSlerp);
  cmd->add_option("SPEC", a->specs, std::string("Two rotations, each ") + kSpecHelp)->expected(2)->required();
  cmd->add_option("--t", a->t, "Interpolation parameter: 0 gives the first, 1 the second")->required();
  cmd->add_flag("--long", a->longWay, "Take the long way round instead of the short way");
  cmd->footer(
      "Example:\n"
      "  orbit slerp quat:1,0,0,0 axis-angle:0,1,0,90 --t 0.25\n"
      "prints the rotation a quarter of the way: 22.5 degrees about +Y.");
}

void addDevicesCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("devices", "List the Vulkan devices with type, driver and API version");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print JSON: each device's index, name, type, Vulkan version, driver, default");
  cmd->footer("Example:\n  orbit devices\nThe default device is marked; choose another with --device or ORBIT_DEVICE.")
      ->callback([json] { emit(devicesReport(*json)); });
}

void addAlignCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "align", "Register SOURCE onto TARGET (OBJ or x y z [nx ny nz] point files): Horn's method or ICP");
  auto a = withCallback<AlignArgs>(cmd, [](const AlignArgs& args) { emit(runAlign(args)); });
  cmd->add_option("SOURCE", a->source, "The points to move: an OBJ file or a text point file")->required();
  cmd->add_option("TARGET", a->target, "The points to move them onto")->required();
  cmd->add_option("--method", a->method,
                  "horn (pairs by index, closed form), icp (point-to-point, default) or icp-plane (the target's "
                  "normals)");
  cmd->add_option("--init", a->init, "ICP's first rotation guess, in any form orbit rotation takes (default: none)");
  cmd->add_option("--init-translation", a->initTranslation, "ICP's first translation guess x,y,z (default 0,0,0)");
  cmd->add_option("--max-distance", a->maxDistance, "Pairs farther apart are dropped (default: none are)");
  cmd->add_option("--max-iterations", a->maxIterations, "At most this many ICP steps (default 30)");
  cmd->add_option("--trim", a->trim, "Drop this fraction of the worst pairs each step, 0 to 1 (default 0)");
  cmd->add_option("--relative-rmse", a->relativeRmse,
                  "Converged when the RMSE changes by less than this fraction (default 1e-6)");
  cmd->add_option("--estimate-normals", a->estimateNormals,
                  "icp-plane: the target's normals fitted to its K nearest points (3 to 100), not read");
  cmd->add_flag("--scale", a->scale, "Solve for a uniform scale too (horn and icp)");
  cmd->add_option("-o,--output", a->output, "Write the source, transformed, as an OBJ file");
  cmd->add_flag("--json", a->json, "Print JSON (the rotation in every form orbit rotation prints)");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress line");
  cmd->add_flag("--timings", a->timings,
                "Where the time went, and per-iteration medians (posing, k-d tree queries, solve), on stderr");
  cmd->add_option("--posing", a->posing, "Who poses the source each iteration: gpu (default) or cpu (the reference)");
  cmd->add_option("--device", a->device, "Vulkan device: index or part of its name (orbit devices)");
  cmd->footer(
      "Examples:\n"
      "  orbit align scan.obj model.obj --method icp-plane --max-distance 0.05 -o aligned.obj\n"
      "  orbit align a.xyz b.xyz --method horn --scale --json\n"
      "The result maps SOURCE onto TARGET: target = s R source + t.");
}

void addBenchCommand(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks");
  bench->require_subcommand(1);
  bench->footer("Example:\n  orbit bench rotate --vertices 16000000 --repeat 10 --json");
  CLI::App* cmd = bench->add_subcommand(
      "rotate", "Pose vertices on the GPU (fast and baseline shaders) and the CPU (1 and all threads)");
  auto a = withCallback<BenchRotateArgs>(cmd, runBenchRotate);
  cmd->add_option("--vertices", a->vertices, "Vertex count (default 4000000)");
  cmd->add_option("--repeat", a->repeat, "Runs per path; medians are reported (default 10)");
  cmd->add_option("--device", a->device, "Vulkan device: index or part of its name (orbit devices)");
  cmd->add_flag("--json", a->json, "Print JSON instead of a table");
  cmd->footer("Example:\n  orbit bench rotate --vertices 16000000 --repeat 10");
}

/// CLI11 would call an unknown first word a missing subcommand; name it instead.
void refuseUnknownSubcommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return;
  std::string known;
  bool found = false;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    found = found || sub->get_name() == argv[1];
    known += (known.empty() ? "" : ", ") + sub->get_name();
  }
  if (!found) throw InputError(std::string("unknown subcommand '") + argv[1] + "' (expected one of " + known + ")");
}

}  // namespace

int runCli(int argc, char** argv) {
  CLI::App app{"Orbit: a Vulkan renderer built around rotations done right.", "orbit"};
  app.require_subcommand(1);
  app.footer(
      "Examples:\n"
      "  orbit render -o default.png\n"
      "  orbit render model.obj --size 1024x1024 --azimuth 45 --elevation 30 -o model.png\n"
      "  orbit turntable model.obj -o turn --frames 36\n"
      "  orbit flythrough -o fly --interp squad\n"
      "  orbit rotation axis-angle:0,0,1,90 --to euler:xyz\n"
      "  orbit slerp quat:1,0,0,0 euler:ZYX:90,0,0 --t 0.5\n"
      "  orbit devices\n"
      "  orbit bench rotate --vertices 16000000\n"
      "Run 'orbit SUBCOMMAND --help' for the options of one subcommand.");
  for (auto add : {addRenderCommand, addTurntableCommand, addFlythroughCommand, addViewsCommand, addViewCommand,
                   addAlignCommand, addRotationCommand, addSlerpCommand, addDevicesCommand, addBenchCommand})
    add(app);

  try {
    refuseUnknownSubcommand(app, argc, argv);
    app.parse(argc, argv);  // runs the given subcommand's callback
    return kExitOk;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    fail(std::string(e.what()) + " (see orbit --help)");
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    fail("out of memory");
    return kExitRuntime;
  } catch (const std::exception& e) {
    fail(e.what());
    return exitStatusFor(e);
  }
}

}  // namespace orbit::cli
