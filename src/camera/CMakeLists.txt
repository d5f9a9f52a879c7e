# mdock::camera - the child's camera input on a Linux board: a V4L2 device read directly
# (mmap streaming, YUYV and RGB565) or a file of raw frames, on a thread of their own.
# Plain C++17 on mdock::core: no OpenCV.
find_package(Threads REQUIRED)
add_library(mdock_camera frame_source.cpp raw_frame_file.cpp v4l2_camera.cpp)
add_library(mdock::camera ALIAS mdock_camera)
target_link_libraries(mdock_camera PUBLIC mdock::core Threads::Threads)
target_compile_options(mdock_camera PRIVATE ${MDOCK_WARNINGS})
