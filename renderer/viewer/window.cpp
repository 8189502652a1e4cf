#include "viewer/window.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <utility>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "gpu/vulkan_error.hpp"

namespace orbit::viewer {
namespace {

std::string lastGlfwError() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

Modifiers modifiers(int mods) { return Modifiers{(mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_CONTROL) != 0}; }

std::optional<Key> keyFromGlfw(int key) {
  switch (key) {
    case GLFW_KEY_T:
      return Key::T;
    case GLFW_KEY_F:
      return Key::F;
    case GLFW_KEY_R:
      return Key::R;
    case GLFW_KEY_SPACE:
      return Key::Space;
    case GLFW_KEY_E:
      return Key::E;
    case GLFW_KEY_H:
      return Key::H;
    case GLFW_KEY_P:
      return Key::P;
    case GLFW_KEY_V:
      return Key::V;
    case GLFW_KEY_N:
      return Key::N;
    case GLFW_KEY_ESCAPE:
      return Key::Escape;
    case GLFW_KEY_Q:
      return Key::Q;
    default:
      break;
  }
  if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9)
    return static_cast<Key>(static_cast<int>(Key::Digit1) + (key - GLFW_KEY_1));
  return std::nullopt;
}

}  // namespace

GlfwLibrary::GlfwLibrary() {
  glfwInitHint(GLFW_JOYSTICK_HAT_BUTTONS, GLFW_FALSE);
  if (glfwInit() != GLFW_TRUE) throw std::runtime_error("cannot open a window: " + lastGlfwError());
  if (glfwVulkanSupported() != GLFW_TRUE) {
    glfwTerminate();
    throw std::runtime_error("cannot open a window: GLFW finds no Vulkan loader");
  }
}

GlfwLibrary::~GlfwLibrary() { glfwTerminate(); }

std::vector<std::string> GlfwLibrary::requiredInstanceExtensions() const {
  std::uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (names == nullptr) throw std::runtime_error("cannot open a window: " + lastGlfwError());
  return std::vector<std::string>(names, names + count);
}

Window::Window(const GlfwLibrary&, int width, int height, const std::string& title) {
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) throw std::runtime_error("cannot open a window: " + lastGlfwError());
  glfwSetWindowUserPointer(window_, this);
  glfwSetMouseButtonCallback(window_, &Window::onMouseButton);
  glfwSetCursorPosCallback(window_, &Window::onCursor);
  glfwSetScrollCallback(window_, &Window::onScroll);
  glfwSetKeyCallback(window_, &Window::onKey);
  glfwSetWindowRefreshCallback(window_, &Window::onRefresh);
}

Window::~Window() { glfwDestroyWindow(window_); }

VkSurfaceKHR Window::createSurface(VkInstance instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  gpu::check(glfwCreateWindowSurface(instance, window_, nullptr, &surface), "glfwCreateWindowSurface");
  return surface;
}

VkExtent2D Window::framebufferSize() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {static_cast<std::uint32_t>(std::max(w, 0)), static_cast<std::uint32_t>(std::max(h, 0))};
}

bool Window::closeRequested() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }
void Window::pollEvents() const { glfwPollEvents(); }
void Window::waitEvents() const { glfwWaitEventsTimeout(0.1); }

bool Window::takeRefreshRequest() { return std::exchange(refreshRequested_, false); }

void Window::onRefresh(GLFWwindow* w) {
  if (Window* window = self(w)) window->refreshRequested_ = true;
}

Window* Window::self(GLFWwindow* w) { return static_cast<Window*>(glfwGetWindowUserPointer(w)); }

void Window::onMouseButton(GLFWwindow* w, int button, int action, int mods) {
  Window* me = self(w);
  if (me->input_ == nullptr || (action != GLFW_PRESS && action != GLFW_RELEASE)) return;
  MouseButton b = MouseButton::Left;
  if (button == GLFW_MOUSE_BUTTON_RIGHT) {
    b = MouseButton::Right;
  } else if (button == GLFW_MOUSE_BUTTON_MIDDLE) {
    b = MouseButton::Middle;
  } else if (button != GLFW_MOUSE_BUTTON_LEFT) {
    return;
  }
  // The press starts where the last motion event left the cursor, not where it is now
  // (glfwGetCursorPos): events are handled in order, and by the time a slow frame gets to
  // this one the pointer may have moved on.
  me->input_->mouseButton(b, action == GLFW_PRESS, modifiers(mods));
}

void Window::onCursor(GLFWwindow* w, double x, double y) {
  Window* me = self(w);
  if (me->input_ == nullptr) return;
  // Window coordinates to framebuffer pixels (they differ on high-density screens).
  int ww = 0, wh = 0, fw = 0, fh = 0;
  glfwGetWindowSize(w, &ww, &wh);
  glfwGetFramebufferSize(w, &fw, &fh);
  const double sx = ww > 0 ? double(fw) / ww : 1.0, sy = wh > 0 ? double(fh) / wh : 1.0;
  me->input_->cursorMoved(x * sx, y * sy);
}

void Window::onScroll(GLFWwindow* w, double, double dy) {
  if (Window* me = self(w); me->input_ != nullptr) me->input_->scroll(dy);
}

void Window::onKey(GLFWwindow* w, int key, int, int action, int mods) {
  Window* me = self(w);
  if (me->input_ == nullptr || action != GLFW_PRESS) return;
  if (const auto k = keyFromGlfw(key)) me->input_->key(*k, modifiers(mods));
}

}  // namespace orbit::viewer
