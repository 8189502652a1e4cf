# The fixture's one library, in a folder of its own (as every room is): written into the
# fixture's build tree beside lower.cpp.
add_library(lower STATIC lower.cpp)
orbit_layer(lower ALLOWED "no window system"
            FORBID_INCLUDES "(GLFW/|imgui)"
            FORBID_LINKS window_system)
