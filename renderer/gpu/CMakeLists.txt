# orbit_gpu: Vulkan (C API behind small RAII owners): context, buffers, commands, compute
# pipelines, the rotation pass, offscreen images and the raster pass, and for the viewer the
# swapchain and presenter (on a surface that viewer/ creates: no window system here).
add_library(orbit_gpu STATIC
  vulkan_error.cpp
  instance.cpp
  physical_device.cpp
  context.cpp
  buffer.cpp
  commands.cpp
  compute_pipeline.cpp
  embedded_shaders.cpp
  rotate_pass.cpp
  memory.cpp
  memory_file.cpp
  device_image.cpp
  device_texture.cpp
  render_pass.cpp
  offscreen_target.cpp
  surface_target.cpp
  mesh_pipeline.cpp
  pipeline_cache.cpp
  scene_geometry.cpp
  material_bindings.cpp
  geometry_poser.cpp
  submission_plan.cpp
  draw_recorder.cpp
  edge_filter_pass.cpp
  frame_readback.cpp
  offscreen_renderer.cpp
  swapchain.cpp
  presenter.cpp)
add_library(orbit::gpu ALIAS orbit_gpu)
add_dependencies(orbit_gpu orbit_shaders)
target_include_directories(orbit_gpu PUBLIC "${PROJECT_SOURCE_DIR}/renderer" PRIVATE "${ORBIT_SHADER_DIR}")
target_link_libraries(orbit_gpu PUBLIC orbit::math orbit::scene orbit::image Vulkan::Vulkan PRIVATE orbit_warnings)
# Vulkan structs are written {sType} with the rest zero-initialized, the API's idiom.
target_compile_options(orbit_gpu PRIVATE -Wno-missing-field-initializers)
orbit_layer(orbit_gpu ALLOWED "Vulkan, but no window system, ImGui or CLI11 (the viewer makes the surface)"
            USES base math image scene shaders
            FORBID_INCLUDES "${ORBIT_NO_WINDOW_OR_CLI_INCLUDES}"
            FORBID_LINKS ${ORBIT_WINDOW_LIBRARIES} CLI11::CLI11)
