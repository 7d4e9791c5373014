# geometry: the CPU side of models, no GL: the Mesh every model goes through, the
# built-in sphere and teapot, importing mesh files (assimp, in a worker process),
# their UV seams and orientation, the noise texture's values, the sub-pixel coverage
# tables, silhouette edges and front faces, and the fur's motion lag. The renderer
# uploads and draws what this makes.
add_library(furlab_geometry STATIC
  mesh.cpp
  mesh_import.cpp
  mesh_formats.cpp
  model_folder_io.cpp
  mesh_wire.cpp
  mesh_worker.cpp
  mesh_worker_main.cpp
  mesh_prep.cpp
  skeleton.cpp
  skeleton_import.cpp
  skeleton_wire.cpp
  noise.cpp
  sphere.cpp
  teapot.cpp
  teapot_patches.cpp
  teapot_uv.cpp
  teapot_frame.cpp
  teapot_data.cpp
  orientation.cpp
  uv_seams.cpp
  coverage.cpp
  fur_dynamics.cpp
  silhouette_edges.cpp
  front_faces.cpp
  mesh_pick.cpp
)
target_include_directories(furlab_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(furlab_geometry PUBLIC furlab_params furlab_io glm::glm PRIVATE PkgConfig::ASSIMP)
