# One library target per folder; dependencies point one way: math <- camera <- scene <- gpu <- app.
# image (PNG and comparison) depends on nothing of ours; gpu reads back into it.
add_subdirectory(math)
add_subdirectory(camera)
add_subdirectory(scene)
add_subdirectory(image)
add_subdirectory(gpu)
add_subdirectory(app)
