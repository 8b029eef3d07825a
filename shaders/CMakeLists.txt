# Every GLSL source here is compiled to SPIR-V by glslc and embedded (cmake/CoifShaders.cmake).
# The *.glsl files are includes (hair_common.glsl, ...), tracked through glslc's depfiles.
coif_add_shader_library(coif_shaders SHADERS
  saxpy.comp
  hair.vert
  hair_fill.frag
  head.vert
  head.frag
  hair_resolve.comp
  hair_project.comp
  hair_tile_scan.comp
  hair_tile_bin.comp
  hair_raster.comp
  hair_opacity.comp
  preview_lines_light.comp
  preview_lines_view.comp
  preview_triangles_light.comp
  preview_triangles_view.comp
  preview_shadow_filter.comp
  preview_visibility.comp
  preview_shade.comp
  preview_resolve.comp
)
