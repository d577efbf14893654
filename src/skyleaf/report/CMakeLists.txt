skyleaf_layer(report PUBLIC skyleaf_mesh PRIVATE OpenEXR::OpenEXR PkgConfig::CAIRO)
