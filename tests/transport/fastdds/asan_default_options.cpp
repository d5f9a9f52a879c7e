// The peer's AddressSanitizer defaults: MDOCK_ASAN_DEFAULT_OPTIONS, from
// tools/sanitizers/fastdds_peer.asan_options, which says why each is there. ASAN_OPTIONS
// still applies on top of them. Without ASan this file defines nothing.
#if defined(__SANITIZE_ADDRESS__)
extern "C" __attribute__((visibility("default"), used)) const char* __asan_default_options() {
  return MDOCK_ASAN_DEFAULT_OPTIONS;
}
#endif
