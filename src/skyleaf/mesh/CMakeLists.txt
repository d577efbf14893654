skyleaf_layer(mesh PUBLIC skyleaf_core PRIVATE OpenMeshCore)
