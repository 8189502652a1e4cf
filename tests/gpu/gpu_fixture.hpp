#pragma once
// One GPU context for a whole gpu test binary, with the Khronos validation layer on; every
// test fails if the layer said anything while it ran (DESIGN.md: the validation layer is on in
// tests, and silent).

#include <gtest/gtest.h>

#include <dlfcn.h>

#include <memory>

#include "gpu/context.hpp"

namespace orbit::testing {

/// Keeps Mesa's lavapipe loaded for the whole process, when it is installed. The Vulkan loader
/// unloads the driver at vkDestroyInstance; lavapipe's global graphics state (two 56-byte
/// blocks) then becomes unreachable, and LeakSanitizer, checking at exit, calls it a leak of an
/// unknown module. With the library pinned that memory stays reachable, and the sanitizer build
/// keeps its leak check for everything else in these tests.
inline void pinLavapipe() {
  static void* const handle = ::dlopen("libvulkan_lvp.so", RTLD_LAZY | RTLD_NODELETE);
  (void)handle;
}

inline gpu::Context& sharedContext() {
  pinLavapipe();
  static std::unique_ptr<gpu::Context> context = [] {
    gpu::ContextOptions options = gpu::contextOptionsFromEnvironment();
    options.validation = true;
    return std::make_unique<gpu::Context>(options);
  }();
  return *context;
}

class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override { before_ = context().instance().validationMessages(); }
  void TearDown() override {
    EXPECT_EQ(context().instance().validationMessages(), before_)
        << "the validation layer reported messages during this test (see stderr)";
  }
  static gpu::Context& context() { return sharedContext(); }

 private:
  std::size_t before_ = 0;
};

}  // namespace orbit::testing
