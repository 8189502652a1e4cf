# One library target per folder; dependencies point one way: math <- camera <- scene <- gpu <- app.
# camera, scene, gpu and image arrive with the issues that build them.
add_subdirectory(math)
add_subdirectory(app)
