# The fixture's one library, in a folder of its own (as every room is): written into the
# fixture's build tree beside lower.cpp. Its includes name its folder ("lower/..."), as ours do.
add_library(lower STATIC lower.cpp)
target_include_directories(lower PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
orbit_layer(lower ALLOWED "no window system"
            USES
            FORBID_INCLUDES "(GLFW/|imgui)"
            FORBID_LINKS window_system)
