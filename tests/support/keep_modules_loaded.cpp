// Linked into every executable of the sanitizer build (cmake/sanitizers.cmake), nowhere else:
// dlclose does nothing, so shared objects stay mapped for the life of the process.
//
// Why: the Vulkan loader dlcloses the driver (lavapipe) and the validation layer at
// vkDestroyInstance. Memory they never free then leaks from a module that is gone, which
// LeakSanitizer reports as "<unknown module>" frames that no suppression can name. Kept loaded,
// the driver's global state stays reachable (no report), and what the layers really leak is
// reported against the library's name, which tests/lsan.supp then suppresses by name, entry by
// entry. Our own code never calls dlclose. The price: this build cannot catch a call into a
// driver after its unloading.
//
// The executable's definition takes precedence over libc's (and over the sanitizer runtime's
// weak interceptor) for every library that calls it.

extern "C" int dlclose(void* handle) {
  static_cast<void>(handle);
  return 0;
}
