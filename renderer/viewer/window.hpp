#pragma once
// The viewer's window: GLFW (docs/design.md: GLFW and ImGui appear only in viewer/, checked by the
// build). The callbacks are thin adapters that turn GLFW's events into ViewerInput calls.

#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "viewer/viewer_input.hpp"

struct GLFWwindow;

namespace orbit::viewer {

/// glfwInit and glfwTerminate. Throws std::runtime_error when there is no display (GLFW's own
/// words, e.g. "X11: The DISPLAY environment variable is missing").
class GlfwLibrary {
 public:
  GlfwLibrary();
  ~GlfwLibrary();
  GlfwLibrary(const GlfwLibrary&) = delete;
  GlfwLibrary& operator=(const GlfwLibrary&) = delete;
  /// The instance extensions a Vulkan surface for a GLFW window needs.
  std::vector<std::string> requiredInstanceExtensions() const;
};

class Window {
 public:
  /// A resizable window of `width` x `height` screen coordinates titled `title`, with no
  /// OpenGL context (Vulkan draws into it).
  Window(const GlfwLibrary& glfw, int width, int height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  /// Where real input goes from now on (null: nowhere).
  void connect(ViewerInput* input) { input_ = input; }
  VkSurfaceKHR createSurface(VkInstance instance) const;
  /// The framebuffer's size in pixels; 0 x 0 while minimized.
  VkExtent2D framebufferSize() const;
  bool closeRequested() const;
  void pollEvents() const;
  /// Blocks until an event arrives or 0.1 s have passed (a minimized or idle window waits).
  void waitEvents() const;
  /// Whether the window system asked for the contents to be drawn again (an expose) since the
  /// last call.
  bool takeRefreshRequest();
  GLFWwindow* handle() const { return window_; }

 private:
  static Window* self(GLFWwindow* w);
  static void onMouseButton(GLFWwindow* w, int button, int action, int mods);
  static void onCursor(GLFWwindow* w, double x, double y);
  static void onScroll(GLFWwindow* w, double dx, double dy);
  static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void onRefresh(GLFWwindow* w);

  GLFWwindow* window_ = nullptr;
  ViewerInput* input_ = nullptr;
  bool refreshRequested_ = true;
};

}  // namespace orbit::viewer
