// The bad-input table (issue 7): every command fed every kind of input it must refuse — files
// missing, empty, a directory, unreadable, binary, UTF-16, truncated, with huge or non-finite
// numbers, bad face indices, a 10 MB line; scene keys of the wrong type; option values out of
// range; outputs that cannot be written. One checking function judges every row: the documented
// exit status (2 bad input, 1 runtime failure), no signal, nothing on stdout, exactly one line on
// stderr that starts "orbit: " and names the problem, and the row's folder exactly as it was
// (names, sizes and contents): no output, no temporary file, no input changed.
//
// Unreadable inputs and unwritable folders mean nothing to root, who runs these tests in CI:
// then those rows run orbit as nobody (setpriv), on a folder made traversable for it.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "orbit_process.hpp"
#include "temp_dir.hpp"

namespace bad_input_test {

namespace fs = std::filesystem;
using nlohmann::json;
using orbit::testing::ProcessResult;
using orbit::testing::TempDir;

constexpr int kBadInput = 2;
constexpr int kRuntime = 1;

const char* const kSetpriv = "/usr/bin/setpriv";
const char* const kPrlimit = "/usr/bin/prlimit";
// Below the size of any 64x64 PNG of the default scene (about 1.5 kB), so that the write of the
// picture fails with EFBIG.
constexpr int kFileSizeLimit = 512;
// How the refusal of GPU memory under the file size limit reads (gpu/memory_file.hpp).
const char* const kMemoryInAFile = "this driver keeps GPU memory in one file";
const std::vector<std::string> kMemoryFileMentions = {"under the file size limit (ulimit -f) of " +
                                                      std::to_string(kFileSizeLimit) + " bytes"};
// Longer than any message a person should have to read; a message that echoes a 10 MB input
// whole would be far longer.
constexpr std::size_t kLongestLine = 1024;

/// How the orbit process is started.
enum class Runner {
  Plain,
  FullStdout,     ///< stdout opened on /dev/full
  FileSizeLimit,  ///< under prlimit --fsize=kFileSizeLimit
};

using Prepare = std::function<void(const TempDir&)>;

/// One row. In `args` and `mentions`, an "@" at the start stands for the row's folder.
struct Row {
  std::string name;  ///< the test's name: letters, digits and underscores
  std::vector<std::string> args;
  int status = kBadInput;
  std::vector<std::string> mentions;  ///< the one line must contain each
  Prepare prepare = {};
  Runner runner = Runner::Plain;
  std::vector<std::string> unreadable = {};  ///< files made mode 000 (read as nobody when root)
  std::vector<std::string> unwritable = {};  ///< folders made mode 0555 (written as nobody when root)
  bool needsRoot = false;                    ///< makes device nodes: skipped, with a message, for other users
};

void PrintTo(const Row& row, std::ostream* os) {
  *os << row.name << ": orbit";
  for (const std::string& a : row.args) *os << " " << a;
}

// ---- Files the rows write into their folder ----

Prepare file(std::string name, std::string bytes) {
  return [name = std::move(name), bytes = std::move(bytes)](const TempDir& t) { t.write(name, bytes); };
}

/// A file whose (large) content is made only when the row runs.
Prepare generated(std::string name, std::function<std::string()> make) {
  return [name = std::move(name), make = std::move(make)](const TempDir& t) { t.write(name, make()); };
}

Prepare folder(std::string name) {
  return [name = std::move(name)](const TempDir& t) { fs::create_directories(t.path() / name); };
}

/// A symbolic link `name` whose target is `target` (relative to the link's folder).
Prepare symlink(std::string name, std::string target) {
  return [name = std::move(name), target = std::move(target)](const TempDir& t) {
    fs::create_symlink(target, t.path() / name);
  };
}

/// A device node made in the row's own folder (never the machine's /dev entry), with the numbers
/// of /dev/full (character 1, 7) or of a loop disk (block 7, 0). Rows that use one need root.
Prepare node(std::string name, mode_t type, unsigned major, unsigned minor) {
  return [name = std::move(name), type, major, minor](const TempDir& t) {
    const fs::path p = t.path() / name;
    if (::mknod(p.c_str(), type | 0666, makedev(major, minor)) != 0)
      throw std::runtime_error("mknod " + p.string() + ": " + std::strerror(errno));
  };
}

/// A scene whose one mesh's position is an array nested `depth` levels deep.
std::string nestedScene(std::size_t depth) {
  return R"({"meshes": [{"mesh": "builtin:cube", "position": )" + std::string(depth, '[') + std::string(depth, ']') +
         "}]}";
}

Prepare all(std::vector<Prepare> steps) {
  return [steps = std::move(steps)](const TempDir& t) {
    for (const Prepare& step : steps) step(t);
  };
}

constexpr std::size_t kTenMegabytes = 10u << 20;

/// Deterministic pseudo-random bytes, NUL, newlines and other control bytes among them.
std::string garbage(std::size_t n) {
  std::string bytes(n, '\0');
  std::uint32_t state = 12345;
  for (char& c : bytes) {
    state = state * 1664525u + 1013904223u;
    c = static_cast<char>(state >> 24);
  }
  return bytes;
}

/// `text` (ASCII) as UTF-16LE with a byte order mark, as Windows tools write "Unicode" text.
std::string utf16(const std::string& text) {
  std::string out = "\xFF\xFE";
  for (char c : text) {
    out += c;
    out += '\0';
  }
  return out;
}

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
const std::string kCubeScene = R"({"meshes": [{"mesh": "builtin:cube"}]})";
const std::string kIdentity = "quat:1,0,0,0";
// A file that a row's failed command must leave exactly as it was.
const std::string kPreviousPng = std::string("\x89PNG\r\n\x1a\n", 8) + "the previous render, which must survive";

/// A scene of one cube whose "color" is the string `text`.
std::string sceneWithColor(const std::string& text) {
  return R"({"meshes": [{"mesh": "builtin:cube", "color": ")" + text + "\"}]}";
}

/// A scene of one mesh, `name`.
std::string sceneWithMesh(const std::string& name) { return R"({"meshes": [{"mesh": ")" + name + "\"}]}"; }

/// `render SCENE -o @/out.png`, small and single-sampled for the rows that reach the device.
std::vector<std::string> render(const std::string& scene) {
  return {"render", scene, "-o", "@/out.png", "--size", "64x64", "--samples", "1"};
}

/// `render -o OUTPUT` of the default scene, small and single-sampled: it reaches the write.
std::vector<std::string> renderTo(const std::string& output, const std::string& scene = "") {
  std::vector<std::string> args{"render", "-o", output, "--size", "64x64", "--samples", "1"};
  if (!scene.empty()) args.insert(args.begin() + 1, scene);
  return args;
}

/// `render -o @/out.png OPTION VALUE` (the default scene).
std::vector<std::string> renderWith(const std::string& option, const std::string& value) {
  return {"render", "-o", "@/out.png", option, value};
}

// ---- The scene keys of the wrong type ----

// Every key of docs/design.md's scene example (scene_json.hpp lists them all), each with a valid
// value. camera.orientation is left out: it may not be combined with azimuth_deg and elevation_deg.
const char* const kFullScene = R"({
  "meshes": [{"mesh": "builtin:cube", "position": [0, 0, 0],
              "orientation": {"euler": {"seq": "XYZ", "angles_deg": [0, 30, 0]}},
              "scale": 1.0, "color": [0.8, 0.7, 0.6], "spin": {"axis": [0, 1, 0], "deg_per_s": 45}}],
  "camera": {"target": [0, 0, 0], "distance": 5, "azimuth_deg": 30, "elevation_deg": 20,
             "fov_deg": 45, "up": [0, 1, 0]},
  "lights": [{"direction": [-1, -1, -1], "color": [1, 1, 1], "intensity": 1.0}],
  "background": [0.1, 0.1, 0.12, 1.0],
  "render": {"width": 64, "height": 64, "samples": 1},
  "flythrough": {"interp": "slerp", "position_interp": "catmull-rom",
    "keys": [{"t": 0, "position": [0, 0, 5], "orientation": {"look_at": [0, 0, 0]}},
             {"t": 2, "position": [5, 1, 0], "orientation": {"quat_wxyz": [0.7071, 0, 0.7071, 0]},
              "long_way": false}]}
})";

// The keys, as JSON pointers into kFullScene. One that kFullScene lacks is an object there.
const char* const kSceneKeys[] = {
    "/meshes",
    "/meshes/0",
    "/meshes/0/mesh",
    "/meshes/0/position",
    "/meshes/0/orientation",
    "/meshes/0/orientation/euler",
    "/meshes/0/orientation/euler/seq",
    "/meshes/0/orientation/euler/angles_deg",
    "/meshes/0/scale",
    "/meshes/0/color",
    "/meshes/0/spin",
    "/meshes/0/spin/axis",
    "/meshes/0/spin/deg_per_s",
    "/camera",
    "/camera/target",
    "/camera/distance",
    "/camera/azimuth_deg",
    "/camera/elevation_deg",
    "/camera/fov_deg",
    "/camera/up",
    "/camera/orientation",
    "/lights",
    "/lights/0",
    "/lights/0/direction",
    "/lights/0/color",
    "/lights/0/intensity",
    "/background",
    "/render",
    "/render/width",
    "/render/height",
    "/render/samples",
    "/flythrough",
    "/flythrough/interp",
    "/flythrough/position_interp",
    "/flythrough/keys",
    "/flythrough/keys/0",
    "/flythrough/keys/0/t",
    "/flythrough/keys/0/position",
    "/flythrough/keys/0/orientation",
    "/flythrough/keys/0/orientation/look_at",
    "/flythrough/keys/1/orientation/quat_wxyz",
    "/flythrough/keys/1/long_way",
};

/// A value of another type than `right`: a string for a number, a number for a string, and so on.
json wrongTypeFor(const json& right) {
  if (right.is_string()) return 7;
  if (right.is_number()) return "7";
  if (right.is_boolean()) return "yes";
  if (right.is_array()) return json{{"x", 7}};
  return json::array({7});  // an object
}

/// "/meshes/0/spin/axis" as the program names it: "meshes[0].spin.axis".
std::string pathOf(const std::string& pointer) {
  std::string path;
  std::istringstream in(pointer.substr(1));
  for (std::string token; std::getline(in, token, '/');) {
    const bool index = token.find_first_not_of("0123456789") == std::string::npos;
    path += index ? "[" + token + "]" : (path.empty() ? "" : ".") + token;
  }
  return path;
}

/// "/meshes/0/spin/axis" as a test name: "meshes_0_spin_axis".
std::string nameOf(const std::string& pointer) {
  std::string name = pointer.substr(1);
  for (char& c : name)
    if (c == '/') c = '_';
  return name;
}

/// One row for each key: kFullScene with that key's value replaced by one of the wrong type, given
/// in turn to each command that reads scenes.
// clang-format off
std::vector<Row> wrongTypeRows() {
  std::vector<Row> rows;
  const std::vector<std::vector<std::string>> commands = {
      render("@/scene.json"),
      {"turntable", "@/scene.json", "-o", "@/frames"},
      {"flythrough", "@/scene.json", "-o", "@/frames"},
      {"view", "@/scene.json"},
  };
  std::size_t i = 0;
  for (const char* key : kSceneKeys) {
    json doc = json::parse(kFullScene);
    const json::json_pointer pointer(key);
    doc[pointer] = wrongTypeFor(doc.contains(pointer) ? doc[pointer] : json::object());
    const std::vector<std::string>& command = commands[i++ % commands.size()];
    rows.push_back({"scene_key_" + nameOf(key) + "_wrong_type_" + command[0], command, kBadInput,
                    {"@/scene.json: " + pathOf(key) + ":"}, file("scene.json", doc.dump(2))});
  }
  return rows;
}
// clang-format on

// ---- The table ----

// (Not reformatted: the rows are laid out as a table, one row a line or two.)
// clang-format off
// The table itself, some 450 lines: one row an entry, data rather than logic, kept in one
// function so that it reads (and is searched) as a table.
std::vector<Row> table() {
  std::vector<Row> r = {
      // orbit rotation and orbit slerp: bad SPECs and values, and a full disk.
      {"rotation_spec_unknown_form", {"rotation", "spin:1,2,3"}, kBadInput, {"spin:1,2,3", "unknown form"}},
      {"rotation_spec_too_few_numbers", {"rotation", "quat:1,0,0"}, kBadInput, {"4 numbers"}},
      {"rotation_spec_nan", {"rotation", "axis-angle:0,0,1,nan"}, kBadInput, {"'nan' is not finite"}},
      {"rotation_spec_huge_number", {"rotation", "rotvec:1e999,0,0"}, kBadInput, {"'1e999' is out of range"}},
      {"rotation_spec_reflection", {"rotation", "matrix:1,0,0,0,1,0,0,0,-1"}, kBadInput, {"reflection"}},
      {"rotation_to_bad_sequence", {"rotation", kIdentity, "--to", "euler:xyy"}, kBadInput, {"--to", "xyy"}},
      {"rotation_stdout_full", {"rotation", kIdentity}, kRuntime, {"standard output: No space left on device"}, {},
       Runner::FullStdout},
      {"slerp_t_nan", {"slerp", kIdentity, "quat:0,1,0,0", "--t", "nan"}, kBadInput, {"--t 'nan' is not finite"}},
      {"slerp_t_missing", {"slerp", kIdentity, "quat:0,1,0,0"}, kBadInput, {"--t"}},
      {"slerp_one_spec", {"slerp", kIdentity, "--t", "0.5"}, kBadInput, {"SPEC"}},
      {"slerp_t_huge_number", {"slerp", kIdentity, "quat:0,1,0,0", "--t", "1e999"}, kBadInput,
       {"--t '1e999' is out of range"}},
      {"slerp_zero_quaternion", {"slerp", kIdentity, "quat:0,0,0,0", "--t", "0.5"}, kBadInput, {"zero"}},
      {"slerp_stdout_full", {"slerp", kIdentity, "quat:0,1,0,0", "--t", "0.5"}, kRuntime,
       {"standard output: No space left on device"}, {}, Runner::FullStdout},

      // The render and camera options (here on orbit render, the default scene).
      {"render_size_0x0", renderWith("--size", "0x0"), kBadInput, {"--size '0x0'"}},
      {"render_size_1x99999", renderWith("--size", "1x99999"), kBadInput, {"--size '1x99999'"}},
      {"render_size_abc", renderWith("--size", "abc"), kBadInput, {"--size 'abc'"}},
      {"render_size_no_height", renderWith("--size", "64x"), kBadInput, {"--size '64x'"}},
      {"render_samples_3", renderWith("--samples", "3"), kBadInput, {"--samples '3'"}},
      {"render_background_short", renderWith("--background", "#12345"), kBadInput, {"--background '#12345'"}},
      {"render_background_name", renderWith("--background", "red"), kBadInput, {"--background 'red'"}},
      {"render_azimuth_nan", renderWith("--azimuth", "nan"), kBadInput, {"--azimuth 'nan'"}},
      {"render_elevation_91", renderWith("--elevation", "91"), kBadInput, {"--elevation '91'"}},
      {"render_distance_negative", renderWith("--distance", "-1"), kBadInput, {"--distance '-1'"}},
      {"render_orientation_two_numbers", renderWith("--orientation", "1,2"), kBadInput, {"--orientation '1,2'"}},
      {"render_orientation_zero", renderWith("--orientation", "0,0,0,0"), kBadInput, {"--orientation '0,0,0,0'"}},
      {"render_posing_wat", renderWith("--posing", "wat"), kBadInput, {"--posing 'wat'"}},
      {"render_aa_fxaa", renderWith("--aa", "fxaa"), kBadInput, {"--aa 'fxaa'", "none, msaa4 or edge"}},
      {"render_aa_and_samples", {"render", "-o", "@/out.png", "--aa", "edge", "--samples", "4"}, kBadInput,
       {"--aa and --samples"}},
      {"scene_aa_unknown", render("@/scene.json"), kBadInput, {"@/scene.json", "render.aa 'smaa'"},
       file("scene.json", R"({"meshes": [{"mesh": "builtin:cube"}], "render": {"aa": "smaa"}})")},
      {"scene_aa_and_samples", render("@/scene.json"), kBadInput, {"@/scene.json", "render.aa", "either aa or samples"},
       file("scene.json", R"({"meshes": [{"mesh": "builtin:cube"}], "render": {"aa": "edge", "samples": 4}})")},
      {"render_unknown_option", {"render", "-o", "@/out.png", "--bogus"}, kBadInput, {"--bogus"}},
      {"render_device_99", renderWith("--device", "99"), kRuntime, {"no Vulkan device matches '99'"}},

      // orbit turntable and orbit flythrough.
      {"turntable_frames_0", {"turntable", "-o", "@/frames", "--frames", "0"}, kBadInput, {"--frames '0'"}},
      {"turntable_frames_range_5_2", {"turntable", "-o", "@/frames", "--frames-range", "5:2"}, kBadInput,
       {"--frames-range '5:2'"}},
      {"turntable_poses_ply", {"turntable", "-o", "@/frames", "--poses", "ply"}, kBadInput, {"--poses 'ply'"}},
      {"turntable_no_output", {"turntable", "--frames", "2"}, kBadInput, {"--output"}},
      {"turntable_elevation_91", {"turntable", "-o", "@/frames", "--elevation", "91"}, kBadInput, {"--elevation '91'"}},
      {"turntable_frames_range_past_the_end", {"turntable", "-o", "@/frames", "--frames", "4", "--frames-range", "4:"},
       kBadInput, {"--frames-range '4:'"}},
      {"turntable_samples_2", {"turntable", "-o", "@/frames", "--samples", "2"}, kBadInput, {"--samples '2'"}},
      // The folder does not exist, and is not made when there is no device to draw the frames.
      {"turntable_device_99", {"turntable", "-o", "@/frames", "--device", "99"}, kRuntime,
       {"no Vulkan device matches '99'"}},
      {"flythrough_fps_0", {"flythrough", "-o", "@/frames", "--fps", "0"}, kBadInput, {"--fps"}},
      {"flythrough_fps_nan", {"flythrough", "-o", "@/frames", "--fps", "nan"}, kBadInput, {"--fps 'nan'"}},
      {"flythrough_interp_nlerp", {"flythrough", "-o", "@/frames", "--interp", "nlerp"}, kBadInput, {"'nlerp'"}},
      {"flythrough_frames_range_letters", {"flythrough", "-o", "@/frames", "--frames-range", "a:b"}, kBadInput,
       {"--frames-range 'a:b'"}},
      {"flythrough_background_hex_letters", {"flythrough", "-o", "@/frames", "--background", "#ggggggg"}, kBadInput,
       {"--background '#ggggggg'"}},
      {"flythrough_obj_has_no_path", {"flythrough", "@/tri.obj", "-o", "@/frames"}, kBadInput, {"flythrough"},
       file("tri.obj", kTriangle)},

      // orbit view checks its scene, options and script before it opens a window (DISPLAY is
      // empty here: a row that got as far would fail on the display instead).
      {"view_elevation_91", {"view", "--elevation", "91"}, kBadInput, {"--elevation '91'"}},
      {"view_size_0x0", {"view", "--size", "0x0"}, kBadInput, {"--size '0x0'"}},
      {"view_script_without_file", {"view", "--script"}, kBadInput, {"--script"}},
      {"view_scene_missing", {"view", "@/missing.json"}, kBadInput, {"@/missing.json"}},
      {"view_script_missing", {"view", "--script", "@/missing.txt"}, kBadInput, {"@/missing.txt", "does not exist"}},
      {"view_script_directory", {"view", "--script", "@/script.txt"}, kBadInput, {"@/script.txt", "directory"},
       folder("script.txt")},
      {"view_script_unreadable", {"view", "--script", "@/script.txt"}, kBadInput, {"@/script.txt", "Permission denied"},
       file("script.txt", "quit\n"), Runner::Plain, {"script.txt"}},
      {"view_script_binary", {"view", "--script", "@/script.txt"}, kBadInput, {"@/script.txt:1:", "control character"},
       file("script.txt", garbage(4096))},
      {"view_script_utf16", {"view", "--script", "@/script.txt"}, kBadInput, {"@/script.txt", "UTF-16"},
       file("script.txt", utf16("drag 10 10 20 20\nquit\n"))},
      {"view_script_truncated", {"view", "--script", "@/script.txt"}, kBadInput,
       {"@/script.txt:2:", "drag X0 Y0 X1 Y1"},
       file("script.txt", "wait 2\ndrag 10 10 2")},
      {"view_script_huge_number", {"view", "--script", "@/script.txt"}, kBadInput, {"@/script.txt:1:", "'1e999'"},
       file("script.txt", "wait 1e999\n")},
      {"view_script_nan", {"view", "--script", "@/script.txt"}, kBadInput, {"@/script.txt:1:", "'nan'"},
       file("script.txt", "scroll nan\n")},
      {"view_script_ten_megabyte_line", {"view", "--script", "@/script.txt"}, kBadInput, {"@/script.txt:1:", "FRAMES"},
       generated("script.txt", [] { return "wait " + std::string(kTenMegabytes, '9'); })},

      // orbit devices takes no --device; orbit bench rotate's options.
      {"devices_device_option", {"devices", "--device", "99"}, kBadInput, {"--device"}},
      {"devices_stdout_full", {"devices"}, kRuntime, {"standard output: No space left on device"}, {},
       Runner::FullStdout},
      {"bench_rotate_vertices_0", {"bench", "rotate", "--vertices", "0"}, kBadInput, {"--vertices '0'"}},
      {"bench_rotate_vertices_abc", {"bench", "rotate", "--vertices", "abc"}, kBadInput, {"--vertices 'abc'"}},
      {"bench_rotate_vertices_too_many", {"bench", "rotate", "--vertices", "5e9"}, kBadInput, {"--vertices '5e9'"}},
      {"bench_rotate_repeat_0", {"bench", "rotate", "--repeat", "0"}, kBadInput, {"--repeat '0'"}},
      {"bench_rotate_device_99", {"bench", "rotate", "--vertices", "16", "--device", "99"}, kRuntime,
       {"no Vulkan device matches '99'"}},
      {"bench_no_subcommand", {"bench"}, kBadInput, {"subcommand"}},

      // An OBJ file given as SCENE.
      {"obj_missing", render("@/missing.obj"), kBadInput, {"@/missing.obj"}},
      {"obj_empty", render("@/mesh.obj"), kBadInput, {"@/mesh.obj", "no faces"}, file("mesh.obj", "")},
      {"obj_directory", render("@/mesh.obj"), kBadInput, {"@/mesh.obj", "not a regular file"}, folder("mesh.obj")},
      {"obj_unreadable", render("@/mesh.obj"), kBadInput, {"@/mesh.obj"}, file("mesh.obj", kTriangle), Runner::Plain,
       {"mesh.obj"}},
      {"obj_binary", render("@/mesh.obj"), kBadInput, {"@/mesh.obj"}, file("mesh.obj", garbage(4096))},
      {"obj_utf16", render("@/mesh.obj"), kBadInput, {"@/mesh.obj"}, file("mesh.obj", utf16(kTriangle))},
      {"obj_truncated_last_face", render("@/mesh.obj"), kBadInput, {"@/mesh.obj", "fewer than three vertices"},
       file("mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4")},
      {"obj_huge_number", render("@/mesh.obj"), kBadInput, {"@/mesh.obj", "not finite"},
       file("mesh.obj", "v 1e999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")},
      {"obj_nan", render("@/mesh.obj"), kBadInput, {"@/mesh.obj", "line 1: 'nan' is not a number"},
       file("mesh.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")},
      {"obj_infinity", render("@/mesh.obj"), kBadInput, {"@/mesh.obj", "line 1: 'inf' is not a number"},
       file("mesh.obj", "v inf 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")},
      {"obj_face_index_zero", render("@/mesh.obj"), kBadInput, {"@/mesh.obj"},
       file("mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")},
      {"obj_face_index_before_the_start", render("@/mesh.obj"), kBadInput, {"@/mesh.obj", "out of range"},
       file("mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n")},
      {"obj_face_index_out_of_range", render("@/mesh.obj"), kBadInput, {"@/mesh.obj", "out of range"},
       file("mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")},
      {"obj_ten_megabyte_line", render("@/mesh.obj"), kBadInput, {"@/mesh.obj", "not finite"},
       generated("mesh.obj",
                 [] { return "v " + std::string(kTenMegabytes, '7') + " 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"; })},

      // A scene file.
      {"scene_missing", render("@/scene.json"), kBadInput, {"@/scene.json", "does not exist"}},
      {"scene_empty", render("@/scene.json"), kBadInput, {"@/scene.json", "empty"}, file("scene.json", "")},
      {"scene_directory", render("@/scene.json"), kBadInput, {"@/scene.json", "directory"}, folder("scene.json")},
      {"scene_unreadable", render("@/scene.json"), kBadInput, {"@/scene.json", "Permission denied"},
       file("scene.json", kCubeScene),
       Runner::Plain, {"scene.json"}},
      {"scene_binary", render("@/scene.json"), kBadInput, {"@/scene.json", "invalid JSON"},
       file("scene.json", garbage(4096))},
      {"scene_utf16", render("@/scene.json"), kBadInput, {"@/scene.json", "UTF-16"},
       file("scene.json", utf16(kCubeScene))},
      {"scene_truncated", {"turntable", "@/scene.json", "-o", "@/frames"}, kBadInput,
       {"@/scene.json", "invalid JSON", "line 2"},
       file("scene.json", "{\"meshes\": [{\"mesh\": \"builtin:cube\",\n  \"position\": [0, 0")},
      {"scene_huge_number", {"flythrough", "@/scene.json", "-o", "@/frames"}, kBadInput, {"@/scene.json", "1e999"},
       file("scene.json", R"({"meshes": [{"mesh": "builtin:cube", "scale": 1e999}]})")},
      {"scene_nan", {"view", "@/scene.json"}, kBadInput, {"@/scene.json", "invalid JSON"},
       file("scene.json", R"({"meshes": [{"mesh": "builtin:cube", "scale": NaN}]})")},
      {"scene_duplicate_key", render("@/scene.json"), kBadInput, {"@/scene.json", "meshes[0].mesh: duplicate key"},
       file("scene.json", R"({"meshes": [{"mesh": "builtin:cube", "mesh": "builtin:torus"}]})")},
      {"scene_ten_megabyte_line", render("@/scene.json"), kBadInput, {"@/scene.json", "meshes[0].color"},
       generated("scene.json", [] { return sceneWithColor(std::string(kTenMegabytes, 'a')); })},
      {"scene_long_mesh_name", render("@/scene.json"), kBadInput, {"@/scene.json", "meshes[0].mesh"},
       generated("scene.json", [] { return sceneWithMesh(std::string(100'000, 'm') + ".obj"); })},

      // A scene's OBJ path.
      {"scene_obj_missing", render("@/scene.json"), kBadInput, {"@/scene.json", "meshes[0].mesh", "missing.obj"},
       file("scene.json", sceneWithMesh("missing.obj"))},
      {"scene_obj_directory", render("@/scene.json"), kBadInput, {"@/scene.json", "meshes[0].mesh", "directory"},
       all({file("scene.json", sceneWithMesh("models")), folder("models")})},
      {"scene_obj_empty", render("@/scene.json"), kBadInput, {"@/mesh.obj", "no faces"},
       all({file("scene.json", sceneWithMesh("mesh.obj")), file("mesh.obj", "")})},
      {"scene_obj_unreadable", render("@/scene.json"), kBadInput, {"@/mesh.obj"},
       all({file("scene.json", sceneWithMesh("mesh.obj")), file("mesh.obj", kTriangle)}), Runner::Plain,
       {"mesh.obj"}},
      {"scene_obj_binary", {"turntable", "@/scene.json", "-o", "@/frames"}, kBadInput, {"@/mesh.obj"},
       all({file("scene.json", sceneWithMesh("mesh.obj")), file("mesh.obj", garbage(4096)),
            folder("frames")})},
      {"scene_obj_face_index_out_of_range", render("@/scene.json"), kBadInput, {"@/mesh.obj", "out of range"},
       all({file("scene.json", R"({"meshes": [{"mesh": "builtin:cube"}, {"mesh": "mesh.obj"}]})"),
            file("mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 3 2 9\n")})},

      // Outputs. A bad scene over an existing PNG: the PNG stays as it was.
      {"render_bad_scene_over_existing_png", render("@/scene.json"), kBadInput, {"@/scene.json", "meshes[0].scale"},
       all({file("scene.json", R"({"meshes": [{"mesh": "builtin:cube", "scale": -1}]})"),
            file("out.png", kPreviousPng)})},
      {"render_into_unwritable_folder", renderTo("@/locked/out.png"), kRuntime,
       {"@/locked/out.png", "Permission denied"}, folder("locked"), Runner::Plain, {}, {"locked"}},
      {"render_onto_a_folder", renderTo("@/out.png"), kRuntime, {"@/out.png", "directory"}, folder("out.png")},
      {"render_into_missing_folder", renderTo("@/nowhere/out.png"), kRuntime, {"@/nowhere"}},
      {"render_stdout_full", renderTo("-"), kRuntime, {"standard output", "No space left on device"}, {},
       Runner::FullStdout},
      {"render_file_size_limit", renderTo("@/out.png"), kRuntime, {"@/out.png", "File too large"}, {},
       Runner::FileSizeLimit},
      {"render_file_size_limit_over_existing_png", renderTo("@/out.png"), kRuntime, {"@/out.png", "File too large"},
       file("out.png", kPreviousPng), Runner::FileSizeLimit},
      {"turntable_into_unwritable_folder", {"turntable", "-o", "@/locked/frames", "--frames", "2", "--size", "64x64"},
       kRuntime, {"@/locked/frames", "Permission denied"}, folder("locked"), Runner::Plain, {}, {"locked"}},
      {"turntable_onto_a_file", {"turntable", "-o", "@/frames", "--frames", "2", "--size", "64x64"}, kRuntime,
       {"@/frames", "not a directory"}, file("frames", kPreviousPng)},
      {"turntable_file_size_limit",
       {"turntable", "-o", "@/frames", "--frames", "2", "--size", "64x64", "--samples", "1", "--poses", "none"},
       kRuntime, {"@/frames/frame_0000.png", "File too large"}, folder("frames"), Runner::FileSizeLimit},
      // orbit views: the sampling's options, refused before any file (issue 15).
      {"views_count_zero", {"views", "-o", "@/v", "--count", "0"}, kBadInput, {"--count '0'"}},
      {"views_elevation_crossed", {"views", "-o", "@/v", "--count", "3", "--elevation", "50:10"}, kBadInput,
       {"--elevation '50:10'", "MIN is above MAX"}},
      {"views_elevation_past_the_pole", {"views", "-o", "@/v", "--count", "3", "--elevation", "0:91"}, kBadInput,
       {"--elevation '0:91'"}},
      {"views_distance_crossed", {"views", "-o", "@/v", "--count", "3", "--distance", "4:2"}, kBadInput,
       {"--distance '4:2'", "MIN is above MAX"}},
      {"views_unknown_sampling", {"views", "-o", "@/v", "--count", "3", "--sampling", "spiral"}, kBadInput,
       {"--sampling: view sampling 'spiral'"}},
      // The surface outputs (issue 15): refused before any file.
      {"outputs_unknown_name", {"turntable", "-o", "@/t", "--frames", "2", "--outputs", "color,albedo"}, kBadInput,
       {"--outputs 'color,albedo'", "unknown output 'albedo'"}},
      {"outputs_named_twice", {"render", "-o", "@/o.png", "--outputs", "depth,mask,depth"}, kBadInput,
       {"'depth' is named twice"}},
      {"outputs_depth_png_scale_overflows",
       {"views", "-o", "@/v", "--count", "2", "--size", "32x32", "--outputs", "depth", "--depth-png-scale", "1e6"},
       kBadInput, {"--depth-png-scale '1e6': depths here reach", "past the 16-bit PNG's 65535"}},
      {"outputs_depth_png_scale_without_depth", {"render", "-o", "@/o.png", "--depth-png-scale", "1000"}, kBadInput,
       {"--depth-png-scale needs the depth output"}},
      {"outputs_depth_png_scale_not_positive",
       {"render", "-o", "@/o.png", "--outputs", "depth", "--depth-png-scale", "-5"}, kBadInput,
       {"--depth-png-scale '-5'"}},
      {"outputs_unknown_depth_kind", {"render", "-o", "@/o.png", "--outputs", "depth", "--depth", "z"}, kBadInput,
       {"--depth 'z'"}},
      {"outputs_unknown_exr_compression", {"render", "-o", "@/o.png", "--outputs", "depth", "--exr-compression", "b44"},
       kBadInput, {"--exr-compression 'b44'"}},
      {"outputs_depth_kind_without_depth", {"render", "-o", "@/o.png", "--outputs", "mask", "--depth", "ray"},
       kBadInput, {"--depth needs the depth output"}},
      {"outputs_normals_space_without_normal", {"turntable", "-o", "@/t", "--frames", "2", "--normals", "camera"},
       kBadInput, {"--normals needs the normal output"}},
      {"outputs_to_stdout", {"render", "-o", "-", "--outputs", "mask"}, kBadInput, {"-o -"}},
      // glTF files (issue 16): one line naming the file and the JSON path.
      {"gltf_node_cycle", {"render", "@/c.gltf", "-o", "@/o.png"}, kBadInput, {"@/c.gltf", "nodes[0]: is reached twice"},
       file("c.gltf", R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],
                          "nodes": [{"children": [1]}, {"children": [0]}]})")},
      {"gltf_zero_quaternion", {"render", "@/q.gltf", "-o", "@/o.png"}, kBadInput,
       {"@/q.gltf", "nodes[0].rotation: is the zero quaternion"},
       file("q.gltf", R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"rotation": [0, 0, 0, 0]}]})")},
      {"gltf_missing_buffer", {"render", "@/b.gltf", "-o", "@/o.png"}, kBadInput, {"@/b.gltf", "gone.bin"},
       file("b.gltf", R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 36, "uri": "gone.bin"}],
                          "scenes": [{"nodes": [0]}], "nodes": [{}]})")},
      {"gltf_truncated_glb", {"render", "@/t.glb", "-o", "@/o.png"}, kBadInput, {"@/t.glb", "glTF Binary"},
       file("t.glb", std::string("glTF\x02\0\0\0\x40\0\0\0", 12))},
      {"gltf_without_triangles", {"render", "@/e.gltf", "-o", "@/o.png"}, kBadInput, {"@/e.gltf", "no triangles"},
       file("e.gltf", R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{}]})")},
      {"gltf_scene_without_gltf", {"render", "-o", "@/o.png", "--gltf-scene", "1"}, kBadInput,
       {"--gltf-scene '1': the scene has no glTF mesh"}},
      {"gltf_scene_key_on_obj", {"render", "@/s.json", "-o", "@/o.png"}, kBadInput,
       {"meshes[0].gltf_scene: only a .gltf or .glb mesh has scenes"},
       [](const TempDir& t) {
         t.write("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
         t.write("s.json", R"({"meshes": [{"mesh": "m.obj", "gltf_scene": 1}]})");
       }},
      {"gltf_animation_without_gltf", {"render", "-o", "@/o.png", "--animation", "walk"}, kBadInput,
       {"--animation 'walk': the scene has no glTF mesh"}},
      {"gltf_animation_key_on_obj", {"render", "@/s.json", "-o", "@/o.png"}, kBadInput,
       {"meshes[0].animation: only a .gltf or .glb mesh has animations"},
       [](const TempDir& t) {
         t.write("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
         t.write("s.json", R"({"meshes": [{"mesh": "m.obj", "animation": "walk"}]})");
       }},
      {"gltf_animation_missing", {"render", "@/a.gltf", "-o", "@/o.png", "--animation", "3"}, kBadInput,
       {"animation (meshes[0]) '3': ", "@/a.gltf", " has no animation of that name or number (it has none)"},
       file("a.gltf", R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
                          "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
                          "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAAAA"}],
                          "bufferViews": [{"buffer": 0, "byteLength": 36}],
                          "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}]})")},
      {"gltf_animation_channel_on_matrix", {"render", "@/m.gltf", "-o", "@/o.png"}, kBadInput,
       {"@/m.gltf", "animations[0].channels[0].target.node: nodes[0] has a matrix"},
       file("m.gltf", R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],
                          "nodes": [{"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}],
                          "animations": [{"samplers": [{"input": 0, "output": 0}],
                                          "channels": [{"sampler": 0, "target": {"node": 0, "path": "scale"}}]}]})")},
      {"flythrough_without_path_or_animation", {"flythrough", "@/s.json", "-o", "@/fly"}, kBadInput,
       {"the scene has no \"flythrough\" section to follow and plays no glTF animation"},
       file("s.json", R"({"meshes": [{"mesh": "builtin:cube"}]})")},
      {"gltf_camera_without_gltf", {"render", "-o", "@/o.png", "--camera", "0"}, kBadInput,
       {"--camera '0': the scene has no glTF mesh"}},
      {"gltf_camera_and_azimuth", {"render", "@/e.gltf", "-o", "@/o.png", "--camera", "0", "--azimuth", "10"},
       kBadInput, {"--camera '0' places the camera"},
       file("e.gltf", R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{}]})")},
      {"gltf_orthographic_camera", {"render", "@/o.gltf", "-o", "@/o.png", "--camera", "0"}, kBadInput,
       {"@/o.gltf", "cameras[0]: an orthographic camera is not supported"},
       file("o.gltf", R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"camera": 0}],
                          "cameras": [{"type": "orthographic",
                                       "orthographic": {"xmag": 1, "ymag": 1, "znear": 0.1, "zfar": 10}}]})")},
      // Outputs that are inputs, through links or not (issue 12): refused, nothing replaced.
      {"render_onto_its_own_scene", renderTo("@/scene.json", "@/scene.json"), kBadInput,
       {"@/scene.json", "is an input of this command"}, file("scene.json", kCubeScene)},
      {"render_onto_its_own_obj", renderTo("@/mesh.obj", "@/mesh.obj"), kBadInput,
       {"@/mesh.obj", "is an input of this command"}, file("mesh.obj", kTriangle)},
      {"render_onto_the_scenes_obj", renderTo("@/mesh.obj", "@/scene.json"), kBadInput,
       {"@/mesh.obj", "is an input of this command"},
       all({file("scene.json", sceneWithMesh("mesh.obj")), file("mesh.obj", kTriangle)})},
      {"render_through_a_link_onto_its_scene", renderTo("@/alias.png", "@/scene.json"), kBadInput,
       {"@/alias.png", "is an input of this command (", "scene.json)"},
       all({file("scene.json", kCubeScene), symlink("alias.png", "scene.json")})},
      {"turntable_frame_onto_its_obj",
       {"turntable", "@/frames/frame_0000.png", "-o", "@/frames", "--frames", "1", "--size", "64x64", "--samples", "1",
        "--poses", "none"},
       kBadInput, {"@/frames/frame_0000.png", "is an input of this command"},
       all({folder("frames"), file("frames/frame_0000.png", kTriangle)})},
      // Outputs the writer must not rename over, or cannot resolve.
      {"render_into_a_link_loop", renderTo("@/loop.png"), kRuntime, {"@/loop.png", "Too many levels of symbolic links"},
       all({symlink("loop.png", "loop2.png"), symlink("loop2.png", "loop.png")})},
      {"render_through_a_link_into_a_missing_folder", renderTo("@/link.png"), kRuntime,
       {"@/link.png (a link to ", "gone/x.png)", "No such file or directory"}, symlink("link.png", "gone/x.png")},
      // Device nodes the row makes itself: written in place or refused, never renamed over.
      {"render_onto_a_full_device", renderTo("@/full"), kRuntime, {"@/full", "No space left on device"},
       node("full", S_IFCHR, 1, 7), Runner::Plain, {}, {}, true},
      {"render_through_a_link_onto_a_full_device", renderTo("@/out.png"), kRuntime, {"@/out.png", "No space left"},
       all({node("full", S_IFCHR, 1, 7), symlink("out.png", "full")}), Runner::Plain, {}, {}, true},
      {"render_onto_a_block_device", renderTo("@/disk"), kBadInput, {"@/disk", "block device"},
       node("disk", S_IFBLK, 7, 0), Runner::Plain, {}, {}, true},
      {"turntable_frame_onto_a_block_device",
       {"turntable", "-o", "@/frames", "--frames", "1", "--size", "64x64", "--samples", "1", "--poses", "none"},
       kBadInput, {"@/frames/frame_0000.png", "block device"},
       all({folder("frames"), node("frames/frame_0000.png", S_IFBLK, 7, 0)}), Runner::Plain, {}, {}, true},
      {"render_onto_a_link_to_a_folder", renderTo("@/link.png"), kRuntime, {"@/link.png", "Is a directory"},
       all({folder("sub"), symlink("link.png", "sub")})},
      {"turntable_onto_a_link_to_a_file", {"turntable", "-o", "@/frames", "--frames", "2", "--size", "64x64"}, kRuntime,
       {"@/frames", "not a directory"}, all({file("target", kPreviousPng), symlink("frames", "target")})},
      // Hostile structure (issue 12): refused before memory is spent, with the limit named.
      {"scene_nested_100000_levels", render("@/scene.json"), kBadInput, {"@/scene.json", "deeper than 256 levels"},
       generated("scene.json", [] { return nestedScene(100'000); })},
      {"scene_nested_257_levels", {"turntable", "@/scene.json", "-o", "@/frames"}, kBadInput,
       {"@/scene.json", "deeper than 256 levels"}, generated("scene.json", [] { return nestedScene(254); })},  // 3 levels above the position
      {"scene_five_lights", render("@/scene.json"), kBadInput, {"@/scene.json", "lights", "at most 4"},
       file("scene.json", R"({"meshes": [{"mesh": "builtin:cube"}], "lights": [{}, {}, {}, {}, {}]})")},
      {"flythrough_into_unwritable_folder", {"flythrough", "-o", "@/locked/frames", "--fps", "1", "--size", "64x64"},
       kRuntime, {"@/locked/frames", "Permission denied"}, folder("locked"), Runner::Plain, {}, {"locked"}},
  };
  const std::vector<Row> types = wrongTypeRows();
  r.insert(r.end(), types.begin(), types.end());
  return r;
}
// clang-format on

/// The rows this build runs. Under the sanitizers every process starts several times slower (as
/// in tests/cli/CMakeLists.txt, the sanitizer run checks a share): every row with a file of its
/// own (what the parsers read), a sixth of the wrong-type rows and a third of the others.
std::vector<Row> rows() {
  std::vector<Row> all = table();
#ifndef ORBIT_BAD_INPUT_SUBSET
  return all;
#else
  std::vector<Row> some;
  std::size_t types = 0, others = 0;
  for (Row& row : all) {
    const bool wrongType = row.name.rfind("scene_key_", 0) == 0;
    if (wrongType ? types++ % 6 == 0 : (row.prepare || others++ % 3 == 0)) some.push_back(std::move(row));
  }
  return some;
#endif
}

// ---- Running a row ----

std::string expand(const std::string& text, const fs::path& dir) {
  return !text.empty() && text[0] == '@' ? dir.string() + text.substr(1) : text;
}

/// The size and an FNV-1a hash of a file's bytes: enough to see that it changed.
std::string sizeAndHash(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t h = 14695981039346656037ull, size = 0;
  std::vector<char> chunk(1 << 16);
  while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0) {
    const auto n = static_cast<std::size_t>(in.gcount());
    for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(chunk[i])) * 1099511628211ull;
    size += n;
  }
  return std::to_string(size) + " bytes, hash " + std::to_string(h);
}

/// Each path under a folder, with "folder" or its size and content hash.
using Snapshot = std::map<std::string, std::string>;

/// Everything under `dir`, hidden files included.
Snapshot snapshot(const fs::path& dir) {
  Snapshot entries;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().lexically_relative(dir).string();  // no link is resolved
    struct stat st {};
    if (e.is_symlink()) {  // the link itself: its target is an entry of its own when it is here
      entries[name] = "link to " + fs::read_symlink(e.path()).string();
    } else if (::lstat(e.path().c_str(), &st) == 0 && (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode))) {
      // Never read: /dev/full's numbers give endless zeros. Still the same node?
      entries[name] = std::string(S_ISCHR(st.st_mode) ? "character" : "block") + " device " +
                      std::to_string(major(st.st_rdev)) + "," + std::to_string(minor(st.st_rdev));
    } else if (e.is_directory()) {
      entries[name] = "folder";
    } else if (::access(e.path().c_str(), R_OK) != 0) {  // mode 000 and not root
      entries[name] = "unreadable, " + std::to_string(e.file_size()) + " bytes";
    } else {
      entries[name] = sizeAndHash(e.path());
    }
  }
  return entries;
}

std::string differences(const Snapshot& before, const Snapshot& after) {
  std::string out;
  for (const auto& [name, what] : after) {
    const auto it = before.find(name);
    if (it == before.end())
      out += "  added: " + name + " (" + what + ")\n";
    else if (it->second != what)
      out += "  changed: " + name + " (" + it->second + " -> " + what + ")\n";
  }
  for (const auto& [name, what] : before)
    if (!after.count(name)) out += "  removed: " + name + "\n";
  return out;
}

/// stderr's lines, without those a library may print about XDG_RUNTIME_DIR.
std::vector<std::string> messageLines(const std::string& err) {
  std::vector<std::string> lines;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("error: XDG_RUNTIME_DIR", 0) != 0) lines.push_back(line);
  return lines;
}

/// The one checking function: what every refused input must give.
void expectRefused(const Row& row, const fs::path& dir, const ProcessResult& r, const Snapshot& before,
                   const Snapshot& after) {
  EXPECT_EQ(r.signal, 0) << "killed by a signal; stderr:\n" << r.err;
  EXPECT_EQ(r.exitStatus, row.status) << "stderr:\n" << r.err;
  if (row.runner != Runner::FullStdout) {
    EXPECT_EQ(r.out.size(), 0u) << "stdout: " << r.out.substr(0, 200);
  }
  EXPECT_EQ(after, before) << "the folder changed:\n" << differences(before, after);
  EXPECT_TRUE(r.err.empty() || r.err.back() == '\n') << "stderr does not end a line:\n" << r.err;
  const std::vector<std::string> lines = messageLines(r.err);
  ASSERT_EQ(lines.size(), 1u) << "stderr is not exactly one line:\n" << r.err.substr(0, 4000);
  const std::string& line = lines.front();
  std::printf("exit status %d: %s\n", r.exitStatus, line.substr(0, 300).c_str());
  EXPECT_EQ(line.rfind("orbit: ", 0), 0u) << line;
  EXPECT_LE(line.size(), kLongestLine) << "a message that long echoes its input: " << line.substr(0, 300) << "...";
  const auto control = [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; };
  EXPECT_FALSE(std::any_of(line.begin(), line.end(), control)) << "a control character in the message: " << line;
  // Under a file size limit, a driver that keeps GPU memory in a file (lavapipe 24+) cannot
  // have even a 64x64 frame's memory below the limit, so there the refusal comes before any
  // write, from gpu/memory_file.hpp; lavapipe 22.3 gets as far as the PNG's write.
  const bool memoryFirst = row.runner == Runner::FileSizeLimit && line.find(kMemoryInAFile) != std::string::npos;
  for (const std::string& m : memoryFirst ? kMemoryFileMentions : row.mentions)
    EXPECT_NE(line.find(expand(m, dir)), std::string::npos) << "'" << expand(m, dir) << "' is not in: " << line;
}

const std::vector<std::string> kAsNobody = {kSetpriv, "--reuid=65534", "--regid=65534", "--clear-groups"};

/// Whether the build can be run by nobody at all: not when it lies under a folder such as /root.
bool nobodyCanRunOrbit() {
  std::vector<std::string> argv = kAsNobody;
  argv.insert(argv.end(), {ORBIT_EXECUTABLE, "--help"});
  return orbit::testing::runProcess(argv).exitStatus == 0;
}

class BadInput : public ::testing::TestWithParam<Row> {
 protected:
  void TearDown() override {
    // Give the folder back to the test's own user so that TempDir can remove it.
    constexpr fs::perms kOwnerReadWrite = fs::perms::owner_read | fs::perms::owner_write;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(temp_.path(), ec))
      if (!e.is_symlink(ec))
        fs::permissions(e.path(), e.is_directory(ec) ? fs::perms::owner_all : kOwnerReadWrite, fs::perm_options::add,
                        ec);
  }

  TempDir temp_{"orbit-bad-input"};
  TempDir runtime_{"orbit-bad-input-runtime"};
};

TEST_P(BadInput, IsRefused) {
  const Row& row = GetParam();
  const fs::path& dir = temp_.path();
  if (row.needsRoot && ::geteuid() != 0) GTEST_SKIP() << "making device nodes needs root";
  if (row.prepare) row.prepare(temp_);

  // Mode bits stop everyone but root; root runs those rows' process as nobody instead.
  const bool locks = !row.unreadable.empty() || !row.unwritable.empty();
  const bool asNobody = locks && ::geteuid() == 0;
  if (asNobody && !fs::exists(kSetpriv)) GTEST_SKIP() << "util-linux's setpriv is needed to test permissions as root";
  if (asNobody && !nobodyCanRunOrbit())
    GTEST_SKIP() << "nobody cannot run " << ORBIT_EXECUTABLE << " (a folder on its path is closed to others)";
  if (row.runner == Runner::FileSizeLimit && !fs::exists(kPrlimit))
    GTEST_SKIP() << "util-linux's prlimit is needed to limit the file size";
  constexpr fs::perms kReadable = fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read;
  constexpr fs::perms kTraversable = kReadable | fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec;
  if (asNobody) {  // whatever the umask: everything readable by nobody, except what a row locks;
    // the folder writable by nobody too, so that an unreadable input is what the row tests (the
    // output's folder is checked before any input is read)
    fs::permissions(dir, fs::perms::all);
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
      if (!e.is_symlink())
        fs::permissions(e.path(), (e.is_directory() ? kTraversable : kReadable) | fs::perms::owner_write);
  }
  for (const std::string& name : row.unreadable) fs::permissions(dir / name, fs::perms::none);
  for (const std::string& name : row.unwritable) fs::permissions(dir / name, kTraversable);

  std::vector<std::string> argv;
  if (asNobody) argv = kAsNobody;
  if (row.runner == Runner::FileSizeLimit)
    argv.insert(argv.end(), {kPrlimit, "--fsize=" + std::to_string(kFileSizeLimit)});
  argv.push_back(ORBIT_EXECUTABLE);
  for (const std::string& a : row.args) argv.push_back(expand(a, dir));
  std::vector<std::string> env = orbit::testing::kOrbitEnvironment;
  env.push_back("XDG_RUNTIME_DIR=" + runtime_.path().string());
  env.push_back("DISPLAY=");  // orbit view must refuse its input before it looks for a display
  // nobody cannot write root's shader cache, and Mesa 25 says so on stderr.
  if (asNobody) env.push_back("MESA_SHADER_CACHE_DISABLE=true");

  const auto before = snapshot(dir);
  const ProcessResult r = orbit::testing::runProcess(
      argv, row.runner == Runner::FullStdout ? std::optional<std::string>("/dev/full") : std::nullopt, env);
  expectRefused(row, dir, r, before, snapshot(dir));
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::ValuesIn(rows()),
                         [](const ::testing::TestParamInfo<Row>& row) { return row.param.name; });

TEST(BadInputTable, CoversEnoughRows) {
  // Issue 7 asks for at least 40 cases across every command.
  const std::vector<Row> all = table();
  EXPECT_GE(all.size(), 45u);
  for (const char* command : {"rotation", "slerp", "render", "turntable", "flythrough", "view", "devices", "bench"}) {
    std::size_t n = 0;
    for (const Row& row : all) n += !row.args.empty() && row.args[0] == command;
    EXPECT_GE(n, 2u) << command;
  }
}

TEST(BadInputTable, TheFullSceneHasNoFaultOfItsOwn) {
  // Each wrong-type row must be refused for its one key: kFullScene itself passes every check
  // that orbit view makes before it looks for a display (and then fails on the missing display).
  const TempDir temp("orbit-bad-input");
  const fs::path scene = temp.write("scene.json", kFullScene);
  std::vector<std::string> env = orbit::testing::kOrbitEnvironment;
  env.push_back("DISPLAY=");
  const ProcessResult r = orbit::testing::runProcess({ORBIT_EXECUTABLE, "view", scene.string()}, std::nullopt, env);
  EXPECT_EQ(r.exitStatus, kRuntime) << r.err;
  EXPECT_NE(r.err.find("cannot open a window"), std::string::npos) << r.err;
}

}  // namespace bad_input_test
