# Every GLSL source here is compiled to SPIR-V by glslc and embedded (cmake/CoifShaders.cmake).
# The *.glsl files are includes (hair_common.glsl, ...), tracked through glslc's depfiles.
coif_add_shader_library(coif_shaders SHADERS
  saxpy.comp
  hair.vert
  hair_shadow.vert
  hair_fill.frag
  head.vert
  head.frag
  hair_resolve.comp
  preview_lines.comp
  preview_triangles.comp
  preview_shadow_filter.comp
  preview_shade.comp
  preview_resolve.comp
)
