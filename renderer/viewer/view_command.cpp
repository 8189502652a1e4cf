#include "viewer/view_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "base/error.hpp"
#include "base/interrupt.hpp"
#include "base/output_file.hpp"
#include "base/stopwatch.hpp"
#include "gpu/offscreen_renderer.hpp"
#include "gpu/presenter.hpp"
#include "image/png.hpp"
#include "render/frame_renderer.hpp"
#include "render/frame_setup.hpp"
#include "render/median.hpp"
#include "render/scene_setup.hpp"
#include "render/sequence_plan.hpp"
#include "viewer/align_mode.hpp"
#include "viewer/frame_quality.hpp"
#include "viewer/overlay.hpp"
#include "viewer/readout.hpp"
#include "viewer/view_script.hpp"
#include "viewer/viewer_input.hpp"
#include "viewer/window.hpp"

namespace orbit::viewer {
namespace {

using Clock = std::chrono::steady_clock;

/// orbit-view-0001.png, or the first number not taken when P is pressed.
std::string nextScreenshotName() {
  for (int i = 1;; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "orbit-view-%04d.png", i);
    if (!std::filesystem::exists(name)) return name;
  }
}

ShownState shownState(const ViewerInput& input, VkExtent2D extent) {
  return {input.pose(),
          input.sceneTime(),
          input.readoutVisible(),
          input.controller().mode() == camera::OrbitMode::Turntable,
          input.playing(),
          input.eulerSequence(),
          extent,
          input.shown()};
}

/// Where the viewer starts and the limits of its camera: framed as `orbit render` frames it.
ViewerSettings viewerSettings(const scene::Scene& scene, const render::SceneSetup& setup, VkExtent2D extent,
                              std::optional<camera::FlythroughPath> flythrough) {
  ViewerSettings settings;
  settings.home = render::orbitView(scene.camera, setup.extent, double(extent.width) / double(extent.height));
  settings.orbit.fovY = math::radians(scene.camera.fovDeg);
  settings.orbit.up = glm::normalize(scene.camera.up);
  settings.orbit.minDistance = setup.extent.radius > 0.0 ? setup.extent.radius * 1e-4 : 1e-6;
  settings.orbit.maxDistance = setup.extent.radius > 0.0 ? setup.extent.radius * 1e4 : 1e6;
  settings.center = setup.extent.center;
  settings.radius = setup.extent.radius > 0.0 ? setup.extent.radius : 1.0;
  settings.flythrough = std::move(flythrough);
  if (const std::optional<render::AnimationSpan> span = setup.posing.animationSpan())
    settings.animation = std::pair(span->start, span->end);
  return settings;
}

/// Waits, when destroyed, for the presenter's frames in flight (gpu/presenter.hpp).
struct FramesInFlightDrained {
  const gpu::Presenter& presenter;
  explicit FramesInFlightDrained(const gpu::Presenter& p) : presenter(p) {}
  FramesInFlightDrained(const FramesInFlightDrained&) = delete;
  FramesInFlightDrained& operator=(const FramesInFlightDrained&) = delete;
  ~FramesInFlightDrained() {
    try {
      presenter.waitIdle();
    } catch (const std::exception&) {  // a lost device: nothing is running any more
    }
  }
};

// While the view moves, frames are drawn with one sample at this fraction of the window's width
// and height (56 % of its pixels), and the presenter's blit scales them up with linear
// filtering, so that a moving view keeps its frame rate on a CPU device (bench/viewer_fps.py and
// docs/performance.md have the figures). The settled frame is full size.
constexpr double kMovingScale = 0.75;

/// The full-quality renderer (screenshots and settled frames, with the scene's edge filter), and
/// a one-sample one at kMovingScale of the size for the frames drawn while the view moves
/// (frame_quality.hpp).
struct ViewRenderers {
  std::unique_ptr<gpu::OffscreenRenderer> full, moving;
};

VkExtent2D movingExtent(VkExtent2D full) {
  const auto scaled = [](std::uint32_t n) { return std::max(1u, static_cast<std::uint32_t>(n * kMovingScale)); };
  return {scaled(full.width), scaled(full.height)};
}

ViewRenderers makeViewRenderers(const render::SceneSetup& setup, const scene::Scene& scene, VkExtent2D extent) {
  render::FrameTarget full = render::sceneTarget(scene);
  full.width = extent.width;
  full.height = extent.height;
  render::FrameTarget moving = full;
  const VkExtent2D cheap = movingExtent(extent);
  moving.width = cheap.width;
  moving.height = cheap.height;
  moving.samples = 1;
  moving.edgeFilter = false;
  return {render::makeFrameRenderer(setup, scene, full), render::makeFrameRenderer(setup, scene, moving)};
}

/// How the readout and --timings name a frame drawn while moving: "1 sample at 75 % size".
std::string movingQuality() {
  return "1 sample at " + std::to_string(static_cast<int>(kMovingScale * 100.0 + 0.5)) + " % size while moving";
}

ReadoutState readoutState(const ViewerInput& input, double frameMs, const std::string& quality) {
  ReadoutState readout;
  readout.orientation = input.pose().orientation;
  readout.sequence = input.eulerSequence();
  readout.turntable = input.controller().mode() == camera::OrbitMode::Turntable;
  readout.playing = input.playing();
  readout.frameMs = frameMs;
  readout.shown = shownName(input.shown());
  readout.quality = quality;
  return readout;
}

/// What --timings reports at the end: frames drawn (and how many cheaply), the per-frame
/// medians of the two halves of a frame, and the quality of the last one.
struct ViewTimings {
  std::size_t frames = 0, cheapFrames = 0;
  std::vector<double> drawMs, presentMs;
  std::string lastQuality;

  void print(double seconds) const {
    std::fprintf(stderr, "orbit: %zu frames in %.2f s (%.1f frames/s), %zu of them cheap (%s)\n", frames, seconds,
                 seconds > 0.0 ? double(frames) / seconds : 0.0, cheapFrames, movingQuality().c_str());
    std::fprintf(stderr,
                 "orbit: per frame, medians (ms): pose and draw %.1f, blit, readout and present %.1f; last frame "
                 "drawn with %s\n",
                 render::median(drawMs), render::median(presentMs),
                 lastQuality.empty() ? "nothing" : lastQuality.c_str());
  }
};

/// Waits until the window has a size to draw at; false when it was closed (or a signal came)
/// before it was ever shown.
bool waitUntilShown(const Window& window) {
  VkExtent2D size = window.framebufferSize();
  while ((size.width == 0 || size.height == 0) && !window.closeRequested() && base::interruptSignal() == 0) {
    window.waitEvents();
    size = window.framebufferSize();
  }
  return !window.closeRequested() && base::interruptSignal() == 0;
}

/// The window's frames from the first to the last: set-up in the constructor, one step a frame in
/// run(), teardown by the destructors. The members are made in the order they are declared: the
/// presenter (the swapchain) first, then what its frames in flight read (the renderers'
/// pictures, the overlay's buffers), then `drained_`. They are destroyed in the reverse order,
/// so `drained_` goes first and waits for the frames in flight: however the loop ends, those
/// finish before anything they read goes.
class ViewLoop {
 public:
  ViewLoop(const ViewOptions& args, const scene::Scene& scene, const render::SceneSetup& setup, Window& window,
           std::optional<ScriptPlayer>& player, std::optional<camera::FlythroughPath> flythrough,
           std::optional<Alignment>& alignment)
      : args_(args),
        scene_(scene),
        setup_(setup),
        posing_(setup.posing),
        alignment_(alignment),
        window_(window),
        player_(player),
        requested_(window.framebufferSize()),
        presenter_(*setup.context, requested_),
        renderers_(makeViewRenderers(setup, scene, presenter_.extent())),
        overlay_(std::make_unique<Overlay>(window, *setup.context, presenter_)),
        overlayPass_(presenter_.overlayPass()),
        drained_(presenter_),
        input_(viewportOf(presenter_.extent()),
               viewerSettings(scene, setup, presenter_.extent(), std::move(flythrough))),
        quality_(renderers_.moving != nullptr),
        fullQuality_(std::to_string(scene.render.samples) + (scene.render.samples == 1 ? " sample" : " samples")) {
    if (!player_) window_.connect(&input_);  // a script's input alone, so that its runs repeat exactly
  }
  ~ViewLoop() { window_.connect(nullptr); }  // the window outlives the input it fed
  ViewLoop(const ViewLoop&) = delete;
  ViewLoop& operator=(const ViewLoop&) = delete;

  /// Until Esc or Q, the window's close, or a signal (which then exits 128 + signal,
  /// base/interrupt.hpp); --timings reports at the end.
  void run() {
    const auto start = Clock::now();
    last_ = start;
    while (!input_.quitRequested() && !window_.closeRequested() && base::interruptSignal() == 0) {
      window_.pollEvents();
      if (!swapchainMatchesWindow()) {
        window_.waitEvents();
        continue;
      }
      advance();
      if (player_ && input_.quitRequested()) break;  // a script's quit ends the loop at once
      alignRequested();
      if (input_.takeScreenshotRequest()) screenshot(nextScreenshotName());
      // Scripts draw every frame (their waits count frames); real input only what changed.
      const bool refresh = window_.takeRefreshRequest();
      const FrameDraw kind =
          quality_.next(shownState(input_, renderers_.full->extent()), player_.has_value() || refresh || recreated_);
      recreated_ = false;
      if (kind == FrameDraw::Nothing) {
        window_.waitEvents();
        continue;
      }
      draw(kind);
    }
    if (args_.timings) timings_.print(std::chrono::duration<double>(Clock::now() - start).count());
  }

 private:
  static camera::Viewport viewportOf(VkExtent2D e) { return {double(e.width), double(e.height)}; }

  /// False while the window has no area (minimized); otherwise remakes the swapchain, the
  /// renderers and (for a new format) the overlay when the window's size changed or the
  /// swapchain went stale.
  bool swapchainMatchesWindow() {
    const VkExtent2D now = window_.framebufferSize();
    if (now.width == 0 || now.height == 0) return false;
    if (!stale_ && now.width == requested_.width && now.height == requested_.height) return true;
    if (!presenter_.resize(now)) return false;  // minimized meanwhile: wait for the restore
    requested_ = now;
    recreated_ = true;  // a new swapchain shows nothing yet, even at the same size
    renderers_ = makeViewRenderers(setup_, scene_, presenter_.extent());
    input_.setViewport(viewportOf(presenter_.extent()));
    if (presenter_.overlayPass() != overlayPass_) {  // a new format: the readout's pipeline too
      overlay_.reset();
      overlay_ = std::make_unique<Overlay>(window_, *setup_.context, presenter_);
      overlayPass_ = presenter_.overlayPass();
    }
    stale_ = false;
    return true;
  }

  /// The ICP steps N asked for (orbit view --align): the source moves where each puts it.
  void alignRequested() {
    const int steps = input_.takeStepRequests();
    if (!alignment_ || steps == 0) return;
    for (int k = 0; k < steps && alignment_->step(); ++k) {
    }
    posing_.setPlacement(Alignment::kSourceEntry, alignment_->placement());
    recreated_ = true;  // the picture changed though the camera did not: draw it
  }

  /// Moves input and the scene's time on: a script by one command and exactly 1/30 s, real
  /// input by the time since the last frame.
  void advance() {
    const auto t = Clock::now();
    const double seconds = std::chrono::duration<double>(t - last_).count();
    last_ = t;
    if (!player_) {
      input_.advance(seconds);
      return;
    }
    player_->step(input_, [this](const std::string& path) { screenshot(path); });
    if (!input_.quitRequested()) input_.advance(kScriptFrameSeconds);
  }

  gpu::FrameParams frame() const {
    const double aspect = double(renderers_.full->extent().width) / double(renderers_.full->extent().height);
    const render::CameraView view =
        render::cameraView(input_.pose(), math::radians(scene_.camera.fovDeg), aspect, setup_.swept);
    gpu::FrameParams params = render::frameParams(scene_, posing_, view, input_.sceneTime());
    params.shown = input_.shown();
    if (params.shown != gpu::Shown::Lit) params.clear = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);  // as the maps' background
    // The depth's grey spans the scene's own bounding sphere, nearer than the swept one's planes.
    const camera::DepthRange grey = camera::depthRange(input_.pose(), setup_.extent.center, setup_.extent.radius);
    params.depthRange = glm::vec2(float(grey.near), float(grey.far));
    return params;
  }

  /// The full-quality picture at the framebuffer's size, without the readout.
  void screenshot(const std::string& path) {
    image::PngOptions png;
    png.alpha = scene_.background.a < 1.0f;
    base::writeOutput(path, image::encodePng(renderers_.full->render(frame()), png));
  }

  void draw(FrameDraw kind) {
    gpu::OffscreenRenderer& drawing = kind == FrameDraw::Cheap ? *renderers_.moving : *renderers_.full;
    timings_.cheapFrames += kind == FrameDraw::Cheap;
    const auto drawStart = Clock::now();
    drawing.draw(frame());
    const auto drawEnd = Clock::now();
    timings_.lastQuality = kind == FrameDraw::Cheap ? movingQuality() : fullQuality_;
    ReadoutState readout = readoutState(input_, frameMs_, timings_.lastQuality);
    if (alignment_) readout.extra = alignment_->lines();
    overlay_->build(input_.readoutVisible() ? readoutLines(readout) : std::vector<std::string>{});
    const auto presentStart = Clock::now();
    stale_ = !presenter_.present(drawing.colorImage(), drawing.extent(),
                                 [this](VkCommandBuffer cmd) { overlay_->record(cmd); });
    const auto end = Clock::now();
    frameMs_ = base::millisecondsBetween(drawStart, end);
    if (args_.timings) {
      timings_.drawMs.push_back(base::millisecondsBetween(drawStart, drawEnd));
      timings_.presentMs.push_back(base::millisecondsBetween(presentStart, end));
    }
    ++timings_.frames;
  }

  const ViewOptions& args_;
  const scene::Scene& scene_;
  const render::SceneSetup& setup_;
  render::ScenePosing posing_;  // setup_'s, with the source of --align moved as ICP goes
  std::optional<Alignment>& alignment_;
  Window& window_;
  std::optional<ScriptPlayer>& player_;
  VkExtent2D requested_;  // what the swapchain was last made for
  gpu::Presenter presenter_;
  ViewRenderers renderers_;
  std::unique_ptr<Overlay> overlay_;
  VkRenderPass overlayPass_;
  FramesInFlightDrained drained_;  // after what the frames in flight read: destroyed before it
  ViewerInput input_;
  FrameQuality quality_;
  const std::string fullQuality_;
  ViewTimings timings_;
  Clock::time_point last_;
  double frameMs_ = 0.0;
  bool stale_ = false;      // the swapchain no longer matches the window
  bool recreated_ = false;  // a new swapchain: the next frame is drawn whatever changed
};

}  // namespace

void runView(const scene::Scene& scene, const ViewOptions& args) {
  std::optional<Alignment> alignment;
  if (!args.align.empty()) alignment.emplace(args.align.at(0), args.align.at(1), args.alignMethod);
  std::optional<ScriptPlayer> player;
  if (args.script) player.emplace(loadScript(*args.script));
  std::optional<camera::FlythroughPath> flythrough;
  if (scene.flythrough) flythrough = render::scenePath(scene, std::nullopt);

  gpu::ContextOptions options = gpu::contextOptionsFromEnvironment(args.device);
  // The window opens while the meshes load (scene_setup.hpp): a bad mesh is still bad input,
  // exit status 2, when no display can be opened.
  std::optional<GlfwLibrary> glfwLibrary;
  std::optional<Window> windowSlot;
  const render::SceneSetup setup = render::setUpScene(
      scene,
      [&] {
        const GlfwLibrary& glfw = glfwLibrary.emplace();
        const std::string title = "orbit view - " + args.title;
        Window& window = windowSlot.emplace(glfw, static_cast<int>(scene.render.width),
                                            static_cast<int>(scene.render.height), title);
        options.instanceExtensions = glfw.requiredInstanceExtensions();
        options.createSurface = [&window](VkInstance instance) { return window.createSurface(instance); };
        return std::make_unique<gpu::Context>(options);
      },
      nullptr, render::MeshUse::ManyFrames);
  Window& window = *windowSlot;

  const bool shown = waitUntilShown(window);
  base::throwIfInterrupted("; the viewer closed");
  if (!shown) return;  // closed before it was ever shown
  ViewLoop loop(args, scene, setup, window, player, std::move(flythrough), alignment);
  loop.run();
  render::printWarnings(setup);
  base::throwIfInterrupted("; the viewer closed");
}

}  // namespace orbit::viewer
