# The head stage. head_model.cpp is the only file that includes CGAL.
coif_add_stage(head
  SOURCES
    body_parts.cpp
    canonical_head.cpp
    canonical_head_sdf.cpp
    head_model.cpp
    mesh_arrays.cpp
    marching_tetrahedra.cpp
    mesh_check.cpp
    mesh_io.cpp
    remesh.cpp
    scalp_uv.cpp
  PUBLIC_DEPS coif::core OpenMeshCore glm::glm
  PRIVATE_DEPS CGAL::CGAL fmt::fmt)
