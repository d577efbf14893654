# OpenSSL (SHA-256), date (calendar, time zones) and utf8cpp are PRIVATE: no core header
# includes them, so the layers above never see their headers.
skyleaf_layer(core PUBLIC glm::glm TBB::tbb PRIVATE OpenSSL::Crypto date::date date::date-tz netCDF::netcdf utf8cpp)
