# One library target per folder; dependencies point one way:
#   base <- math <- camera <- scene <- gpu <- render <- viewer <- cli (the `orbit` executable);
#   align (ICP: math and a k-d tree) beside camera, used by render and cli.
# base (errors, the output writer, signals) is below everything and needs nothing of ours.
# image (PNG and comparison) depends on base only; gpu reads back into it.
add_subdirectory(base)
add_subdirectory(math)
add_subdirectory(camera)
add_subdirectory(align)
add_subdirectory(scene)
add_subdirectory(image)
add_subdirectory(gpu)
add_subdirectory(render)
add_subdirectory(viewer)
add_subdirectory(cli)
