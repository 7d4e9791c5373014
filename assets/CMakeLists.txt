# assets: what the files a look names load into, with no GL: images (PNG, JPEG through
# stb_image, and PNG out), and the cache of a session's models and maps that the
# editor and the commands own and the renderer only reads (it uploads, it never loads).
add_library(furlab_assets STATIC image.cpp image_io.cpp asset_cache.cpp environment.cpp)
target_include_directories(furlab_assets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(furlab_assets PUBLIC furlab_geometry furlab_params furlab_io PRIVATE PkgConfig::STB)
