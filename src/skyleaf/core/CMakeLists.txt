# OpenSSL (SHA-256) is PRIVATE: no core header includes it, so the layers above never
# see its headers.
skyleaf_layer(core PUBLIC glm::glm TBB::tbb PRIVATE OpenSSL::Crypto)
