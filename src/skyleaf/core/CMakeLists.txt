skyleaf_layer(core PUBLIC glm::glm TBB::tbb)
