skyleaf_layer(weather PUBLIC skyleaf_sky)
