// Compile-time check of the build flags (the configure-time check is in CMakeLists.txt): Debian's
// Simbody headers change layout with NDEBUG (CacheEntryInfo in StateImpl.h), so code compiled with
// it corrupts the memory of every State it touches.
#ifdef NDEBUG
#error "spinesim must not be compiled with NDEBUG: Debian's Simbody was built without it (see CMakeLists.txt)"
#endif
