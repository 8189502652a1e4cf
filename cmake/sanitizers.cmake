# ORBIT_SANITIZE=ON: AddressSanitizer + UndefinedBehaviorSanitizer for every target, and any
# finding aborts the process so a test cannot pass over it.
# -O1 (the optimization level the sanitizers' documentation suggests) with line tables: the
# sanitizer build compiles in less than half the time of -O2 -g and still reports file and line.
add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1)
add_link_options(-fsanitize=address,undefined)

# Every executable links this (orbit_link_sanitizer_support): shared objects stay loaded, so
# that leaks inside the Vulkan driver and layers are reported against their names (see the file).
add_library(orbit_keep_modules_loaded OBJECT "${PROJECT_SOURCE_DIR}/tests/support/keep_modules_loaded.cpp")
function(orbit_link_sanitizer_support target)
  target_link_libraries(${target} PRIVATE orbit_keep_modules_loaded)
endfunction()

# Every test, and every process it starts, checks for leaks with the committed suppressions (what
# the Vulkan layers leak by themselves; see the file): tests add ${ORBIT_TEST_ENVIRONMENT} to
# their properties.
set(ORBIT_TEST_ENVIRONMENT ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
