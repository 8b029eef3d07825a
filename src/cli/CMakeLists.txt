add_executable(coif
  main.cpp
  command_build.cpp
  command_check.cpp
  command_head.cpp
  command_info.cpp
  command_orient.cpp
  command_render.cpp
  command_surfaces.cpp
  command_splines.cpp
  command_score.cpp score.cpp
  command_fidelity.cpp
  command_suggest.cpp
  command_open.cpp
  command_params.cpp
  camera_option.cpp
  view_camera.cpp)
target_link_libraries(coif PRIVATE
  coif::core coif::project coif::head coif::imaging coif::sketch coif::surfaces coif::pipeline coif::io coif::render coif::fidelity coif::app
  CLI11::CLI11 fmt::fmt glfw OpenMeshCore OpenImageIO::OpenImageIO CGAL::CGAL
  nlohmann_json::nlohmann_json glm::glm Vulkan::Vulkan ${OpenCV_LIBS})
coif_target_warnings(coif)
set_target_properties(coif PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
