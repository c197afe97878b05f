// SPDX-License-Identifier: MIT
// libFuzzer target: mesh::load_mesh on one format (RELIEF_FUZZ_EXTENSION: ".obj", ".gltf", ".glb"). A
// relief::Error is the expected answer to a bad file; a crash, a sanitizer report, a hang or any other
// exception is a finding.
#include "core/error.h"
#include "fuzz/fuzz_file.h"
#include "mesh/mesh_io.h"

#ifndef RELIEF_FUZZ_EXTENSION
#error "RELIEF_FUZZ_EXTENSION must name the format's file extension"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = relief::fuzz::temp_path(RELIEF_FUZZ_EXTENSION);
    relief::fuzz::write_file(path, data, size);
    try {
        const relief::mesh::LoadedMesh loaded = relief::mesh::load_mesh(path);
        // Every index names a vertex.
        for (const auto index : loaded.mesh.indices)
            if (size_t(index) >= loaded.mesh.vertices.size()) __builtin_trap();
    } catch (const relief::Error&) {}
    return 0;
}
