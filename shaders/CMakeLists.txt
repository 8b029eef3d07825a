# Every GLSL source here is compiled to SPIR-V by glslc and embedded (cmake/CoifShaders.cmake).
coif_add_shader_library(coif_shaders SHADERS
  saxpy.comp
)
