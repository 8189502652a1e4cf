# One library target per folder; dependencies point one way: math <- camera <- scene <- gpu <- app.
# camera and image arrive with the issues that build them.
add_subdirectory(math)
add_subdirectory(scene)
add_subdirectory(gpu)
add_subdirectory(app)
