#include "viewer/overlay.hpp"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include "gpu/commands.hpp"
#include "gpu/vulkan_error.hpp"

namespace orbit::viewer {
namespace {

void checkResult(VkResult result) { gpu::check(result, "Dear ImGui's Vulkan backend"); }

}  // namespace

Overlay::Overlay(const Window& window, const gpu::Context& context, const gpu::Presenter& presenter)
    : device_(context.device()) {
  const VkDescriptorPoolSize sizes[1] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4}};
  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  poolInfo.maxSets = 4;
  poolInfo.poolSizeCount = 1;
  poolInfo.pPoolSizes = sizes;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  gpu::check(vkCreateDescriptorPool(context.device(), &poolInfo, nullptr, &pool), "vkCreateDescriptorPool");
  pool_ = gpu::UniqueDescriptorPool(context.device(), pool);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the working directory
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForVulkan(window.handle(), false);  // no callbacks: the camera keeps the input

  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = context.instance().get();
  info.PhysicalDevice = context.physicalDevice();
  info.Device = context.device();
  info.QueueFamily = context.queueFamily();
  info.Queue = context.queue();
  info.DescriptorPool = pool;
  info.Subpass = 0;
  info.MinImageCount = std::max(2u, presenter.imageCount());
  info.ImageCount = std::max(2u, presenter.imageCount());
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = &checkResult;
  ImGui_ImplVulkan_Init(&info, presenter.overlayPass());
  gpu::CommandRunner upload(context);
  upload.run([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Overlay::~Overlay() {
  vkDeviceWaitIdle(device_);  // the backend's pipeline and buffers may still be in use
  ImGui_ImplVulkan_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void Overlay::build(const std::vector<std::string>& lines) {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  if (!lines.empty()) {
    ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f));
    ImGui::SetNextWindowBgAlpha(0.6f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoNav;
    ImGui::Begin("readout", nullptr, flags);
    for (const std::string& line : lines) ImGui::TextUnformatted(line.c_str());
    ImGui::End();
  }
  ImGui::Render();
}

void Overlay::record(VkCommandBuffer cmd) const { ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd); }

}  // namespace orbit::viewer
