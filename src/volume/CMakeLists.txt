coif_add_stage(volume
  SOURCES volume.cpp volume_edit.cpp triangle_box.cpp voxelize.cpp constraints.cpp photo_hull.cpp
    face_clearance.cpp part_line.cpp tie_constraint.cpp
  PUBLIC_DEPS coif::core coif::head glm::glm)
