# io: the one file reader and the one atomic file writer every module goes through.
# No GL, no JSON, no UI: plain files only.
add_library(furlab_io STATIC atomic_file.cpp file_read.cpp printable.cpp)
target_include_directories(furlab_io PUBLIC ${PROJECT_SOURCE_DIR})
