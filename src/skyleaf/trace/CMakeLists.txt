skyleaf_layer(trace PUBLIC skyleaf_sky PRIVATE embree)
