# Cross build for 64-bit ARM Linux (Raspberry Pi 4/5, Jetson, i.MX 8) with Debian's
# g++-aarch64-linux-gnu; the tests run under qemu-aarch64 (qemu-user) with the target's
# libraries from /usr/aarch64-linux-gnu. `make embedded` uses it.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# Under qemu the toolchain's own C and C++ libraries come first (those it links against: the
# machine has Debian's arm64 ones too, libc6:arm64, which the loader would otherwise take
# from its cache), then Debian's arm64 libraries (yaml-cpp).
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /usr/aarch64-linux-gnu
  -E LD_LIBRARY_PATH=/usr/aarch64-linux-gnu/lib:/usr/lib/aarch64-linux-gnu)
# yaml-cpp for mdock::config: Debian's arm64 runtime library (libyaml-cpp0.7:arm64, which
# tools/install-deps.sh installs beside the host's; libyaml-cpp-dev:arm64 conflicts with the
# host's -dev) and the host's headers, which are the same version 0.7.0 and arch-independent.
set(MDOCK_YAML_CPP_LIBRARY /usr/lib/aarch64-linux-gnu/libyaml-cpp.so.0.7)
set(MDOCK_YAML_CPP_HEADERS /usr/include/yaml-cpp)
# libyaml, which parses mdock::config's text: Debian's arm64 runtime (libyaml-0-2:arm64,
# co-installable with the host's) and the host's yaml.h, which the cross compiler finds in
# /usr/include after its own directories.
set(MDOCK_LIBYAML_LIBRARY /usr/lib/aarch64-linux-gnu/libyaml-0.so.2)
