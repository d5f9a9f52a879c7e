# mdock::io - OpenCV adapters: image and video files, cv::Mat views, overlays.
add_library(mdock_io image_source.cpp overlay.cpp)
add_library(mdock::io ALIAS mdock_io)
target_link_libraries(mdock_io PUBLIC mdock::core opencv_core opencv_imgproc opencv_imgcodecs
  opencv_videoio)
target_include_directories(mdock_io PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_options(mdock_io PRIVATE ${MDOCK_WARNINGS})
# The child's camera through VideoCapture (a camera::FrameSource).
target_sources(mdock_io PRIVATE video_capture_source.cpp)
target_link_libraries(mdock_io PUBLIC mdock::camera)
