# Samples: each folder is one program that uses the runtime.
add_subdirectory(keyframe)
add_subdirectory(interpolation)
add_subdirectory(particles)
add_subdirectory(bulge)
add_subdirectory(skinning)
add_subdirectory(shrink)
add_subdirectory(normals)
add_subdirectory(bezier)
