# ORBIT_SANITIZE=ON: AddressSanitizer + UndefinedBehaviorSanitizer for every target, and any
# finding aborts the process so a test cannot pass over it.
# -O1 (the optimization level the sanitizers' documentation suggests) with line tables: the
# sanitizer build compiles in less than half the time of -O2 -g and still reports file and line.
add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1)
add_link_options(-fsanitize=address,undefined)
