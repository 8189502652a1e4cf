#pragma once
// One GPU context for a whole gpu test binary, with the Khronos validation layer on; every
// test fails if the layer said anything while it ran (docs/design.md: the validation layer is on in
// tests, and silent). Under the sanitizer build the driver stays loaded to the end, so that
// LeakSanitizer sees its global state (tests/support/keep_modules_loaded.cpp).

#include <gtest/gtest.h>

#include <memory>

#include "gpu/context.hpp"

namespace orbit::testing {

inline gpu::Context& sharedContext() {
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
