add_executable(coif
  main.cpp
  command_head.cpp
  command_check.cpp
  command_info.cpp)
target_link_libraries(coif PRIVATE
  coif::core coif::project coif::head coif::render
  CLI11::CLI11 glfw OpenMeshCore OpenImageIO::OpenImageIO ${OpenCV_LIBS} CGAL::CGAL
  nlohmann_json::nlohmann_json glm::glm Vulkan::Vulkan)
coif_target_warnings(coif)
set_target_properties(coif PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
