# ORBIT_SANITIZE=ON: AddressSanitizer + UndefinedBehaviorSanitizer for every target, and any
# finding aborts the process so a test cannot pass over it.
add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)
