// import_worker_setup.cpp: the test programs import meshes as furlab does, through the
// import worker (geometry/mesh_worker.hpp); the worker they start is the furlab
// executable built beside them, since a test program cannot run `__import-mesh`.
#include "geometry/mesh_worker.hpp"

namespace {
const bool kWorkerSet = [] {
    furlab::set_import_worker(FURLAB_TEST_BINARY);
    return true;
}();
}  // namespace
