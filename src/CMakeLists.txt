# One library per folder; a folder depends only on folders listed above it.
add_subdirectory(core)
add_subdirectory(bg)
add_subdirectory(app)
