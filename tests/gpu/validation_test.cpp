// The validation harness itself: a deliberate misuse is reported and counted, so that the
// silence the other gpu tests demand means something.
#include <gtest/gtest.h>

#include "gpu/context.hpp"

namespace validation_test {

TEST(Validation, CountsWhatTheLayerReports) {
  orbit::gpu::ContextOptions options;
  options.validation = true;
  const orbit::gpu::Context context(options);  // its own context: the shared one stays clean
  ASSERT_TRUE(context.instance().validationEnabled());
  EXPECT_EQ(context.instance().validationMessages(), 0u);
  // A zero-sized buffer is invalid usage (VUID-VkBufferCreateInfo-size-00912).
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = 0;
  info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  VkBuffer buffer = VK_NULL_HANDLE;
  testing::internal::CaptureStderr();
  const VkResult result = vkCreateBuffer(context.device(), &info, nullptr, &buffer);
  const std::string said = testing::internal::GetCapturedStderr();
  if (result == VK_SUCCESS) vkDestroyBuffer(context.device(), buffer, nullptr);
  EXPECT_GE(context.instance().validationMessages(), 1u);
  EXPECT_NE(said.find("orbit: validation error"), std::string::npos) << said;
}

}  // namespace validation_test
